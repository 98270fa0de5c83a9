// INS mechanization (paper eq. 1) against exact IMU data: static for 1 h, an analytic moving trajectory, and the
// ablations that show each option matters.
#include "gvins/estimator/ins_mechanization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gvins/common/rotation.h"
#include "ins_test_trajectory.h"

namespace gvins {
namespace {

constexpr TimeNs kDtNs = 5'000'000;  // 200 Hz
constexpr double kDt = 0.005;

struct StaticResult {
  double pos_drift = 0.0;  // m
  double vel_drift = 0.0;  // m/s
  double att_drift = 0.0;  // rad
};

// A perfect IMU at rest at p_w with attitude rpy: Δθ = R^T ω_ie^w dt and Δv = -R^T g^w(p) dt exactly (rates are
// constant at rest, so the integral is rate × dt). Mechanized for `seconds` with the given options.
StaticResult runStatic(double lat_deg, const Eigen::Vector3d& p_w, const Eigen::Vector3d& rpy, double seconds,
                       InsOptions options) {
  const LocalFrame frame(Geodetic{lat_deg * kDegToRad, 114.0 * kDegToRad, 25.0});
  const Eigen::Matrix3d R = rotationFromEuler(rpy);
  ImuSample sample;
  sample.dt = kDt;
  sample.dtheta = R.transpose() * frame.earthRateW() * kDt;
  sample.dvel = -R.transpose() * frame.gravityW(p_w) * kDt;

  const InsMechanization ins(frame, options);
  NavState truth;
  truth.p_w_b = p_w;
  truth.q_w_b = Eigen::Quaterniond(R).normalized();
  NavState s = truth;
  ImuSample prev = sample;
  const long steps = std::lround(seconds / kDt);
  for (long k = 1; k <= steps; ++k) {
    ImuSample cur = sample;
    cur.t = k * kDtNs;
    s = ins.propagate(s, prev, cur, ImuBias{});
    prev = cur;
  }
  StaticResult r;
  r.pos_drift = (s.p_w_b - truth.p_w_b).norm();
  r.vel_drift = s.v_w_b.norm();
  r.att_drift = rotationAngleBetween(s.q_w_b, truth.q_w_b);
  return r;
}

const Eigen::Vector3d kStaticRpy(3.0 * kDegToRad, -5.0 * kDegToRad, 123.0 * kDegToRad);

TEST(InsMechanization, StaticOneHourAt30N) {
  const StaticResult r = runStatic(30.0, Eigen::Vector3d::Zero(), kStaticRpy, 3600.0, InsOptions{});
  EXPECT_LT(r.pos_drift, 1e-3);  // 1 mm after an hour at rest
  // Measured 5.5e-9 m and 0 rad: the integration is exact at rest up to rounding (doc/ins_mechanization.md §4).
  EXPECT_LT(r.pos_drift, 1e-6);
  EXPECT_LT(r.vel_drift, 1e-6);
  EXPECT_LT(r.att_drift, 1e-6);
  std::printf("static 1 h 30N: pos %.3e m, vel %.3e m/s, att %.3e rad\n", r.pos_drift, r.vel_drift, r.att_drift);
}

TEST(InsMechanization, StaticOneHourAt60N) {
  const StaticResult r = runStatic(60.0, Eigen::Vector3d::Zero(), kStaticRpy, 3600.0, InsOptions{});
  EXPECT_LT(r.pos_drift, 1e-3);
  EXPECT_LT(r.pos_drift, 1e-6);  // measured 4.9e-8 m
  EXPECT_LT(r.vel_drift, 1e-6);
  EXPECT_LT(r.att_drift, 1e-6);
  std::printf("static 1 h 60N: pos %.3e m, vel %.3e m/s, att %.3e rad\n", r.pos_drift, r.vel_drift, r.att_drift);
}

// Far from the origin the local vertical differs from w's down axis (~2.7e-4 rad at 1.7 km); gravity at the position
// keeps the static solution exact, the constant origin gravity (IC-GVINS' model) does not.
TEST(InsMechanization, StaticFarFromOriginNeedsGravityAtPosition) {
  const Eigen::Vector3d p(1500.0, -800.0, -40.0);
  const StaticResult exact = runStatic(30.0, p, kStaticRpy, 1200.0, InsOptions{});
  EXPECT_LT(exact.pos_drift, 1e-3);
  EXPECT_LT(exact.att_drift, 1e-6);
  InsOptions origin_gravity;
  origin_gravity.gravity_at_position = false;
  const StaticResult approx = runStatic(30.0, p, kStaticRpy, 60.0, origin_gravity);
  // Horizontal gravity error g·|p|/R ≈ 2.6e-3 m/s^2 -> ≈ 4.7 m after 60 s (the Coriolis term bends it slightly).
  EXPECT_GT(approx.pos_drift, 1.0);
  std::printf("static far: exact %.3e m; origin gravity 60 s %.3f m\n", exact.pos_drift, approx.pos_drift);
}

// Without the Earth-rotation terms the gyro's Earth rate (15 deg/h) is taken as body motion: the attitude turns and
// gravity leaks into the horizontal channels.
TEST(InsMechanization, StaticWithoutEarthRotationDrifts) {
  InsOptions no_earth;
  no_earth.earth_rotation = false;
  const StaticResult r = runStatic(30.0, Eigen::Vector3d::Zero(), kStaticRpy, 600.0, no_earth);
  EXPECT_GT(r.att_drift, 0.5 * wgs84::kOmegaIe * 600.0);  // the attitude follows the Earth rate (4.4e-2 rad)
  EXPECT_GT(r.pos_drift, 100.0);
  std::printf("static 10 min without Earth rotation: pos %.1f m, att %.3e rad\n", r.pos_drift, r.att_drift);
}

struct MovingResult {
  double pos = 0.0, vel = 0.0, att = 0.0;
};

MovingResult runMoving(double seconds, InsOptions options, double lat_deg = 30.0) {
  const LocalFrame frame(Geodetic{lat_deg * kDegToRad, 114.0 * kDegToRad, 25.0});
  const InsMechanization ins(frame, options);
  auto truth = [](double t) { return test::movingTruth(t); };
  NavState s = test::truthState(truth, 0);
  ImuSample prev = test::exactSample(frame, truth, -kDtNs, 0);
  const long steps = std::lround(seconds / kDt);
  for (long k = 1; k <= steps; ++k) {
    const ImuSample cur = test::exactSample(frame, truth, (k - 1) * kDtNs, k * kDtNs);
    s = ins.propagate(s, prev, cur, ImuBias{});
    prev = cur;
  }
  const NavState ref = test::truthState(truth, steps * kDtNs);
  MovingResult r;
  r.pos = (s.p_w_b - ref.p_w_b).norm();
  r.vel = (s.v_w_b - ref.v_w_b).norm();
  r.att = rotationAngleBetween(s.q_w_b, ref.q_w_b);
  return r;
}

TEST(InsMechanization, TruthModelIsSelfConsistent) {
  // The analytic body rate must be the derivative of the analytic attitude (central difference, h = 1e-5 s).
  for (double t : {0.0, 7.3, 41.9}) {
    const test::Kinematics k = test::movingTruth(t);
    const double h = 1e-5;
    const Eigen::Matrix3d Rp = test::movingTruth(t + h).R, Rm = test::movingTruth(t - h).R;
    const Eigen::Vector3d w_num = so3Log(Rm.transpose() * Rp) / (2.0 * h);
    EXPECT_LT((w_num - k.w_wb_b).norm(), 1e-8) << t;
    const Eigen::Vector3d v_num = (test::movingTruth(t + h).p - test::movingTruth(t - h).p) / (2.0 * h);
    EXPECT_LT((v_num - k.v).norm(), 1e-6) << t;
    const Eigen::Vector3d a_num = (test::movingTruth(t + h).v - test::movingTruth(t - h).v) / (2.0 * h);
    EXPECT_LT((a_num - k.a).norm(), 1e-6) << t;
  }
}

TEST(InsMechanization, MovingTrajectoryStaysOnTruth) {
  const MovingResult r = runMoving(60.0, InsOptions{});
  std::printf("moving 60 s: pos %.3e m, vel %.3e m/s, att %.3e rad\n", r.pos, r.vel, r.att);
  // Measured 2.1e-6 m, 1.4e-9 m/s, 2.4e-11 rad (second-order rotation terms and two-sample sculling/coning).
  EXPECT_LT(r.pos, 2e-5);
  EXPECT_LT(r.vel, 1e-7);
  EXPECT_LT(r.att, 1e-9);
}

TEST(InsMechanization, MovingTrajectoryAblations) {
  InsOptions no_earth;
  no_earth.earth_rotation = false;
  InsOptions origin_gravity;
  origin_gravity.gravity_at_position = false;
  InsOptions single_sample;
  single_sample.coning_sculling = false;
  const MovingResult full = runMoving(60.0, InsOptions{});
  const MovingResult e = runMoving(60.0, no_earth);
  const MovingResult g = runMoving(60.0, origin_gravity);
  const MovingResult c = runMoving(60.0, single_sample);
  std::printf("moving 60 s ablations: no Earth %.3e m, origin gravity %.3e m, no coning/sculling %.3e m\n", e.pos,
              g.pos, c.pos);
  EXPECT_GT(e.pos, 1000.0 * full.pos);
  EXPECT_GT(g.pos, 1000.0 * full.pos);
  EXPECT_GT(c.pos, 100.0 * full.pos);
}

// A sensor with bias and scale-factor errors, compensated with the true errors, mechanizes like the perfect sensor.
TEST(InsMechanization, BiasAndScaleCompensation) {
  const LocalFrame frame(Geodetic{30.0 * kDegToRad, 114.0 * kDegToRad, 25.0});
  const InsMechanization ins(frame);
  auto truth = [](double t) { return test::movingTruth(t); };
  ImuCompensation comp;
  comp.bias.gyro = Eigen::Vector3d(2e-4, -1e-4, 5e-5);
  comp.bias.accel = Eigen::Vector3d(0.02, -0.03, 0.05);
  comp.gyro_scale = Eigen::Vector3d(300e-6, -500e-6, 1000e-6);
  comp.accel_scale = Eigen::Vector3d(-200e-6, 400e-6, 800e-6);
  auto corrupt = [&](ImuSample s) {
    s.dtheta = (Eigen::Vector3d::Ones() + comp.gyro_scale).cwiseProduct(s.dtheta) + comp.bias.gyro * s.dt;
    s.dvel = (Eigen::Vector3d::Ones() + comp.accel_scale).cwiseProduct(s.dvel) + comp.bias.accel * s.dt;
    return s;
  };
  NavState ideal = test::truthState(truth, 0), real = ideal, uncompensated = ideal;
  ImuSample prev = test::exactSample(frame, truth, -kDtNs, 0);
  ImuSample prev_raw = corrupt(prev);
  for (long k = 1; k <= 2000; ++k) {
    const ImuSample cur = test::exactSample(frame, truth, (k - 1) * kDtNs, k * kDtNs);
    const ImuSample raw = corrupt(cur);
    ideal = ins.propagate(ideal, prev, cur, ImuBias{});
    real = ins.propagate(real, prev_raw, raw, comp);
    uncompensated = ins.propagate(uncompensated, prev_raw, raw, comp.bias);
    prev = cur;
    prev_raw = raw;
  }
  EXPECT_LT((real.p_w_b - ideal.p_w_b).norm(), 1e-9);
  EXPECT_LT(rotationAngleBetween(real.q_w_b, ideal.q_w_b), 1e-12);
  EXPECT_GT((uncompensated.p_w_b - ideal.p_w_b).norm(), 0.1);  // the scale factors alone matter
  // Compensation leaves a "no previous sample" marker alone.
  ImuSample none;
  none.dt = 0.0;
  none.dtheta.setConstant(1.0);
  EXPECT_EQ(comp.apply(none).dtheta, none.dtheta);
}

TEST(InsMechanization, MovingTrajectoryAt60N) {
  const MovingResult r = runMoving(60.0, InsOptions{}, 60.0);
  std::printf("moving 60 s at 60N: pos %.3e m, vel %.3e m/s, att %.3e rad\n", r.pos, r.vel, r.att);
  EXPECT_LT(r.pos, 2e-5);
  EXPECT_LT(r.att, 1e-9);
}

}  // namespace
}  // namespace gvins
