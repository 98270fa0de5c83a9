// Which reprojection factors of a camera run are wrong by the renderer's ground truth, and how many of them reach
// the final (second) solve after the chi-square test (tools/reprojection_truth.h). Not a test: prints per seed
// and the totals.
//
//   gvins_reprojection_truth_figures SCENARIO [--seeds A:B] [--mode gvins|vins] [--threshold PX (3)] [--config FILE]
//
// The last two columns are the tracking scale bias (ReprojectionTruthFigures::along_flow_ratio): the median and
// the mean error of the right factors along their true image motion, in % of it.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "gvins/common/error.h"
#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/gins_scenario.h"
#include "gvins/tools/reprojection_truth.h"

int main(int argc, char** argv) {
  using namespace gvins;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENARIO [--seeds A:B] [--mode gvins|vins] [--threshold PX] [--config FILE]\n", argv[0]);
    return 2;
  }
  const std::string scenario_file = argv[1];
  int seed_a = 1, seed_b = 3;
  std::string mode = "gvins";
  double threshold = 3.0;
  std::optional<std::string> config_file;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--seeds") std::sscanf(v.c_str(), "%d:%d", &seed_a, &seed_b);
    else if (a == "--mode") mode = v;
    else if (a == "--threshold") threshold = std::atof(v.c_str());
    else if (a == "--config") config_file = v;
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  tools::ReprojectionTruthFigures total;
  std::printf("seed factors wrong wrong_kept kept right_rejected unknown wrong%% wrong_reaching_final%% "
              "wrong_share_of_final%% median_err_px on_moving wrong_on_moving ATE_m along_flow_median%% along_flow_mean%%\n");
  try {
    for (int seed = seed_a; seed <= seed_b; ++seed) {
      sim::Scenario sc = sim::loadScenario(scenario_file);
      sc.seed = static_cast<uint64_t>(seed);
      const sim::Simulator simulator(sc);
      sim::render::CameraSimConfig cam = sim::scenarioCameraConfig(sc);
      cam.output_depth = true;
      cam.output_mask = true;
      sim::CameraMeasurementStream frames(simulator, cam);
      tools::FrameTruthRecorder recorder(frames);
      const auto adjust = [](tools::RunConfig& rc) { rc.estimator.record_reprojections = true; };
      const tools::GinsSeedFigures f = tools::runGinsScenario(simulator, recorder, adjust, 0.0, mode, config_file);
      tools::ReprojectionTruthFigures r =
          tools::checkReprojections(f.run.stats, recorder, frames.camera().camera(), threshold);
      if (const char* dump = std::getenv("GVINS_REPROJECTION_DUMP")) {
        // One line per factor: truth error (px) and the chi-square statistic, for a scatter plot.
        FILE* out = std::fopen((std::string(dump) + "_seed" + std::to_string(seed) + ".txt").c_str(), "w");
        // Then the anchor pixel, the true and the tracked pixel in the later frame, and the anchor depth (m).
        for (size_t k = 0; out && k < r.error_px.size(); ++k) {
          const tools::ReprojectionTruthFigures::Pixels& p = r.pixels[k];
          std::fprintf(out, "%.4f %.4f %.1f %.1f %.2f %.2f %.2f %.2f %.2f\n", r.error_px[k], r.chi2[k], p.anchor.x(),
                       p.anchor.y(), p.predicted.x(), p.predicted.y(), p.tracked.x(), p.tracked.y(), p.anchor_depth_m);
        }
        if (out) std::fclose(out);
      }
      std::vector<double> e = r.error_px;
      std::sort(e.begin(), e.end());
      std::vector<double> a = r.along_flow_ratio;
      std::sort(a.begin(), a.end());
      double a_mean = 0.0;
      for (double x : a) a_mean += x / static_cast<double>(a.size());
      std::printf("%d %lld %lld %lld %lld %lld %lld %.2f %.2f %.2f %.3f %lld %lld %.4f %.3f %.3f\n", seed, r.factors, r.wrong,
                  r.wrong_kept, r.kept, r.right_rejected, r.unknown,
                  r.factors ? 100.0 * r.wrong / r.factors : 0.0, 100.0 * r.wrongReachingFinal(),
                  100.0 * r.wrongShareOfFinal(), e.empty() ? 0.0 : e[e.size() / 2], r.on_moving, r.wrong_on_moving,
                  f.ate_m, a.empty() ? 0.0 : 100.0 * a[a.size() / 2], 100.0 * a_mean);
      std::fflush(stdout);
      total.factors += r.factors;
      total.wrong += r.wrong;
      total.wrong_kept += r.wrong_kept;
      total.kept += r.kept;
      total.right_rejected += r.right_rejected;
      total.unknown += r.unknown;
      total.on_moving += r.on_moving;
      total.wrong_on_moving += r.wrong_on_moving;
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::printf("total %lld %lld %lld %lld %lld %lld %.2f %.2f %.2f - %lld %lld (threshold %.1f px)\n", total.factors,
              total.wrong, total.wrong_kept, total.kept, total.right_rejected, total.unknown,
              total.factors ? 100.0 * total.wrong / total.factors : 0.0, 100.0 * total.wrongReachingFinal(),
              100.0 * total.wrongShareOfFinal(), total.on_moving, total.wrong_on_moving, threshold);
  return 0;
}
