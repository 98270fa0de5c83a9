// Figures of the INS-aided visual front-end on a simulated scenario with a rendered camera, in-process:
// simulate, run the GNSS/INS estimator on the simulated IMU + GNSS, render the frames, run the front-end with the
// INS pose prior (aided and unaided, optionally the truth as a labelled comparison) and print/write:
//   - landmarks in the latest keyframe (paper Fig. 11): min / mean per variant, <out>/<variant>/keyframes.csv
//   - features tracked per frame per segment (route cut along north x, or time windows) and resets,
//     <out>/<variant>/frames.csv
//   - features born on moving objects (instance mask) and how many were triangulated
//   - front-end ms per frame; <out>/<variant>/tracking.txt (DESIGN §4)
// Not a test: tests/scenario/frontend_scenario_test.cpp asserts bounds on these figures.
//
//   gvins_frontend_figures SCENARIO [--out DIR] [--truth 0|1] [--seed N] [--max-time S] [--config FRONTEND.yaml]
//                          [--segments NAME:X0:X1,NAME:X0:X1,...] [--windows S] [--depth 0|1]
// --depth 1 also renders depth and prints triangulated / true depth of the landmarks (moving and static).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "gvins/common/error.h"
#include "gvins/estimator/frontend/frontend_config.h"
#include "gvins/simulator/scenario.h"
#include "gvins/tools/frontend_scenario.h"

namespace {

struct Segment {
  std::string name;
  double lo = 0.0, hi = 0.0;
  bool by_time = false;
};

std::vector<Segment> parseSegments(const std::string& spec) {
  std::vector<Segment> out;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    Segment s;
    const size_t a = item.find(':'), b = item.rfind(':');
    if (a == std::string::npos || a == b) throw gvins::InputError("--segments: expected NAME:X0:X1, got " + item);
    s.name = item.substr(0, a);
    s.lo = std::atof(item.substr(a + 1, b - a - 1).c_str());
    s.hi = std::atof(item.substr(b + 1).c_str());
    out.push_back(s);
  }
  return out;
}

void writeCsv(const std::string& dir, const gvins::tools::FrontendVariantFigures& v) {
  std::ofstream kf(dir + "/" + v.name + "/keyframes.csv");
  kf << "time_s,north_m,landmarks,features\n";
  std::ofstream fr(dir + "/" + v.name + "/frames.csv");
  fr << "time_s,north_m,has_pose,keyframe,reset,black,features,tracked,lost,rej_backward,rej_ransac,new,landmarks,"
        "on_moving,ms,prior_pos_err_m,prior_att_err_deg\n";
  for (const gvins::tools::FrontendFrameRecord& r : v.frames) {
    char line[256];
    std::snprintf(line, sizeof(line), "%.3f,%.3f,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%.3f,%.4f,%.4f\n", r.time_s,
                  r.north_m, r.has_pose, r.keyframe, r.reset, r.black, r.features, r.tracked, r.lost,
                  r.rejected_backward, r.rejected_ransac, r.new_features, r.landmarks, r.on_moving, r.ms,
                  r.prior_position_error_m, r.prior_attitude_error_deg);
    fr << line;
    if (r.keyframe && r.has_pose) {
      std::snprintf(line, sizeof(line), "%.3f,%.3f,%d,%d\n", r.time_s, r.north_m, r.landmarks, r.features);
      kf << line;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gvins;
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: %s SCENARIO [--out DIR] [--truth 0|1] [--seed N] [--max-time S] [--config FRONTEND.yaml] "
                 "[--segments NAME:X0:X1,...] [--windows S] [--depth 0|1]\n",
                 argv[0]);
    return 2;
  }
  std::string out_dir = "frontend_figures";
  bool truth = false, depth = false;
  long seed = -1;
  double max_time = -1.0, windows = 10.0;
  std::vector<Segment> segments;
  std::string config_file;  // front-end YAML (frontend_config.h keys) applied to every variant
  try {
    for (int i = 2; i + 1 < argc; i += 2) {
      const std::string a = argv[i], v = argv[i + 1];
      if (a == "--out") out_dir = v;
      else if (a == "--truth") truth = v == "1";
      else if (a == "--seed") seed = std::atol(v.c_str());
      else if (a == "--max-time") max_time = std::atof(v.c_str());
      else if (a == "--segments") segments = parseSegments(v);
      else if (a == "--windows") windows = std::atof(v.c_str());
      else if (a == "--depth") depth = v == "1";
      else if (a == "--config") config_file = v;
      else throw InputError("unknown option " + a);
    }
    sim::Scenario sc = sim::loadScenario(argv[1], GVINS_SOURCE_DIR);
    if (seed >= 0) sc.seed = static_cast<uint64_t>(seed);
    tools::FrontendScenarioOptions opt;
    opt.variants = tools::defaultFrontendVariants();
    if (truth) opt.variants.push_back({"truth", FrontendConfig{}, true});
    if (!config_file.empty()) {
      const FrontendConfig base = loadFrontendConfig(YAML::LoadFile(config_file), config_file);
      for (tools::FrontendVariant& v : opt.variants) {
        const bool aided = v.config.tracker.use_ins_prediction;
        v.config = base;
        v.config.tracker.use_ins_prediction = aided && base.tracker.use_ins_prediction;
      }
    }
    opt.output_dir = out_dir;
    opt.max_time_s = max_time;
    opt.truth_depth = depth;
    const tools::FrontendScenarioFigures f = tools::runFrontendScenario(sc, opt);

    std::printf("scenario %s seed %llu: %d frames, render %.1f ms/frame, first INS pose at %.1f s, INS prior vs "
                "truth at the frames: position RMS %.3f m, attitude RMS %.3f deg\n",
                sc.name.c_str(), static_cast<unsigned long long>(sc.seed), f.frames, f.render_ms_mean,
                f.ins_first_pose_s, f.prior_position_rms_m, f.prior_attitude_rms_deg);
    std::printf("\nvariant   keyframes resets  landmarks/KF min mean (n)   moving born cand tri  rejected%% "
                "(of born, of cand)  static tri/cand  ms/frame mean median max\n");
    for (const tools::FrontendVariantFigures& v : f.variants) {
      writeCsv(out_dir, v);
      const double rej_born = v.moving_born ? 100.0 * (1.0 - double(v.moving_triangulated) / v.moving_born) : 100.0;
      const double rej_cand =
          v.moving_candidates ? 100.0 * (1.0 - double(v.moving_triangulated) / v.moving_candidates) : 100.0;
      std::printf("%-9s %9d %6d  %8d %6.1f (%d)   %11d %4d %3d  %6.1f %6.1f   %6d/%-6d  %6.2f %6.2f %6.2f\n",
                  v.name.c_str(), v.keyframes, v.resets, v.landmarks_min, v.landmarks_mean, v.landmark_keyframes,
                  v.moving_born, v.moving_candidates, v.moving_triangulated, rej_born, rej_cand,
                  v.static_triangulated, v.static_candidates, v.ms_mean, v.ms_median, v.ms_max);
    }
    if (depth) {
      std::printf("\ntriangulated depth / true depth at the triangulating keyframe (percentiles 10 50 90):\n");
      for (const tools::FrontendVariantFigures& v : f.variants) {
        for (int moving = 1; moving >= 0; --moving) {
          std::vector<double> r = moving ? v.moving_depth_ratio : v.static_depth_ratio;
          std::sort(r.begin(), r.end());
          auto pct = [&](double p) { return r.empty() ? 0.0 : r[static_cast<size_t>(p * (r.size() - 1))]; };
          std::printf("  %-9s %-7s n %4zu  %.3f %.3f %.3f\n", v.name.c_str(), moving ? "moving" : "static", r.size(),
                      pct(0.1), pct(0.5), pct(0.9));
          if (moving)
            for (double x : r) std::printf("    %.3f\n", x);
        }
      }
    }
    // Segments: given along north, else time windows.
    if (segments.empty() && !f.variants.empty() && !f.variants[0].frames.empty()) {
      const double t_end = f.variants[0].frames.back().time_s;
      for (double t = 0.0; t <= t_end; t += windows) {
        char name[32];
        std::snprintf(name, sizeof(name), "%.0f-%.0fs", t, t + windows);
        segments.push_back({name, t, t + windows, true});
      }
    }
    std::printf("\nper segment (frames with a pose prior; 'no pose' = before the INS started): features after the "
                "frame mean/min, tracked from the previous frame mean/min, frames with 0 features, resets, lost per "
                "frame (of which backward check / RANSAC), landmarks per keyframe mean/min\n");
    for (const tools::FrontendVariantFigures& v : f.variants) {
      std::printf("[%s]\n", v.name.c_str());
      for (const Segment& s : segments) {
        int n = 0, no_pose = 0, zero = 0, resets = 0, fmin = 1 << 30, tmin = 1 << 30, kfs = 0, lmin = 1 << 30;
        double fsum = 0.0, tsum = 0.0, lsum = 0.0, lost = 0.0, back = 0.0, ransac = 0.0;
        for (const tools::FrontendFrameRecord& r : v.frames) {
          const double x = s.by_time ? r.time_s : r.north_m;
          if (x < s.lo || x >= s.hi) continue;
          if (!r.has_pose) {
            ++no_pose;
            continue;
          }
          ++n;
          fsum += r.features;
          fmin = std::min(fmin, r.features);
          tsum += r.tracked;
          tmin = std::min(tmin, r.tracked);
          zero += r.features == 0;
          resets += r.reset;
          lost += r.lost;
          back += r.rejected_backward;
          ransac += r.rejected_ransac;
          if (r.keyframe) {
            ++kfs;
            lsum += r.landmarks;
            lmin = std::min(lmin, r.landmarks);
          }
        }
        if (n == 0) {
          std::printf("  %-10s no posed frames (%d without pose)\n", s.name.c_str(), no_pose);
          continue;
        }
        std::printf("  %-10s %4d frames (+%3d no pose)  features %6.1f / %3d  tracked %6.1f / %3d  zero %3d  "
                    "resets %2d  lost %5.1f (%4.1f / %4.1f)  landmarks %5.1f / %d\n",
                    s.name.c_str(), n, no_pose, fsum / n, fmin, tsum / n, tmin, zero, resets, lost / n, back / n,
                    ransac / n, kfs ? lsum / kfs : 0.0, kfs ? lmin : 0);
      }
    }
    std::printf("\nwritten: %s/<variant>/{tracking.txt,keyframes.csv,frames.csv}\n", out_dir.c_str());
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
