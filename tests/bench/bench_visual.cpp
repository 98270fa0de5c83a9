// Speed of the complete estimator with the camera (modes gvins and vins): the estimator alone, on a stream whose
// frames were rendered once beforehand and are replayed from memory, so that neither rendering nor disk I/O is
// timed. Counters per mode:
//   fgo_cpu_ms_median / fgo_cpu_ms_p95: thread CPU time per window optimization with reprojection factors (both
//     passes, the chi-square step, culling and the marginalization), single thread (Ceres num_threads = 1);
//   real_time_factor: data seconds per wall second of the whole estimator (front-end included);
//   landmarks_median, factors_median: problem size of those optimizations;
//   peak_rss_mb: peak resident memory of the process (frames in memory included).
//   gvins_bench_visual [--benchmark_filter=...]   (env GVINS_BENCH_SCENARIO overrides scenarios/ci_camera.yaml)
#include <sys/resource.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/run_config.h"

namespace {

struct Recorded {
  gvins::sim::Simulator sim;
  std::vector<gvins::Measurement> measurements;
};

const Recorded& recorded() {
  // Held by pointer: the Simulator cannot be copied or moved (its stream refers to it).
  static const std::unique_ptr<const Recorded> r = [] {
    const char* env = std::getenv("GVINS_BENCH_SCENARIO");
    const std::string file = env ? env : std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_camera.yaml";
    auto out = std::unique_ptr<Recorded>(
        new Recorded{gvins::sim::Simulator(gvins::sim::loadScenario(file, GVINS_SOURCE_DIR)), {}});
    gvins::sim::CameraMeasurementStream stream(out->sim);
    out->measurements = gvins::drainStream(stream);
    return out;
  }();
  return *r;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
}

void BM_VisualEstimator(benchmark::State& state) {
  const Recorded& rec = recorded();
  const std::string mode = state.range(0) == 0 ? "gvins" : "vins";
  gvins::tools::RunConfig config = gvins::tools::runConfigForDataset(rec.sim.sensors());
  gvins::tools::applyMode(&config, mode, config.camera.has_value());
  std::vector<double> fgo_ms, landmarks, factors;
  double data_s = 0.0, wall_s = 0.0;
  for (auto _ : state) {
    gvins::VectorStream stream(rec.measurements);
    const gvins::tools::GinsRunResult r = gvins::tools::runGins(stream, config);
    data_s += r.data_seconds;
    wall_s += r.wall_seconds;
    for (const gvins::OptimizationStats& s : r.stats) {
      if (s.visual_factors == 0) continue;
      fgo_ms.push_back(s.cpu_ms_total);
      landmarks.push_back(s.landmarks);
      factors.push_back(s.visual_factors);
    }
    benchmark::DoNotOptimize(r.trajectory.data());
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.SetLabel(mode);
  state.counters["fgo_cpu_ms_median"] = quantile(fgo_ms, 0.5);
  state.counters["fgo_cpu_ms_p95"] = quantile(fgo_ms, 0.95);
  state.counters["landmarks_median"] = quantile(landmarks, 0.5);
  state.counters["factors_median"] = quantile(factors, 0.5);
  state.counters["real_time_factor"] = wall_s > 0.0 ? data_s / wall_s : 0.0;
  state.counters["peak_rss_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}
BENCHMARK(BM_VisualEstimator)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
