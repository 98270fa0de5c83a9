// The perfect-tracking ablation (tools/track_truth_oracle.h): a camera scenario run with every tracked pixel
// replaced by the renderer's truth, to tell the front-end's share of an estimate's error from the back-end's. Not a
// test: prints one line per seed with the figures `gvins montecarlo` records.
//
//   gvins_oracle_tracking_figures SCENARIO [--seeds A:B] [--mode gvins|vins] [--noise PX (0)] [--config FILE]
//                                 [--oracle on|off] [--dump PREFIX]
//
// `--oracle off` runs the same rendering (depth on, so no render cache) with the images tracked, for a comparison
// in one build.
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
#include "gvins/tools/track_truth_oracle.h"

int main(int argc, char** argv) {
  using namespace gvins;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENARIO [--seeds A:B] [--mode gvins|vins] [--noise PX] [--config FILE] [--oracle on|off]\n",
                 argv[0]);
    return 2;
  }
  const std::string scenario_file = argv[1];
  int seed_a = 1, seed_b = 1;
  std::string mode = "vins";
  double noise_px = 0.0;
  bool oracle_on = true;
  std::optional<std::string> config_file;
  std::optional<std::string> dump;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--seeds") std::sscanf(v.c_str(), "%d:%d", &seed_a, &seed_b);
    else if (a == "--mode") mode = v;
    else if (a == "--noise") noise_px = std::atof(v.c_str());
    else if (a == "--config") config_file = v;
    else if (a == "--oracle") oracle_on = v == "on";
    else if (a == "--dump") dump = v;
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  std::printf("seed oracle ate_m are_deg yaw_rms_deg max_err_m rte50 rte100 rte200 td_err_ms ext_t_err_m born_known born_unknown occluded mean_nees_pos mean_nees_att\n");
  try {
    for (int seed = seed_a; seed <= seed_b; ++seed) {
      sim::Scenario sc = sim::loadScenario(scenario_file);
      sc.seed = static_cast<uint64_t>(seed);
      const sim::Simulator simulator(sc);
      sim::render::CameraSimConfig cam = sim::scenarioCameraConfig(sc);
      cam.output_depth = true;
      sim::CameraMeasurementStream frames(simulator, cam);
      tools::TrackTruthOracle oracle(frames, noise_px, static_cast<uint64_t>(seed));
      // Covariances on for the NEES columns (the estimate is the same with or without them).
      const auto with_covariance = [](tools::RunConfig& rc) { rc.estimator.compute_covariance = true; };
      const tools::GinsSeedFigures f = tools::runGinsScenario(simulator, oracle, with_covariance, 0.0, mode, config_file,
                                                              oracle_on ? &oracle : nullptr);
      const auto mean = [](const std::vector<double>& v) {
        double s = 0.0;
        for (double x : v) s += x;
        return v.empty() ? NAN : s / static_cast<double>(v.size());
      };
      if (dump) {
        // Unaligned position error (estimate − truth, w frame, m) and speed error at every output pose.
        FILE* out = std::fopen((*dump + "_seed" + std::to_string(seed) + ".txt").c_str(), "w");
        const std::vector<StampedPose> truth = tools::truthAt(simulator, f.run.trajectory);
        for (size_t k = 0; out && k < truth.size(); ++k) {
          const Eigen::Vector3d e = f.run.trajectory[k].p - truth[k].p;
          std::fprintf(out, "%.3f %.5f %.5f %.5f\n", nsToSeconds(truth[k].t - sc.start_time), e.x(), e.y(), e.z());
        }
        if (out) std::fclose(out);
        // One line per optimization: time, nodes, keyframes, landmarks, factors, chi-square rejected, culled,
        // reprojection RMS (px), iterations, converged, final cost.
        FILE* st = std::fopen((*dump + "_stats_seed" + std::to_string(seed) + ".txt").c_str(), "w");
        for (size_t k = 0; st && k < f.run.stats.size(); ++k) {
          const OptimizationStats& o = f.run.stats[k];
          std::fprintf(st, "%.3f %d %d %d %d %d %d %.3f %d %d %d %.4g\n", nsToSeconds(o.t - sc.start_time), o.nodes,
                       o.keyframes, o.landmarks, o.visual_factors, o.visual_rejected_chi2, o.observations_culled,
                       o.reprojection_rms_px, o.iterations_first, o.iterations_second, o.converged ? 1 : 0,
                       o.final_cost);
        }
        if (st) std::fclose(st);
      }
      const double td = f.td_error_ms.empty() ? NAN : f.td_error_ms.back();
      const double ext = f.extrinsic_translation_error_m.empty() ? NAN : f.extrinsic_translation_error_m.back();
      std::printf("%d %s %.4f %.4f %.4f %.3f %.3f %.3f %.3f %.2f %.4f %lld %lld %lld %.2f %.2f\n", seed,
                  oracle_on ? "on" : "off", f.ate_m, f.are_deg, f.yaw_rms_deg, f.max_position_error_m, f.rte_percent[0],
                  f.rte_percent[1], f.rte_percent[3], td, ext, oracle.bornKnown(), oracle.bornUnknown(),
                  oracle.occluded(), mean(f.nees_pos), mean(f.nees_att));
      std::fflush(stdout);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
