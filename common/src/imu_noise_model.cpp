#include "gvins/common/imu_noise_model.h"

#include "gvins/common/units.h"

namespace gvins {

ImuNoiseModel ImuNoiseModel::fromDatasheet(double arw_deg_per_sqrt_hr, double vrw_m_per_s_per_sqrt_hr,
                                           double gyro_bias_deg_per_hr, double accel_bias_mgal, double corr_time_hr) {
  ImuNoiseModel n;
  n.gyro_arw = arw_deg_per_sqrt_hr * kDegPerSqrtHour;
  n.accel_vrw = vrw_m_per_s_per_sqrt_hr * kMPerSPerSqrtHour;
  n.gyro_bias_std = gyro_bias_deg_per_hr * kDegPerHour;
  n.accel_bias_std = accel_bias_mgal * kMilliGal;
  n.bias_corr_time = corr_time_hr * kHour;
  return n;
}

}  // namespace gvins
