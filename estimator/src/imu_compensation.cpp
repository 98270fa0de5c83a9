#include "gvins/estimator/imu_compensation.h"

namespace gvins {

ImuSample ImuCompensation::apply(const ImuSample& raw) const {
  if (raw.dt <= 0.0) return raw;
  ImuSample out = raw;
  out.dtheta = (raw.dtheta - bias.gyro * raw.dt).cwiseQuotient(Eigen::Vector3d::Ones() + gyro_scale);
  out.dvel = (raw.dvel - bias.accel * raw.dt).cwiseQuotient(Eigen::Vector3d::Ones() + accel_scale);
  return out;
}

}  // namespace gvins
