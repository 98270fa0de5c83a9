// Speed of the GNSS/INS estimator: the whole `--mode gins` pipeline on the in-memory stream
// of a simulated scenario (no disk I/O), with counters for the real-time factor and the median time per
// window optimization once the window holds 30 nodes. Single thread (Ceres num_threads = 1).
//   gvins_bench_gins [--benchmark_filter=...]   (env GVINS_BENCH_SCENARIO overrides scenarios/ci_gins.yaml)
#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "gvins/simulator/simulator.h"
#include "gvins/tools/gins_scenario.h"
#include "gvins/tools/run_config.h"

namespace {

const gvins::sim::Simulator& simulator() {
  static const gvins::sim::Simulator sim = [] {
    const char* env = std::getenv("GVINS_BENCH_SCENARIO");
    const std::string file = env ? env : std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml";
    return gvins::sim::Simulator(gvins::sim::loadScenario(file, GVINS_SOURCE_DIR));
  }();
  return sim;
}

void BM_GinsPipeline(benchmark::State& state) {
  const gvins::sim::Simulator& sim = simulator();
  gvins::GinsConfig cfg = gvins::tools::runConfigForDataset(sim.sensors()).estimator;
  cfg.odometer_enabled = cfg.odometer_enabled && state.range(0) != 0;
  std::vector<double> opt_ms;
  double data_s = 0.0;
  for (auto _ : state) {
    auto stream = sim.stream();
    const gvins::tools::GinsRunResult r = gvins::tools::runGins(*stream, cfg);
    data_s = r.data_seconds;
    for (const gvins::OptimizationStats& s : r.stats)
      if (s.nodes >= cfg.window_size) opt_ms.push_back(s.cpu_ms_total);
    benchmark::DoNotOptimize(r.trajectory.data());
  }
  std::sort(opt_ms.begin(), opt_ms.end());
  state.counters["median_cpu_ms_per_optimization_30_nodes"] = opt_ms.empty() ? 0.0 : opt_ms[opt_ms.size() / 2];
  state.counters["data_s_per_iteration"] = data_s;
  state.counters["real_time_factor"] =
      benchmark::Counter(data_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GinsPipeline)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
