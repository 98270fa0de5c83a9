#include "gvins/estimator/zero_velocity_detector.h"

#include <cmath>

#include "gvins/common/earth.h"
#include "gvins/common/error.h"
#include "gvins/common/rotation.h"

namespace gvins {

void ZeroVelocityOptions::validate() const {
  if (!(gyro_std_threshold > 0.0)) throw InputError("", 0, "gyro_std_threshold", "must be positive");
  if (!(accel_std_threshold > 0.0)) throw InputError("", 0, "accel_std_threshold", "must be positive");
  if (min_samples < 2) throw InputError("", 0, "min_samples", "must be at least 2");
}

Eigen::Vector3d earthRateInBody(double lat, double roll, double pitch, double yaw) {
  return rotationFromEuler(Eigen::Vector3d(roll, pitch, yaw)).transpose() * earthRateNed(lat);
}

ZeroVelocityResult detectZeroVelocity(const std::vector<ImuSample>& window, const ZeroVelocityOptions& options,
                                      std::optional<double> latitude, std::optional<double> yaw) {
  ZeroVelocityResult r;
  const int n = static_cast<int>(window.size());
  if (n < 2) return r;
  double total_dt = 0.0;
  Eigen::Vector3d sum_dtheta = Eigen::Vector3d::Zero(), sum_dvel = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_w = Eigen::Vector3d::Zero(), mean_f = Eigen::Vector3d::Zero();
  for (const ImuSample& s : window) {
    GVINS_ASSERT(s.dt > 0.0, "IMU sample with non-positive dt");
    total_dt += s.dt;
    sum_dtheta += s.dtheta;
    sum_dvel += s.dvel;
    mean_w += s.dtheta / s.dt;
    mean_f += s.dvel / s.dt;
  }
  mean_w /= n;
  mean_f /= n;
  // Per-axis sample standard deviation of the per-sample rates (two-pass for accuracy).
  Eigen::Vector3d var_w = Eigen::Vector3d::Zero(), var_f = Eigen::Vector3d::Zero();
  for (const ImuSample& s : window) {
    var_w += (s.dtheta / s.dt - mean_w).cwiseAbs2();
    var_f += (s.dvel / s.dt - mean_f).cwiseAbs2();
  }
  r.gyro_std = (var_w / (n - 1)).cwiseSqrt();
  r.accel_std = (var_f / (n - 1)).cwiseSqrt();
  // Time-weighted means: the total increment over the total time (exact for uneven sample intervals).
  r.mean_gyro = sum_dtheta / total_dt;
  r.mean_accel = sum_dvel / total_dt;
  r.is_static = n >= options.min_samples && (r.gyro_std.array() < options.gyro_std_threshold).all() &&
                (r.accel_std.array() < options.accel_std_threshold).all();
  if (!r.is_static) return r;

  const Eigen::Vector3d& f = r.mean_accel;
  r.roll = std::atan2(-f.y(), -f.z());
  r.pitch = std::atan2(f.x(), std::hypot(f.y(), f.z()));
  r.gyro_bias = r.mean_gyro;
  if (latitude) {
    if (yaw) {
      r.gyro_bias -= earthRateInBody(*latitude, r.roll, r.pitch, *yaw);
      r.earth_rate_removal = EarthRateRemoval::kFull;
    } else {
      // Down axis of NED in body depends on roll and pitch only: R_n_b^T e_D.
      const Eigen::Vector3d down_b = rotationFromEuler(Eigen::Vector3d(r.roll, r.pitch, 0.0)).transpose().col(2);
      r.gyro_bias -= (-wgs84::kOmegaIe * std::sin(*latitude)) * down_b;
      r.earth_rate_removal = EarthRateRemoval::kVerticalOnly;
    }
  }
  return r;
}

}  // namespace gvins
