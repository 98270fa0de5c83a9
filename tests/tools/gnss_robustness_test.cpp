// The GNSS side of the estimator against hostile fixes, on one simulated ci_gins run (20 s static start, then
// a loop): a tiny or denormal reported σ, a wrong fix during the static start and while moving, a wrong first
// fix, and too few fixes to initialize from. Each mutated run is compared with the clean run against the truth.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "ci_gins_simulation.h"
#include "gvins/common/measurement_stream.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/gins_scenario.h"
#include "gvins/tools/run_anomalies.h"
#include "gvins/tools/run_config.h"

namespace gvins {
namespace {


/// The first 45 s of the simulation (20 s static, 25 s of the loop): enough to initialize and to see recovery.
struct Fixture {
  const sim::Scenario& sc;
  const sim::Simulator* sim;
  GinsConfig cfg;
  std::vector<ImuSample> imu;
  std::vector<GnssFix> gnss;
};

constexpr double kDataS = 45.0;

const Fixture& fixture() {
  static const Fixture f = [] {
    const test::CiGinsSimulation& s = test::ciGinsSimulation();
    Fixture x{s.scenario, s.sim.get(), tools::runConfigForDataset(s.sim->sensors()).estimator, {}, {}};
    const TimeNs end = s.scenario.start_time + secondsToNs(kDataS);
    for (const ImuSample& m : s.sim->data().imu)
      if (m.t <= end) x.imu.push_back(m);
    for (const GnssFix& g : s.sim->data().gnss)
      if (g.t <= end) x.gnss.push_back(g);
    return x;
  }();
  return f;
}

struct RunFigures {
  tools::GinsRunResult run;
  double ate_m = std::nan("");       ///< position RMSE against the truth, no alignment (m)
  double max_last_10s_m = std::nan("");  ///< largest position error over the last 10 s (m): did it recover?
};

RunFigures runWith(const std::vector<GnssFix>& gnss, const GinsConfig& cfg) {
  const Fixture& f = fixture();
  std::vector<Measurement> all(f.imu.begin(), f.imu.end());
  all.insert(all.end(), gnss.begin(), gnss.end());
  VectorStream stream(std::move(all));
  RunFigures r;
  r.run = tools::runGins(stream, cfg);
  if (r.run.trajectory.empty()) return r;
  double sse = 0.0;
  r.max_last_10s_m = 0.0;
  const TimeNs end = r.run.trajectory.back().t;
  for (const StampedPose& p : r.run.trajectory) {
    const double e = (p.p - f.sim->truth().atTime(p.t).p_w).norm();
    sse += e * e;
    if (p.t >= end - secondsToNs(10.0)) r.max_last_10s_m = std::max(r.max_last_10s_m, e);
  }
  r.ate_m = std::sqrt(sse / static_cast<double>(r.run.trajectory.size()));
  return r;
}

const RunFigures& clean() {
  static const RunFigures r = runWith(fixture().gnss, fixture().cfg);
  return r;
}

/// The index of the first fix at or after `seconds` from the start of the scenario.
size_t epochAt(double seconds) {
  const std::vector<GnssFix>& g = fixture().gnss;
  const TimeNs t = fixture().sc.start_time + secondsToNs(seconds);
  size_t i = 0;
  while (i < g.size() && g[i].t < t) ++i;
  return i;
}

/// A mutated run is "as good as clean": its ATE within 20 % (+1 cm) of the clean run's, and recovered at the end.
void expectAsGoodAsClean(const RunFigures& r, const std::string& what) {
  ASSERT_FALSE(r.run.trajectory.empty()) << what << ": " << r.run.failure;
  ASSERT_FALSE(clean().run.trajectory.empty());
  EXPECT_LE(r.ate_m, 1.2 * clean().ate_m + 0.01) << what << " (clean " << clean().ate_m << " m)";
  EXPECT_LE(r.max_last_10s_m, 1.2 * clean().max_last_10s_m + 0.01) << what;
}

TEST(GnssRobustness, CleanRunIsAccurate) {
  // The reference of every comparison below; the scenario's own bound is 0.05 m.
  ASSERT_FALSE(clean().run.trajectory.empty()) << clean().run.failure;
  EXPECT_LT(clean().ate_m, 0.05);
  EXPECT_EQ(clean().run.counters.gnss_rejected_outlier, 0);
  EXPECT_EQ(clean().run.counters.gnss_sigma_floored, 0);
}

TEST(GnssRobustness, TinyOrDenormalSigmaIsFlooredNotTrusted) {
  // Before: σ 1e-10 / 1e-20 on one epoch gave ATE 0.16 / 114 / 150 m, and 1e-310 aborted (non-finite weight).
  struct Case {
    double sigma, at_s;
  };
  for (const Case c : {Case{1e-10, 35.0}, Case{1e-20, 35.0}, Case{1e-310, 10.0}}) {  // moving; static start
    std::vector<GnssFix> g = fixture().gnss;
    g[epochAt(c.at_s)].std_ned = Eigen::Vector3d::Constant(c.sigma);
    const RunFigures r = runWith(g, fixture().cfg);
    char what_buf[64];
    std::snprintf(what_buf, sizeof what_buf, "sigma %g m at %g s", c.sigma, c.at_s);
    const std::string what = what_buf;
    expectAsGoodAsClean(r, what);
    EXPECT_EQ(r.run.counters.gnss_sigma_floored, 1) << what;
  }
}

TEST(GnssRobustness, WrongFixIsRefusedAndCounted) {
  // Before: one epoch 555 m off during the static start gave ATE 8 m that never recovered (the initializer took
  // the jump for motion and its heading from it).
  struct Case {
    double at_s;
    const char* what;
  };
  for (const Case c : {Case{10.0, "static start"}, Case{0.0, "first fix"}, Case{35.0, "moving"}}) {
    std::vector<GnssFix> g = fixture().gnss;
    g[epochAt(c.at_s)].position.lat += 555.0 / 6.37e6;  // 555 m north
    const RunFigures r = runWith(g, fixture().cfg);
    expectAsGoodAsClean(r, c.what);
    EXPECT_GE(r.run.counters.gnss_rejected_outlier, 1) << c.what;
    EXPECT_LE(r.run.counters.gnss_rejected_outlier, 2) << c.what;  // the wrong fix, at most one neighbour
  }
}

TEST(GnssRobustness, PersistentShiftIsNotLockedOut) {
  // A lasting 20 m change of the GNSS position (a new reference, or an INS that is off after an IMU fault looks
  // the same to the gate): at most two fixes are refused, then consecutive consistent fixes carry the rest into
  // the window (or the re-initialization below).
  const Eigen::Vector3d shift(20.0, 0.0, 0.0);
  std::vector<GnssFix> g = fixture().gnss;
  for (size_t i = epochAt(32.0); i < g.size(); ++i) g[i].position.lat += shift.x() / 6.37e6;
  const RunFigures r = runWith(g, fixture().cfg);
  ASSERT_FALSE(r.run.trajectory.empty()) << r.run.failure;
  EXPECT_GE(r.run.counters.gnss_rejected_outlier, 1);
  EXPECT_LE(r.run.counters.gnss_rejected_outlier, 2);
  // Five fixes in a row that disagree by far re-initialize the estimator from GNSS (reinit.fixes): it then
  // follows the shifted fixes at once; each re-initialization spends the fix it restarts from.
  const int reinit = r.run.counters.reinitializations;
  EXPECT_LE(reinit, 1);
  EXPECT_LE(r.run.counters.gnss_used, clean().run.counters.gnss_used - r.run.counters.gnss_rejected_outlier);
  EXPECT_GE(r.run.counters.gnss_used, clean().run.counters.gnss_used - r.run.counters.gnss_rejected_outlier - reinit);
  const StampedPose& last = r.run.trajectory.back();
  const Eigen::Vector3d shifted_truth = fixture().sim->truth().atTime(last.t).p_w + shift;
  EXPECT_LE((last.p - shifted_truth).norm(), 0.3) << "the estimate does not follow the shifted GNSS (measured 0.09 m)";
}

TEST(GnssRobustness, FixesOffTheImuClockAreFlaggedInTheSummary) {
  // Every fix stamped 1 s early (a receiver clock or a time-system mix-up): the fixes agree with each other, so no
  // single one is an outlier, but not with the IMU. Before, the run gave ATE 1.3 m and a summary without a word.
  const std::vector<std::string> none = tools::runAnomalies(clean().run, fixture().cfg);
  EXPECT_TRUE(none.empty()) << tools::formatAnomalies(none);
  std::vector<GnssFix> g = fixture().gnss;
  for (GnssFix& f : g) f.t -= secondsToNs(1.0);
  const RunFigures r = runWith(g, fixture().cfg);
  ASSERT_FALSE(r.run.trajectory.empty()) << r.run.failure;
  const std::string anomalies = tools::formatAnomalies(tools::runAnomalies(r.run, fixture().cfg));
  EXPECT_NE(anomalies.find("disagree with the IMU"), std::string::npos) << anomalies;
  // The same data stamped right: a 10 ms error stays inside the noise and is not flagged.
  for (GnssFix& f : g) f.t += secondsToNs(1.0) - secondsToNs(0.01);
  const RunFigures small = runWith(g, fixture().cfg);
  EXPECT_EQ(tools::formatAnomalies(tools::runAnomalies(small.run, fixture().cfg)), "anomalies: none");
}

TEST(GnssRobustness, DoesNotInitializeFromTooFewFixes) {
  // Before: a gnss.pos with only 2 epochs initialized and gave ATE 114 m.
  const std::vector<GnssFix>& all = fixture().gnss;
  for (const double at_s : {0.0, 25.0}) {  // static, moving
    const size_t i = epochAt(at_s);
    const std::vector<GnssFix> g(all.begin() + static_cast<long>(i), all.begin() + static_cast<long>(i) + 2);
    const RunFigures r = runWith(g, fixture().cfg);
    EXPECT_TRUE(r.run.trajectory.empty()) << "initialized from 2 fixes at " << at_s << " s, ATE " << r.ate_m;
    EXPECT_NE(r.run.failure.find("only 2 GNSS fixes within the IMU data"), std::string::npos) << r.run.failure;
  }
}

}  // namespace
}  // namespace gvins
