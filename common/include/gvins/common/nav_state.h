#pragma once
/// Navigation state and IMU bias value types with the one perturbation convention of the project:
/// position and velocity additive in w, attitude on the right with the full angle, q ⊗ Exp(δθ).
/// Error-state order everywhere: [δp, δv, δθ] (9) and [δb_g, δb_a] (6).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gvins/common/gps_time.h"

namespace gvins {

/// Position, velocity and attitude of the body (IMU) frame in w at time t.
struct NavState {
  TimeNs t = 0;
  Eigen::Vector3d p_w_b = Eigen::Vector3d::Zero();              ///< m, w frame
  Eigen::Vector3d v_w_b = Eigen::Vector3d::Zero();              ///< m/s, w frame
  Eigen::Quaterniond q_w_b = Eigen::Quaterniond::Identity();    ///< R_w_b (body to w)

  /// This state moved by the error vector d = [δp, δv, δθ].
  NavState boxplus(const Eigen::Matrix<double, 9, 1>& d) const;
  /// The error vector d with other.boxplus(d) == *this, i.e. this ⊟ other.
  Eigen::Matrix<double, 9, 1> boxminus(const NavState& other) const;
  /// The body pose T_w_b (attitude from the normalized quaternion).
  Eigen::Isometry3d pose() const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q_w_b.normalized().toRotationMatrix();
    T.translation() = p_w_b;
    return T;
  }
};

/// IMU biases in body FRD.
struct ImuBias {
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   ///< rad/s
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  ///< m/s^2
};

}  // namespace gvins
