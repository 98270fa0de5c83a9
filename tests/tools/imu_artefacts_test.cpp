// A simulated ci_gins log edited the way real IMU logs look (stamps off the GNSS second grid, jitter, a lost
// block, gaps while moving, single corrupted increments), run in-process through the GNSS/INS runner and
// compared with the simulator truth and with the clean run. No alignment: the w frame is the scenario's.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "gvins/simulator/simulator.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/gins_scenario.h"
#include "gvins/tools/run_config.h"

namespace gvins {
namespace {


struct Sim {
  sim::Scenario sc;
  std::unique_ptr<sim::Simulator> sim;
};

const Sim& simulated() {
  static const Sim s = [] {
    Sim r;
    r.sc = sim::loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml", GVINS_SOURCE_DIR);
    r.sim = std::make_unique<sim::Simulator>(r.sc);
    return r;
  }();
  return s;
}

double routeTime(TimeNs t) { return nsToSeconds(t - simulated().sc.start_time); }

struct Figures {
  tools::GinsRunResult run;
  double ate = std::numeric_limits<double>::infinity();  ///< RMS position error of every output (m)
  double max_in_window = 0.0;                             ///< max position error inside [a, b] (route s)
  double first_output_s = std::numeric_limits<double>::infinity();
};

/// Runs the estimator on an edited IMU log (GNSS as simulated, the odometer as given or as simulated) and evaluates
/// it against the truth.
Figures runWith(const std::vector<ImuSample>& imu, double a = 0.0, double b = 0.0,
                const std::vector<OdometerSample>* odometer = nullptr) {
  const Sim& s = simulated();
  std::vector<Measurement> all;
  // What the i2Nav readers do: dt is the time since the previous line.
  for (size_t k = 0; k < imu.size(); ++k) {
    ImuSample x = imu[k];
    if (k > 0) x.dt = nsToSeconds(x.t - imu[k - 1].t);
    all.emplace_back(x);
  }
  for (const GnssFix& g : s.sim->data().gnss) all.emplace_back(g);
  for (const OdometerSample& o : odometer ? *odometer : s.sim->data().odometer) all.emplace_back(o);
  VectorStream stream(std::move(all));
  Figures f;
  f.run = tools::runGins(stream, tools::runConfigForDataset(s.sim->sensors()).estimator);
  double sum = 0.0;
  for (const StampedPose& p : f.run.trajectory) {
    const double e = (p.p - s.sim->truth().atTime(p.t).p_w).norm();
    sum += e * e;
    const double tr = routeTime(p.t);
    f.first_output_s = std::min(f.first_output_s, tr);
    if (tr >= a && tr <= b) f.max_in_window = std::max(f.max_in_window, e);
  }
  if (!f.run.trajectory.empty()) f.ate = std::sqrt(sum / static_cast<double>(f.run.trajectory.size()));
  return f;
}

void print(const char* name, const Figures& f) {
  const GinsCounters& c = f.run.counters;
  std::printf("%s: first output %.2f s, ATE %.4f m, window max %.4f m, status %s, rejected %d, lost %d / %.3f s, "
              "not bridged %d, reinit %d (gnss %d)\n",
              name, f.first_output_s, f.ate, f.max_in_window, toString(f.run.status).c_str(), c.imu_samples_rejected,
              c.imu_lost_samples, c.imu_lost_s, c.imu_gaps_not_bridged, c.reinitializations,
              c.reinit_gnss_disagreement);
}

const Figures& clean() {
  static const Figures f = runWith(simulated().sim->data().imu);
  return f;
}

/// Index of the first IMU sample at or after route time t.
size_t indexAt(double t) {
  const std::vector<ImuSample>& imu = simulated().sim->data().imu;
  return static_cast<size_t>(std::lower_bound(imu.begin(), imu.end(), t,
                                              [](const ImuSample& s, double x) { return routeTime(s.t) < x; }) -
                             imu.begin());
}

TEST(ImuArtefacts, OffGridJitteredStampsAndALostBlockStayWithinTenPercentOfClean) {
  print("clean", clean());
  ASSERT_EQ(clean().run.status, GinsStatus::kRunning);
  std::vector<ImuSample> imu = simulated().sim->data().imu;
  std::mt19937 rng(11);
  std::uniform_int_distribution<TimeNs> jitter(-200'000, 200'000);
  for (ImuSample& s : imu) s.t += -588'000 + jitter(rng);  // real i2Nav logs: 456300.004412 and so on
  const size_t k = indexAt(50.0);                          // moving at 1.5 m/s
  imu.erase(imu.begin() + static_cast<long>(k), imu.begin() + static_cast<long>(k + 200));  // 1 s lost
  const Figures f = runWith(imu, 49.0, 56.0);
  print("off grid, jitter, lost block", f);
  EXPECT_EQ(f.run.status, GinsStatus::kRunning);
  EXPECT_NEAR(f.first_output_s, clean().first_output_s, 0.01);
  EXPECT_EQ(f.run.counters.imu_lost_samples, 200);
  EXPECT_NEAR(f.run.counters.imu_lost_s, 1.0, 0.002);
  EXPECT_LE(f.ate, 1.1 * clean().ate);
  EXPECT_LE(f.max_in_window, 0.5);
}

TEST(ImuArtefacts, GapsWhileMovingAreBridgedOrReinitialized) {
  // 2 s: bridged and de-weighted. 30 s: beyond imu_checks.max_gap_s, the estimator re-initializes while moving.
  for (const double len : {2.0, 30.0}) {
    std::vector<ImuSample> imu = simulated().sim->data().imu;
    const size_t k = indexAt(40.0);
    imu.erase(imu.begin() + static_cast<long>(k), imu.begin() + static_cast<long>(k + len * 200));
    const Figures f = runWith(imu, 40.0 + len, 40.0 + len + 5.0);
    print(len < 10 ? "gap 2 s" : "gap 30 s", f);
    EXPECT_EQ(f.run.status, GinsStatus::kRunning) << len;
    EXPECT_EQ(f.run.counters.reinitializations, len < 10 ? 0 : 1) << len;
    EXPECT_LE(f.max_in_window, len < 10 ? 0.5 : 1.0) << len;
  }
}

TEST(ImuArtefacts, SingleSpikesWhileMovingAreRejected) {
  // One Δv of 2, 10 and 1000 m/s while moving (before: ATE 2.8 m / 217 m / 28 km, never recovering).
  std::vector<ImuSample> imu = simulated().sim->data().imu;
  imu[indexAt(40.0)].dvel.x() += 2.0;
  imu[indexAt(50.0)].dvel.y() += 10.0;
  imu[indexAt(60.0)].dvel.x() -= 1000.0;
  const Figures f = runWith(imu);
  print("spikes 2, 10, 1000 m/s", f);
  EXPECT_EQ(f.run.counters.imu_samples_rejected, 3);
  EXPECT_EQ(f.run.counters.reinitializations, 0);
  EXPECT_LE(f.ate, 1.1 * clean().ate);
}

TEST(ImuArtefacts, AnImplausibleOdometerSpeedIsRejectedNotFused) {
  // One odometer record of 1e6 m/s while moving (found by the mutation campaign): before, ATE 5 m and a
  // re-initialization; now the record is refused, counted, and the run is as good as clean.
  const Sim& s = simulated();
  const Figures clean = runWith(s.sim->data().imu);
  std::vector<OdometerSample> odo = s.sim->data().odometer;
  size_t k = 0;
  while (k < odo.size() && routeTime(odo[k].t) < 40.0) ++k;
  ASSERT_LT(k, odo.size());
  odo[k].speed *= 1e6;
  const Figures f = runWith(s.sim->data().imu, 0.0, 0.0, &odo);
  EXPECT_EQ(f.run.counters.odometer_rejected, 1);
  EXPECT_EQ(f.run.counters.reinitializations, 0);
  EXPECT_LE(f.ate, 1.1 * clean.ate + 0.005) << "clean " << clean.ate;
}

}  // namespace
}  // namespace gvins
