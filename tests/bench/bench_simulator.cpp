// Simulator speed: 30 minutes of truth + IMU (200 Hz) + GNSS (1 Hz) + odometer (50 Hz) on one core
// (scenarios/campus_2554.yaml, 1801 s), and its parts. Aim: < 10 s for the whole (> 180x real time).
#include <benchmark/benchmark.h>

#include <string>

#include "gvins/simulator/scenario.h"
#include "gvins/simulator/sensor_models.h"
#include "gvins/simulator/simulator.h"
#include "gvins/simulator/truth_trajectory.h"

namespace {

gvins::sim::Scenario thirtyMinutes() {
  return gvins::sim::loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/campus_2554.yaml");
}

void BM_Simulate30MinImuGnssOdometer(benchmark::State& state) {
  const gvins::sim::Scenario sc = thirtyMinutes();
  double simulated = 0.0;
  for (auto _ : state) {
    const gvins::sim::Simulator sim(sc);
    simulated = sim.truth().duration();
    benchmark::DoNotOptimize(sim.data().imu.back().dvel);
  }
  state.counters["simulated_s"] = simulated;
}
BENCHMARK(BM_Simulate30MinImuGnssOdometer)->Unit(benchmark::kSecond)->Iterations(1);

void BM_Truth30Min(benchmark::State& state) {
  const gvins::sim::Scenario sc = thirtyMinutes();
  for (auto _ : state) {
    const gvins::sim::TruthTrajectory truth(sc);
    benchmark::DoNotOptimize(truth.duration());
    state.counters["cvode_steps"] = static_cast<double>(truth.cvodeSteps());
  }
}
BENCHMARK(BM_Truth30Min)->Unit(benchmark::kSecond)->Iterations(1);

void BM_ExactImuIncrement(benchmark::State& state) {
  const gvins::sim::TruthTrajectory truth(thirtyMinutes());
  double t = 100.0;
  Eigen::Vector3d th, dv;
  for (auto _ : state) {
    gvins::sim::exactImuIncrement(truth, t, t + 0.005, &th, &dv);
    benchmark::DoNotOptimize(th);
    t += 0.005;
    if (t > 1700.0) t = 100.0;
  }
}
BENCHMARK(BM_ExactImuIncrement);

}  // namespace

BENCHMARK_MAIN();
