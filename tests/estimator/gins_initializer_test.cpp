// Initialization from rest (init.at_last_static): on exact Earth-aware data of a vehicle that stands still for
// 10 s and then accelerates smoothly, the first window node must be the last epoch the vehicle was at rest, with
// zero velocity and the right heading, and the window must then hold every second of the start-up. With the
// option off the first node is the epoch that gave the heading (the previous behaviour).
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>

#include <gtest/gtest.h>

#include "gvins/common/rotation.h"
#include "gvins/estimator/gins_estimator.h"
#include "ins_test_trajectory.h"

namespace gvins {
namespace {

constexpr double kT0 = 100.0;      // s, data start
constexpr double kMove = 110.0;    // s, motion onset (exactly on a GNSS second, the hardest case)
constexpr double kYaw = 40.0 * kDegToRad;

/// Static, then a jerk-limited start along kYaw: a(τ) = A (1 - cos(πτ/Tr)) / 2 for τ < Tr, then A.
test::Kinematics startFromRest(double t) {
  const double A = 0.5, Tr = 1.0, k = Tr / kPi;
  const double tau = std::max(0.0, t - kMove);
  double s = 0.0, v = 0.0, a = 0.0;
  if (tau < Tr) {
    a = 0.5 * A * (1.0 - std::cos(tau / k));
    v = 0.5 * A * (tau - k * std::sin(tau / k));
    s = 0.5 * A * (0.5 * tau * tau + k * k * (std::cos(tau / k) - 1.0));
  } else {
    const double sr = 0.5 * A * (0.5 * Tr * Tr - 2.0 * k * k), vr = 0.5 * A * Tr, d = tau - Tr;
    a = A;
    v = vr + A * d;
    s = sr + vr * d + 0.5 * A * d * d;
  }
  const Eigen::Vector3d dir(std::cos(kYaw), std::sin(kYaw), 0.0);
  test::Kinematics kin;
  kin.p = Eigen::Vector3d(3.0, -2.0, 0.5) + s * dir;
  kin.v = v * dir;
  kin.a = a * dir;
  kin.R = rotationFromEuler(Eigen::Vector3d(0.01, -0.02, kYaw));
  kin.w_wb_b = Eigen::Vector3d::Zero();
  return kin;
}

/// Time-reversed start: moving along kYaw, decelerating (the mirror of startFromRest) to rest at `t_stop`.
test::Kinematics stopAt(double t, double t_stop) {
  test::Kinematics k = startFromRest(kMove + (t_stop - t));
  const test::Kinematics k0 = startFromRest(kMove);
  k.p = k0.p + (k0.p - k.p);  // mirrored about the rest point: the vehicle arrives there
  k.a = -k.a;                 // v(t) = v_s(T - t) keeps its sign, a(t) = -a_s(T - t)
  return k;
}

struct InitRun {
  std::optional<TimeNs> first_node_t;  // window's first node when the first output appears
  size_t window_size_at_init = 0;
  NavState first_node;
  Eigen::Vector3d first_node_gyro_bias = Eigen::Vector3d::Zero();
  double final_yaw_err_deg = 0.0;
  GinsCounters counters;
};

/// `gyro_offset(t)`: added to the exact gyro rate of the sample ending at t (rad/s).
InitRun runStart(bool at_last_static, double duration_s = 25.0,
                 const std::function<Eigen::Vector3d(double)>& gyro_offset = nullptr) {
  const Geodetic origin{30.5 * kDegToRad, 114.3 * kDegToRad, 20.0};
  const LocalFrame frame(origin);
  GinsConfig cfg;
  cfg.gnss_lever_b = Eigen::Vector3d(-0.37, 0.008, -0.353);
  cfg.init_at_last_static = at_last_static;
  GinsEstimator est(cfg, origin);
  auto truth = [&](double t) { return startFromRest(t); };
  InitRun r;
  const TimeNs dt = kNsPerSecond / 200;
  const TimeNs t_begin = secondsToNs(kT0);
  std::optional<GinsOutput> last;
  for (TimeNs t = t_begin + dt; t <= t_begin + secondsToNs(duration_s); t += dt) {
    ImuSample sample = test::exactSample(frame, truth, t - dt, t, 2);
    if (gyro_offset) sample.dtheta += gyro_offset(nsToSeconds(t)) * sample.dt;
    const std::optional<GinsOutput> out = est.addImu(sample);
    if (out && !r.first_node_t) {
      r.first_node_t = est.window().node(0).t;
      r.window_size_at_init = est.window().size();
      r.first_node = est.window().node(0).nav();
      r.first_node_gyro_bias = est.window().node(0).bias().gyro;
    }
    if (out) last = out;
    if ((t - t_begin) % kNsPerSecond == 0) {
      const test::Kinematics k = truth(nsToSeconds(t));
      GnssFix fix;
      fix.t = t;
      fix.position = frame.toGeodetic(k.p + k.R * cfg.gnss_lever_b);
      fix.std_ned = Eigen::Vector3d::Constant(0.005);
      est.addGnss(fix);
    }
  }
  if (last) {
    const test::Kinematics k = truth(nsToSeconds(last->nav.t));
    const double yaw = eulerFromRotation(last->nav.q_w_b.toRotationMatrix())[2];
    r.final_yaw_err_deg = std::abs(wrapToPi(yaw - eulerFromRotation(k.R)[2])) * kRadToDeg;
  }
  r.counters = est.counters();
  return r;
}

TEST(GinsInitializer, StartFromRestPutsTheFirstNodeAtTheLastStaticEpoch) {
  const InitRun r = runStart(true);
  ASSERT_TRUE(r.first_node_t.has_value());
  // (109, 110] is the newest static second (it may hold a motion onset in general): its start is the epoch
  // known to be at rest.
  EXPECT_EQ(*r.first_node_t, secondsToNs(kMove - 1.0));
  EXPECT_EQ(startFromRest(nsToSeconds(*r.first_node_t)).v.norm(), 0.0);
  // The heading epoch (displacement ≥ 0.5 m in one second) comes 2-3 s after the onset: all seconds between
  // are in the window at once.
  EXPECT_GE(r.window_size_at_init, 3u);
  EXPECT_LT(r.first_node.v_w_b.norm(), 0.01);
  const test::Kinematics k = startFromRest(nsToSeconds(*r.first_node_t));
  EXPECT_LT(rotationAngleBetween(r.first_node.q_w_b, Eigen::Quaterniond(k.R)), 0.2 * kDegToRad);
  EXPECT_LT(r.final_yaw_err_deg, 0.02);
  // Every GNSS second from the first node on is a node (none lost in the hand-over).
  EXPECT_EQ(r.counters.nodes, r.counters.optimizations + 1);
  EXPECT_EQ(r.counters.nodes_without_gnss, 0);
}

TEST(GinsInitializer, TheGyroBiasIsTheMeanOverTheWholeStaticRunNotOneWindow) {
  // A gyro offset that changes sign every second: a one-second window sees +d or -d, the mean over the static
  // seconds before the motion (100..109 s, nine windows used) sees d/9 at most; the true bias is b.
  const Eigen::Vector3d b(3e-5, -2e-5, 4e-5), d(2e-4, 2e-4, 2e-4);
  const InitRun r = runStart(true, 25.0, [&](double t) {
    const double sign = static_cast<long long>(std::ceil(t)) % 2 == 0 ? 1.0 : -1.0;
    return t <= kMove ? Eigen::Vector3d(b + sign * d) : b;
  });
  ASSERT_TRUE(r.first_node_t.has_value());
  EXPECT_LT((r.first_node_gyro_bias - b).cwiseAbs().maxCoeff(), 0.2 * d.x());
}

TEST(GinsInitializer, WithoutTheOptionTheFirstNodeIsTheHeadingEpoch) {
  const InitRun r = runStart(false);
  ASSERT_TRUE(r.first_node_t.has_value());
  EXPECT_GT(*r.first_node_t, secondsToNs(kMove + 1.0));
  // The decision waits for init.min_moving_epochs fast intervals; the fixes after the heading epoch up to the
  // decision are in the window at once.
  EXPECT_EQ(r.window_size_at_init, static_cast<size_t>(GinsConfig().init_min_moving_epochs));
  // Its velocity is the GNSS displacement rate, not zero.
  EXPECT_GT(r.first_node.v_w_b.norm(), 0.4);
}

/// Newest-node pose covariance [δp, δθ] after `duration_s` of the turning truth of ins_test_trajectory.h (moving
/// start, 5 mm GNSS), with the given configuration changes; all zero if no covariance came.
Eigen::Matrix<double, 6, 6> poseCovarianceOnTurns(const std::function<void(GinsConfig&)>& adjust,
                                                  double duration_s = 60.0) {
  const Geodetic origin{30.5 * kDegToRad, 114.3 * kDegToRad, 20.0};
  const LocalFrame frame(origin);
  GinsConfig cfg;
  cfg.compute_covariance = true;
  adjust(cfg);
  GinsEstimator est(cfg, origin);
  Eigen::Matrix<double, 6, 6> cov = Eigen::Matrix<double, 6, 6>::Zero();
  est.on_optimization = [&](const OptimizationStats& st, const WindowNode&) {
    if (st.newest_pose_covariance) cov = *st.newest_pose_covariance;
  };
  auto truth = [](double t) { return test::movingTruth(t); };
  const TimeNs dt = kNsPerSecond / 200;
  const TimeNs t_begin = secondsToNs(kT0);
  for (TimeNs t = t_begin + dt; t <= t_begin + secondsToNs(duration_s); t += dt) {
    est.addImu(test::exactSample(frame, truth, t - dt, t));
    if ((t - t_begin) % kNsPerSecond == 0) {
      const test::Kinematics k = truth(nsToSeconds(t));
      GnssFix fix;
      fix.t = t;
      fix.position = frame.toGeodetic(k.p);
      fix.std_ned = Eigen::Vector3d::Constant(0.005);
      est.addGnss(fix);
    }
  }
  return cov;
}

/// Newest-node attitude variance (rad², trace of the δθ block), with the given unmodelled gyro scale-factor σ.
double attitudeVarianceOnTurns(double gyro_scale_std) {
  return poseCovarianceOnTurns([&](GinsConfig& c) { c.imu_noise.gyro_scale_std = gyro_scale_std; })
      .bottomRightCorner<3, 3>()
      .trace();
}

TEST(GinsEstimator, CorrelatedGnssShareIsAddedToThePositionCovarianceOnly) {
  const Eigen::Matrix<double, 6, 6> white = poseCovarianceOnTurns([](GinsConfig&) {});
  const Eigen::Matrix<double, 6, 6> half =
      poseCovarianceOnTurns([](GinsConfig& c) { c.gnss_correlated_variance_fraction = 0.5; });
  ASSERT_GT(white.trace(), 0.0);
  // The same solve (the share changes no weight), plus half the newest fix's variance (5 mm) on each position axis.
  Eigen::Matrix<double, 6, 6> expected = white;
  expected.topLeftCorner<3, 3>() += Eigen::Matrix3d::Identity() * 0.5 * 0.005 * 0.005;
  EXPECT_LT((half - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(GinsEstimator, UnmodelledGyroScaleFactorWidensTheAttitudeCovariance) {
  const double v0 = attitudeVarianceOnTurns(0.0);
  const double v1 = attitudeVarianceOnTurns(1e-2);
  ASSERT_GT(v0, 0.0);
  std::printf("attitude variance trace %.3e -> %.3e rad^2\n", v0, v1);
  // The truth turns at ~3-8 deg/s: 1 % adds ~(1e-2 · 0.1 rad)² = 1e-6 rad² per second to each axis, more than
  // the converged window's attitude variance with 5 mm GNSS.
  EXPECT_GT(v1, 1.5 * v0);
}

TEST(GinsEstimator, NodesBetweenStaticIntervalsAtAStopGetZeroVelocity) {
  const Geodetic origin{30.5 * kDegToRad, 114.3 * kDegToRad, 20.0};
  const LocalFrame frame(origin);
  const double t_stop = 112.0;
  GinsConfig cfg;
  GinsEstimator est(cfg, origin);
  auto truth = [&](double t) { return stopAt(t, t_stop); };
  const TimeNs dt = kNsPerSecond / 200;
  const TimeNs t_begin = secondsToNs(kT0);
  for (TimeNs t = t_begin + dt; t <= t_begin + secondsToNs(24.5); t += dt) {
    est.addImu(test::exactSample(frame, truth, t - dt, t, 2));
    if ((t - t_begin) % kNsPerSecond == 0) {
      GnssFix fix;
      fix.t = t;
      fix.position = frame.toGeodetic(truth(nsToSeconds(t)).p);
      fix.std_ned = Eigen::Vector3d::Constant(0.005);
      est.addGnss(fix);
    }
  }
  ASSERT_EQ(est.status(), GinsStatus::kRunning);
  const GinsWindow& w = est.window();
  int at_rest = 0;
  for (size_t i = 0; i < w.size(); ++i) {
    const WindowNode& n = w.node(i);
    const double t = nsToSeconds(n.t);
    // (111, 112] holds the end of the deceleration, so 113 s is the first node with static intervals on both
    // sides; the newest node has no interval after it yet.
    const bool expected = t >= t_stop + 1.0 - 1e-9 && i + 1 < w.size();
    EXPECT_EQ(n.at_rest, expected) << "node at " << t << " s";
    if (n.at_rest) {
      ++at_rest;
      EXPECT_LT(n.nav().v_w_b.norm(), 1e-3);
    }
  }
  EXPECT_GE(at_rest, 10);
}

}  // namespace
}  // namespace gvins
