// End-to-end GNSS/INS on exact Earth-aware data (tests/estimator/exact_imu.h): a moving start (velocity from
// GNSS, not zero), RTK-like fixes, noise-free IMU. The INS output must stay on the truth.
#include "gvins/estimator/gins_estimator.h"

#include <cstdio>
#include <cstdlib>
#include <random>

#include <gtest/gtest.h>

#include "exact_imu.h"
#include "gvins/common/error.h"
#include "gvins/common/rotation.h"

namespace gvins {
namespace {

struct RunResult {
  double max_pos_err = 0.0;
  double max_att_err = 0.0;
  double max_vel_err = 0.0;
  int outputs_checked = 0;
  double late_pos_err = 0.0;  // after 30 s (converged heading and gyro bias)
  double late_att_err = 0.0;
  GinsCounters counters;
  GinsStatus status = GinsStatus::kWaitingForGnss;
};

RunResult runExact(double duration, double gnss_noise, bool odometer, bool earth_rotation, unsigned seed,
                   const std::function<void(GnssFix&, int)>& corrupt = nullptr,
                   const std::function<bool(size_t)>& drop_imu = nullptr) {
  const Geodetic origin{30.5 * kDegToRad, 114.3 * kDegToRad, 20.0};
  const LocalFrame frame(origin);
  test::MotionParams m;
  m.omega_ie_w = frame.earthRateW();
  m.frame = &frame;
  const double t0 = 100.0;
  const test::ExactRun run = test::generateExactRun(m, duration, t0, Eigen::Vector3d(5.0, 3.0, -1.0));
  GinsConfig cfg;
  cfg.gnss_lever_b = Eigen::Vector3d(-0.37, 0.008, 0.353);
  cfg.odometer_enabled = odometer;
  cfg.odometer.lever_b = m.lever_b;
  cfg.earth_rotation = earth_rotation;
  GinsEstimator est(cfg, origin);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  RunResult res;
  for (size_t k = 0; k < run.samples.size(); ++k) {
    ImuSample s = run.samples[k];
    if (odometer) s.odometer_speed = run.odo_speeds[k];
    if (drop_imu && drop_imu(k)) continue;
    const std::optional<GinsOutput> out = est.addImu(s);
    const NavState& truth = run.states[k + 1];
    const double t_rel = nsToSeconds(s.t) - t0;
    if (out && t_rel > 10.0) {
      res.max_pos_err = std::max(res.max_pos_err, (out->nav.p_w_b - truth.p_w_b).norm());
      res.max_vel_err = std::max(res.max_vel_err, (out->nav.v_w_b - truth.v_w_b).norm());
      res.max_att_err = std::max(res.max_att_err, rotationAngleBetween(out->nav.q_w_b, truth.q_w_b));
      ++res.outputs_checked;
      if (t_rel > 30.0) {
        res.late_pos_err = std::max(res.late_pos_err, (out->nav.p_w_b - truth.p_w_b).norm());
        res.late_att_err = std::max(res.late_att_err, rotationAngleBetween(out->nav.q_w_b, truth.q_w_b));
      }
      if (std::getenv("GVINS_DEBUG_TEST") && std::fmod(t_rel, 1.0) < 1e-6)
        std::fprintf(stderr, "t %.0f pos %.4f vel %.4f att %.4f deg bg %.2e\n", t_rel,
                     (out->nav.p_w_b - truth.p_w_b).norm(), (out->nav.v_w_b - truth.v_w_b).norm(),
                     rotationAngleBetween(out->nav.q_w_b, truth.q_w_b) * kRadToDeg, out->bias.gyro.norm());
    }
    const double rem = std::fmod(t_rel, 1.0);
    if (std::min(rem, 1.0 - rem) < 1e-6 && t_rel > 0.5) {
      GnssFix fix;
      fix.t = s.t;
      Eigen::Vector3d ant = truth.p_w_b + truth.q_w_b * cfg.gnss_lever_b;
      for (int i = 0; i < 3; ++i) ant[i] += gnss_noise * n01(rng);
      fix.position = frame.toGeodetic(ant);
      fix.std_ned = Eigen::Vector3d::Constant(std::max(gnss_noise, 0.005));
      if (corrupt) corrupt(fix, static_cast<int>(std::lround(t_rel)));
      est.addGnss(fix);
    }
  }
  res.counters = est.counters();
  res.status = est.status();
  return res;
}

TEST(GinsEstimator, MovingStartNoiseFreeStaysOnTruth) {
  const RunResult r = runExact(40.0, 0.0, false, true, 1);
  EXPECT_EQ(r.status, GinsStatus::kRunning);
  EXPECT_GT(r.outputs_checked, 5000);
  EXPECT_LT(r.max_pos_err, 0.01);
  EXPECT_LT(r.max_vel_err, 0.01);
  // Moving start: the heading from the GNSS displacement is refined within ~20 s.
  EXPECT_LT(r.max_att_err, 1.0 * kDegToRad);
  EXPECT_LT(r.late_pos_err, 0.002);
  EXPECT_LT(r.late_att_err, 0.003 * kDegToRad);
  EXPECT_EQ(r.counters.nodes, r.counters.optimizations + 1);
}

TEST(GinsEstimator, RejectsBadFixesAndCatchesJumps) {
  const RunResult r = runExact(40.0, 0.01, false, true, 2, [](GnssFix& f, int sec) {
    if (sec == 12) f.std_ned.x() = 0.0;                        // σ = 0
    if (sec == 14) f.position.lat = std::nan("");              // NaN
    if (sec == 16) f.std_ned = Eigen::Vector3d::Constant(25);  // above 20 m
    if (sec == 20) f.position.h += 5.0;                        // jump with an honest-looking σ
  });
  EXPECT_EQ(r.counters.gnss_rejected_sigma_zero, 1);
  EXPECT_EQ(r.counters.gnss_rejected_not_finite, 1);
  EXPECT_EQ(r.counters.gnss_rejected_std, 1);
  EXPECT_GE(r.counters.gnss_downweighted, 1);
  EXPECT_GE(r.counters.nodes_without_gnss, 3);
  EXPECT_LT(r.max_pos_err, 0.3);
  EXPECT_LT(r.late_pos_err, 0.05);
}

TEST(GinsEstimator, TimeGoingBackwardsIsAnError) {
  GinsEstimator est(GinsConfig{});
  ImuSample s;
  s.t = secondsToNs(10.0);
  s.dt = 0.005;
  est.addImu(s);
  s.t = secondsToNs(9.0);
  EXPECT_THROW(est.addImu(s), InputError);
}

TEST(GinsEstimator, ReportsWaitingForGnssWithoutFixes) {
  GinsEstimator est(GinsConfig{});
  ImuSample s;
  s.dt = 0.005;
  s.dvel = Eigen::Vector3d(0, 0, -9.8 * 0.005);
  for (int k = 1; k <= 400; ++k) {
    s.t = secondsToNs(10.0 + k * 0.005);
    EXPECT_FALSE(est.addImu(s).has_value());
  }
  EXPECT_EQ(est.status(), GinsStatus::kWaitingForGnss);
  EXPECT_EQ(toString(est.status()), "waiting: no GNSS");
}

}  // namespace
}  // namespace gvins

namespace gvins {
namespace {

TEST(GinsEstimator, RecoversFromAnImuGapWithLostIncrements) {
  // 0.3 s of IMU samples lost at 30.2 s: the sample after the gap covers only its own 5 ms, the buffer bridges
  // the hole, the preintegration across it is de-weighted and GNSS pulls the state back.
  const RunResult r = runExact(50.0, 0.0, false, true, 4, nullptr, [](size_t k) { return k >= 6040 && k < 6100; });
  EXPECT_EQ(r.counters.imu_gaps, 1);
  EXPECT_EQ(r.status, GinsStatus::kRunning);
  EXPECT_LT(r.max_pos_err, 0.01);
}

TEST(GinsEstimator, OdometerTermOnExactDataAndGnssOutage) {
  // GNSS missing from 25 s to 40 s (NaN fixes are rejected): INS + odometer keep the output on the truth.
  const RunResult r = runExact(50.0, 0.0, true, true, 3, [](GnssFix& f, int sec) {
    if (sec >= 25 && sec < 40) f.position.lat = std::nan("");
  });
  EXPECT_EQ(r.counters.gnss_rejected_not_finite, 15);
  EXPECT_GE(r.counters.nodes_without_gnss, 15);
  EXPECT_LT(r.max_pos_err, 0.02);
  EXPECT_LT(r.late_att_err, 0.01 * kDegToRad);
}

}  // namespace
}  // namespace gvins
