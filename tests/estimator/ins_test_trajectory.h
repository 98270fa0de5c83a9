#pragma once
// Analytic trajectories in w and their exact IMU increments for the INS tests. Truth: p(t), R_w_b(t) in closed
// form; the ideal IMU measures ω_ib^b = ω_wb^b + R^T ω_ie^w and f^b = R^T (a - g^w(p) + 2 ω_ie^w × v), integrated
// over each interval by Gauss-Legendre quadrature (the sensor outputs the integral of its rates, not a point sample).

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gvins/common/earth.h"
#include "gvins/common/gps_time.h"
#include "gvins/common/measurements.h"
#include "gvins/common/nav_state.h"
#include "gvins/common/rotation.h"

namespace gvins::test {

/// Kinematic truth at one time: position, velocity, acceleration in w, attitude and body rate w.r.t. w.
struct Kinematics {
  Eigen::Vector3d p, v, a;
  Eigen::Matrix3d R;       // R_w_b
  Eigen::Vector3d w_wb_b;  // rad/s
};

/// A turning, accelerating, climbing and rolling vehicle: horizontal arc of radius ~200 m at 10 m/s plus a slow
/// forward acceleration, vertical oscillation, and Euler angles that oscillate around the heading of the arc.
inline Kinematics movingTruth(double t) {
  const double om = 0.05, r = 200.0, acc = 0.04;
  Kinematics k;
  k.p = {r * std::sin(om * t) + 0.5 * acc * t * t, r * (1.0 - std::cos(om * t)) + 3.0 * t, -2.0 * std::sin(0.3 * t)};
  k.v = {r * om * std::cos(om * t) + acc * t, r * om * std::sin(om * t) + 3.0, -0.6 * std::cos(0.3 * t)};
  k.a = {-r * om * om * std::sin(om * t) + acc, r * om * om * std::cos(om * t), 0.18 * std::sin(0.3 * t)};
  // Euler angles (ZYX) and their rates.
  const double roll = 0.1 * std::sin(1.1 * t), droll = 0.11 * std::cos(1.1 * t);
  const double pitch = 0.05 * std::sin(0.7 * t) + 0.02, dpitch = 0.035 * std::cos(0.7 * t);
  const double yaw = om * t + 0.3 + 0.2 * std::sin(0.4 * t), dyaw = om + 0.08 * std::cos(0.4 * t);
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  k.R = Rz * Ry * Rx;
  // ω_wb^b for R = Rz Ry Rx: each Euler rate about its own axis, brought into b.
  k.w_wb_b = Rx.transpose() * (Ry.transpose() * Eigen::Vector3d(0, 0, dyaw) + Eigen::Vector3d(0, dpitch, 0)) +
             Eigen::Vector3d(droll, 0, 0);
  return k;
}

/// Ideal IMU rates of a kinematic state.
inline void idealRates(const LocalFrame& frame, const Kinematics& k, Eigen::Vector3d* w_ib_b, Eigen::Vector3d* f_b) {
  const Eigen::Vector3d w_ie = frame.earthRateW();
  *w_ib_b = k.w_wb_b + k.R.transpose() * w_ie;
  *f_b = k.R.transpose() * (k.a - frame.gravityW(k.p) + 2.0 * w_ie.cross(k.v));
}

/// Exact increments over (t0, t1] by composite 4-point Gauss-Legendre quadrature with `sub` sub-intervals.
template <typename Truth>
ImuSample exactSample(const LocalFrame& frame, Truth truth, TimeNs t0, TimeNs t1, int sub = 1) {
  static const double x[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  static const double w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  ImuSample s;
  s.t = t1;
  s.dt = nsToSeconds(t1 - t0);
  const double a = nsToSeconds(t0);
  const double h = s.dt / sub;
  for (int j = 0; j < sub; ++j) {
    const double c = a + (j + 0.5) * h;
    for (int i = 0; i < 4; ++i) {
      Eigen::Vector3d wr, fr;
      idealRates(frame, truth(c + 0.5 * h * x[i]), &wr, &fr);
      s.dtheta += 0.5 * h * w[i] * wr;
      s.dvel += 0.5 * h * w[i] * fr;
    }
  }
  return s;
}

/// Truth as a NavState at time t (ns).
template <typename Truth>
NavState truthState(Truth truth, TimeNs t) {
  const Kinematics k = truth(nsToSeconds(t));
  NavState s;
  s.t = t;
  s.p_w_b = k.p;
  s.v_w_b = k.v;
  s.q_w_b = Eigen::Quaterniond(k.R).normalized();
  return s;
}

}  // namespace gvins::test
