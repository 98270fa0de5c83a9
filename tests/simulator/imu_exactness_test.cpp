// Exactness of the simulated IMU: quadrature convergence, static readings (Earth rate, gravity), consistency
// of the angular rate with the attitude, and a round trip of noise-free increments through a precise
// reference strapdown mechanization in w (Earth rotation, Coriolis, position-dependent normal gravity) written
// here for the test (the estimator's own mechanization is checked in tests/tools once it exists).
#include <cmath>

#include <gtest/gtest.h>

#include "gvins/common/rotation.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/sensor_models.h"
#include "gvins/simulator/simulator.h"
#include "gvins/simulator/truth_trajectory.h"

namespace gvins::sim {
namespace {

// The 10-minute noise-free route with turns, stops, slopes and bumps (scenarios/roundtrip_10min.yaml), started
// `start_ne` north/east of the origin.
Scenario tenMinuteRoute(const Eigen::Vector2d& start_ne = Eigen::Vector2d::Zero()) {
  Scenario sc = loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/roundtrip_10min.yaml");
  sc.route.start_ne = start_ne;
  return sc;
}

// Reference mechanization in the Earth-fixed w frame (NED at the origin). Attitude: two-sample coning,
// R_k = Exp(-ω_ie h) R_{k-1} Exp(φ). Velocity: rotation + two-sample sculling, Earth-rotation correction of the
// specific-force increment, gravity and Coriolis at the predicted midpoint. Position: trapezoid.
struct RefState {
  Eigen::Vector3d p, v;
  Eigen::Matrix3d R;
};

void refStep(const LocalFrame& frame, const ImuSample& prev, const ImuSample& cur, RefState* s) {
  const double h = cur.dt;
  const Eigen::Vector3d& w_ie = frame.earthRateW();
  const Eigen::Vector3d phi = cur.dtheta + prev.dtheta.cross(cur.dtheta) / 12.0;
  const Eigen::Vector3d dv_b =
      cur.dvel + 0.5 * cur.dtheta.cross(cur.dvel) + (prev.dtheta.cross(cur.dvel) + prev.dvel.cross(cur.dtheta)) / 12.0;
  const Eigen::Vector3d zeta = w_ie * h;
  const Eigen::Vector3d dv_sf = s->R * dv_b - 0.5 * zeta.cross(s->R * dv_b);
  // Predict the midpoint for gravity and Coriolis.
  const Eigen::Vector3d g0 = frame.gravityW(s->p);
  const Eigen::Vector3d v_pred = s->v + dv_sf + (g0 - 2.0 * w_ie.cross(s->v)) * h;
  const Eigen::Vector3d v_mid = 0.5 * (s->v + v_pred);
  const Eigen::Vector3d p_mid = s->p + 0.5 * h * v_mid;
  const Eigen::Vector3d v_new = s->v + dv_sf + (frame.gravityW(p_mid) - 2.0 * w_ie.cross(v_mid)) * h;
  s->p += 0.5 * h * (s->v + v_new);
  s->v = v_new;
  s->R = so3Exp(-zeta) * s->R * so3Exp(phi);
}

TEST(ImuExactness, QuadratureConverged) {
  // Over bumps, turns, ramps and (ci_bumps) vibration: one 4-point Gauss-Legendre panel vs eight.
  for (const bool vibration : {false, true}) {
    const Scenario sc =
        vibration ? loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_bumps.yaml") : tenMinuteRoute();
    const TruthTrajectory truth(sc);
    double max_th = 0.0, max_dv = 0.0;
    for (double t = 15.0; t < truth.duration() - 1.0; t += vibration ? 0.0737 : 0.737) {
      Eigen::Vector3d th1, dv1, th8, dv8;
      exactImuIncrement(truth, t, t + 0.005, &th1, &dv1, 1);
      exactImuIncrement(truth, t, t + 0.005, &th8, &dv8, 8);
      max_th = std::max(max_th, (th1 - th8).norm());
      max_dv = std::max(max_dv, (dv1 - dv8).norm());
    }
    std::printf("quadrature (%s): |dtheta| %.2e rad, |dvel| %.2e m/s\n",
                vibration ? "ci_bumps, vibration" : "roundtrip", max_th, max_dv);
    EXPECT_LT(max_th, 1e-13);
    EXPECT_LT(max_dv, 1e-12);
  }
}

TEST(ImuExactness, StaticReadsEarthRateAndGravity) {
  const Scenario sc = tenMinuteRoute();
  const TruthTrajectory truth(sc);
  Eigen::Vector3d th, dv;
  exactImuIncrement(truth, 5.0, 5.005, &th, &dv);
  const TruthState s = truth.at(5.0);
  const Eigen::Vector3d w_expect = s.R_n_b.transpose() * earthRateNed(sc.origin.lat);
  const Eigen::Vector3d f_expect =
      s.R_n_b.transpose() * Eigen::Vector3d(0, 0, -normalGravity(sc.origin.lat, sc.origin.h));
  EXPECT_LT((th / 0.005 - w_expect).norm(), 1e-15);
  EXPECT_LT((dv / 0.005 - f_expect).norm(), 1e-12);
}

TEST(ImuExactness, AngularRateMatchesAttitude) {
  // Body attitude w.r.t. inertial space over 1 s of turning over a bump: R_e_b0ᵀ Exp(ω_ie^e Δt) R_e_b1 must
  // equal the product of the rotation increments integrated finely from ω_ib^b.
  const Scenario sc = tenMinuteRoute();
  const TruthTrajectory truth(sc);
  const LocalFrame& f = truth.frame();
  for (double t0 : {45.0, 70.0, 130.0, 300.0}) {
    const double t1 = t0 + 1.0;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    const int n = 2000;
    for (int k = 0; k < n; ++k) {
      Eigen::Vector3d th, dv;
      exactImuIncrement(truth, t0 + k * (t1 - t0) / n, t0 + (k + 1) * (t1 - t0) / n, &th, &dv);
      R = R * so3Exp(th);  // 0.5 ms steps: coning error ~1e-13 rad
    }
    const Eigen::Matrix3d expect =
        truth.at(t0).R_w_b.transpose() * so3Exp(f.earthRateW() * (t1 - t0)) * truth.at(t1).R_w_b;
    EXPECT_LT(so3Log(R.transpose() * expect).norm(), 1e-10) << "t0 = " << t0;
  }
}

TEST(ImuExactness, DvelMatchesIndependentSpecificForce) {
  // The increments use integration by parts (no acceleration). Check them against the specific force built from
  // central-difference accelerations, f = R_b_w (a_w + 2 ω_ie × v_w − g_w), integrated by 8-panel quadrature,
  // over the harshest places: the bumps (at 120, 200, 500, 800 m) and the turns.
  const Scenario sc = tenMinuteRoute();
  const TruthTrajectory truth(sc);
  const LocalFrame& f = truth.frame();
  double worst = 0.0;
  int checked = 0;
  for (double t = 20.0; t < truth.duration() - 1.0; t += 0.05) {
    const double s = truth.at(t).s;
    const bool near_bump = std::abs(s - 120.5) < 1.5 || std::abs(s - 200.4) < 1.5 || std::abs(s - 500.5) < 1.5 ||
                           std::abs(s - 800.5) < 1.5;
    if (!near_bump && std::fmod(t, 5.0) > 0.05) continue;
    Eigen::Vector3d th, dv;
    exactImuIncrement(truth, t, t + 0.005, &th, &dv);
    Eigen::Vector3d ref = Eigen::Vector3d::Zero();
    const double xg[2] = {-0.5773502691896258, 0.5773502691896258};
    for (int k = 0; k < 64; ++k) {
      for (double x : xg) {
        const double tt = t + (k + 0.5 + 0.5 * x) * 0.005 / 64;
        const TruthState st = truth.at(tt, true);
        const Eigen::Vector3d fw = st.a_w + 2.0 * f.earthRateW().cross(st.v_w) - f.gravityW(st.p_w);
        ref += 0.5 * (0.005 / 64) * st.R_w_b.transpose() * fw;
      }
    }
    worst = std::max(worst, (ref - dv).norm());
    ++checked;
  }
  EXPECT_GT(checked, 100);
  // The reference's central differences (5e-6 s) limit it to ~1e-10 m/s per increment; with a 2e-5 s step the
  // discrepancy was 16x larger (2.3e-9), i.e. it is the reference's truncation, not the increments.
  std::printf("dvel vs independent specific force: worst %.3e m/s per increment over %d increments\n", worst, checked);
  EXPECT_LT(worst, 5e-10);
}

void roundTrip(const Eigen::Vector2d& start_ne, double* worst_p, double* worst_v, double* att_10min, double* drift) {
  *worst_p = *worst_v = *att_10min = *drift = 1e9;
  const Scenario sc = tenMinuteRoute(start_ne);
  const Simulator sim(sc);
  const TruthTrajectory& truth = sim.truth();
  const auto& imu = sim.data().imu;
  ASSERT_GT(truth.duration(), 580.0);
  *worst_p = *worst_v = 0.0;    // (also set before any early return)
  const size_t window = 12000;  // 60 s
  for (size_t k0 = 1; k0 + window < imu.size(); k0 += window) {
    const TruthState s0 = truth.atTime(imu[k0 - 1].t);
    RefState st{s0.p_w, s0.v_w, s0.R_w_b};
    for (size_t k = k0; k < k0 + window; ++k) refStep(truth.frame(), imu[k - 1], imu[k], &st);
    const TruthState s1 = truth.atTime(imu[k0 + window - 1].t);
    *worst_p = std::max(*worst_p, (st.p - s1.p_w).norm());
    *worst_v = std::max(*worst_v, (st.v - s1.v_w).norm());
  }
  const TruthState s0 = truth.atTime(imu[0].t);
  RefState st{s0.p_w, s0.v_w, s0.R_w_b};
  for (size_t k = 1; k < imu.size(); ++k) refStep(truth.frame(), imu[k - 1], imu[k], &st);
  const TruthState s1 = truth.atTime(imu.back().t);
  *att_10min = so3Log(s1.R_w_b.transpose() * st.R).norm();
  *drift = (st.p - s1.p_w).norm();
}

TEST(ImuExactness, RoundTripNearOrigin) {
  double p, v, a, d;
  roundTrip(Eigen::Vector2d::Zero(), &p, &v, &a, &d);
  RecordProperty("worst_60s_position_m", std::to_string(p));
  std::printf(
      "round trip at origin: worst 60 s window |dp| %.3e m |dv| %.3e m/s; 10 min attitude %.3e deg, "
      "position drift %.3e m\n",
      p, v, a * kRadToDeg, d);
  EXPECT_LT(p, 1e-3);
  EXPECT_LT(v, 1e-4);
  EXPECT_LT(a * kRadToDeg, 1e-4);
}

TEST(ImuExactness, RoundTrip2kmFromOrigin) {
  double p, v, a, d;
  roundTrip(Eigen::Vector2d(1500.0, -1300.0), &p, &v, &a, &d);
  std::printf(
      "round trip 2 km out: worst 60 s window |dp| %.3e m |dv| %.3e m/s; 10 min attitude %.3e deg, "
      "position drift %.3e m\n",
      p, v, a * kRadToDeg, d);
  EXPECT_LT(p, 1e-3);
  EXPECT_LT(v, 1e-4);
  EXPECT_LT(a * kRadToDeg, 1e-4);
}

}  // namespace
}  // namespace gvins::sim
