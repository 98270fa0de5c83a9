#pragma once
/// Removal of the deterministic IMU errors (bias, scale factor) from raw increments. One function shared by the
/// INS mechanization and the preintegration, so both see the same compensated increments.

#include <Eigen/Core>

#include "gvins/common/measurements.h"
#include "gvins/common/nav_state.h"

namespace gvins {

/// Deterministic IMU errors to remove. Measurement model, per axis, over a sample interval dt (s):
///   dtheta_meas = (1 + s_g) * dtheta_true + b_g * dt,   dvel_meas = (1 + s_a) * dvel_true + b_a * dt,
/// so dtheta_true = (dtheta_meas - b_g dt) / (1 + s_g) (the KF-GINS model: Niu et al., KF-GINS, GPS Solutions 2025).
struct ImuCompensation {
  ImuBias bias;                                            ///< gyro rad/s, accel m/s^2, body FRD
  Eigen::Vector3d gyro_scale = Eigen::Vector3d::Zero();    ///< dimensionless scale-factor error (1e-6 = 1 ppm)
  Eigen::Vector3d accel_scale = Eigen::Vector3d::Zero();   ///< dimensionless scale-factor error

  ImuCompensation() = default;
  /// Bias only, no scale-factor error.
  explicit ImuCompensation(const ImuBias& b) : bias(b) {}

  /// The sample with bias and scale factor removed (t, dt and odometer speed unchanged). A sample with dt <= 0
  /// (the "no previous sample" marker) is returned unchanged.
  ImuSample apply(const ImuSample& raw) const;
};

}  // namespace gvins
