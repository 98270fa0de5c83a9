// Round trip: noise-free simulated increments through the estimator's INS mechanization (estimator/
// ins_mechanization.h) along a 10-minute route with turns, stops, slopes and bumps. Every 60 s window started
// from the true state must stay within 1 mm and 0.1 mm/s; attitude over the whole 10 minutes within 1e-4 deg.
// The same 2 km from the origin (gravity direction, Earth rate and curvature must be exact there).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "gvins/common/rotation.h"
#include "gvins/estimator/ins_mechanization.h"
#include "gvins/simulator/simulator.h"

namespace gvins {
namespace {

struct RoundTripFigures {
  double worst_p = 1e9, worst_v = 1e9, attitude = 1e9, drift = 1e9, duration = 0.0;
};

NavState trueState(const sim::TruthState& s) {
  NavState n;
  n.t = s.t;
  n.p_w_b = s.p_w;
  n.v_w_b = s.v_w;
  n.q_w_b = s.q_w_b().normalized();
  return n;
}

RoundTripFigures roundTrip(const Eigen::Vector2d& start_ne) {
  sim::Scenario sc = sim::loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/roundtrip_10min.yaml");
  sc.route.start_ne = start_ne;
  const sim::Simulator simulator(sc);
  const sim::TruthTrajectory& truth = simulator.truth();
  const std::vector<ImuSample>& imu = simulator.data().imu;
  const InsMechanization ins(truth.frame());
  const ImuBias zero;
  RoundTripFigures f;
  f.duration = truth.duration();
  f.worst_p = f.worst_v = 0.0;
  const size_t window = 12000;  // 60 s at 200 Hz
  for (size_t k0 = 1; k0 + window <= imu.size(); k0 += window / 2) {
    NavState s = trueState(truth.atTime(imu[k0 - 1].t));
    for (size_t k = k0; k < k0 + window; ++k) s = ins.propagate(s, imu[k - 1], imu[k], zero);
    const sim::TruthState e = truth.atTime(imu[k0 + window - 1].t);
    f.worst_p = std::max(f.worst_p, (s.p_w_b - e.p_w).norm());
    f.worst_v = std::max(f.worst_v, (s.v_w_b - e.v_w).norm());
  }
  NavState s = trueState(truth.atTime(truth.startTime()));
  ImuSample none;
  none.dt = 0.0;
  s = ins.propagate(s, none, imu[0], zero);
  for (size_t k = 1; k < imu.size(); ++k) s = ins.propagate(s, imu[k - 1], imu[k], zero);
  const sim::TruthState e = truth.atTime(imu.back().t);
  f.attitude = rotationAngleBetween(s.q_w_b, e.q_w_b());
  f.drift = (s.p_w_b - e.p_w).norm();
  return f;
}

void check(const RoundTripFigures& f, const char* where) {
  std::printf(
      "sim->ins round trip %s (%.0f s): worst 60 s window |dp| %.3e m, |dv| %.3e m/s; whole-run attitude "
      "%.3e deg, position drift %.3e m\n",
      where, f.duration, f.worst_p, f.worst_v, f.attitude * kRadToDeg, f.drift);
  EXPECT_GT(f.duration, 590.0);
  EXPECT_LT(f.worst_p, 1e-3);
  EXPECT_LT(f.worst_v, 1e-4);
  EXPECT_LT(f.attitude * kRadToDeg, 1e-4);
}

TEST(SimRoundTrip, NoiseFreeImuThroughInsAtOrigin) { check(roundTrip(Eigen::Vector2d::Zero()), "at the origin"); }

TEST(SimRoundTrip, NoiseFreeImuThroughIns2kmFromOrigin) {
  check(roundTrip(Eigen::Vector2d(1500.0, -1300.0)), "2 km from the origin");
}

}  // namespace
}  // namespace gvins
