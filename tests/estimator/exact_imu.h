#pragma once
// Exact IMU increments and truth states in the Earth-fixed w frame (with Earth rotation and Coriolis), for
// preintegration tests. The motion is non-holonomic at an odometer point: the odometer point moves with
// velocity R [s(t), 0, 0] (vehicle = body axes), so the IMU velocity is R (s e1 − ω_wb × l).
// Integrated with RK4 at 20 sub-steps per IMU sample; increments are differences of integrated ω_ib and f.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gvins/common/earth.h"
#include "gvins/common/measurements.h"
#include "gvins/common/nav_state.h"
#include "gvins/common/rotation.h"

namespace gvins::test {

struct ExactRun {
  std::vector<NavState> states;     // states[k] at sample k's end time; states[0] is the start
  std::vector<ImuSample> samples;   // samples[k] ends at states[k + 1].t
  std::vector<double> odo_speeds;   // mean forward speed over samples[k]
};

struct MotionParams {
  Eigen::Vector3d omega_ie_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity_w = Eigen::Vector3d(0, 0, 9.79);
  Eigen::Vector3d lever_b = Eigen::Vector3d(0.3, -0.2, 0.5);
  Eigen::Quaterniond q0 = quaternionFromEuler(Eigen::Vector3d(0.02, -0.03, 1.2));
  double rate_hz = 200.0;
  const LocalFrame* frame = nullptr;  // when set: position-dependent gravity frame->gravityW(p)
  double speed_offset = 8.0;          // m/s, mean forward speed
};

inline Eigen::Vector3d omegaWb(double t) {
  return {0.05 * std::sin(0.7 * t), 0.04 * std::cos(0.5 * t), 0.15 * std::sin(0.3 * t) + 0.05};
}
inline Eigen::Vector3d omegaWbDot(double t) {
  return {0.035 * std::cos(0.7 * t), -0.02 * std::sin(0.5 * t), 0.045 * std::cos(0.3 * t)};
}
inline double speedVar(double t) { return 2.0 * std::sin(0.3 * t); }
inline double speedDot(double t) { return 0.6 * std::cos(0.3 * t); }

struct OdeState {
  Eigen::Vector3d p, v, ith, iv;
  Eigen::Matrix3d R;
  double is = 0.0;
};

inline OdeState derivative(const MotionParams& m, double t, const OdeState& y) {
  const Eigen::Vector3d w = omegaWb(t);
  const Eigen::Vector3d u = (m.speed_offset + speedVar(t)) * Eigen::Vector3d::UnitX() - w.cross(m.lever_b);
  const Eigen::Vector3d u_dot = speedDot(t) * Eigen::Vector3d::UnitX() - omegaWbDot(t).cross(m.lever_b);
  const Eigen::Vector3d a_b = w.cross(u) + u_dot;  // R^T dv/dt
  OdeState d;
  d.p = y.R * u;
  d.v = y.R * a_b;
  d.R = y.R * skew(w);
  d.ith = y.R.transpose() * m.omega_ie_w + w;
  const Eigen::Vector3d g = m.frame != nullptr ? m.frame->gravityW(y.p) : m.gravity_w;
  d.iv = a_b + y.R.transpose() * (-g + 2.0 * m.omega_ie_w.cross(y.v));
  d.is = m.speed_offset + speedVar(t);
  return d;
}

inline OdeState axpy(const OdeState& y, double h, const OdeState& d) {
  OdeState r;
  r.p = y.p + h * d.p;
  r.v = y.v + h * d.v;
  r.R = y.R + h * d.R;
  r.ith = y.ith + h * d.ith;
  r.iv = y.iv + h * d.iv;
  r.is = y.is + h * d.is;
  return r;
}

inline ExactRun generateExactRun(const MotionParams& m, double duration_s, double t0 = 3.0,
                                 Eigen::Vector3d p0 = Eigen::Vector3d(10.0, -5.0, 2.0)) {
  ExactRun run;
  OdeState y;
  y.R = m.q0.toRotationMatrix();
  y.p = p0;
  y.v = y.R * ((m.speed_offset + speedVar(t0)) * Eigen::Vector3d::UnitX() - omegaWb(t0).cross(m.lever_b));
  y.ith.setZero();
  y.iv.setZero();
  const int n = static_cast<int>(duration_s * m.rate_hz + 0.5);
  const int sub = 20;
  const double dt = 1.0 / m.rate_hz;
  const double h = dt / sub;
  auto toNav = [&](const OdeState& s, double t) {
    NavState ns;
    ns.t = secondsToNs(t);
    ns.p_w_b = s.p;
    ns.v_w_b = s.v;
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(s.R, Eigen::ComputeFullU | Eigen::ComputeFullV);
    ns.q_w_b = Eigen::Quaterniond(Eigen::Matrix3d(svd.matrixU() * svd.matrixV().transpose())).normalized();
    return ns;
  };
  run.states.push_back(toNav(y, t0));
  for (int k = 0; k < n; ++k) {
    const OdeState start = y;
    for (int s = 0; s < sub; ++s) {
      const double t = t0 + k * dt + s * h;
      const OdeState k1 = derivative(m, t, y);
      const OdeState k2 = derivative(m, t + 0.5 * h, axpy(y, 0.5 * h, k1));
      const OdeState k3 = derivative(m, t + 0.5 * h, axpy(y, 0.5 * h, k2));
      const OdeState k4 = derivative(m, t + h, axpy(y, h, k3));
      OdeState sum = axpy(axpy(axpy(k1, 2.0, k2), 2.0, k3), 1.0, k4);
      y = axpy(y, h / 6.0, sum);
    }
    const double t_end = t0 + (k + 1) * dt;
    ImuSample imu;
    imu.t = secondsToNs(t_end);
    imu.dt = dt;
    imu.dtheta = y.ith - start.ith;
    imu.dvel = y.iv - start.iv;
    run.samples.push_back(imu);
    run.odo_speeds.push_back((y.is - start.is) / dt);
    run.states.push_back(toNav(y, t_end));
  }
  return run;
}

}  // namespace gvins::test
