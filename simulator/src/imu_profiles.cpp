// Named IMU error profiles. Values and their sources:
//  - adis16465: ARW 0.1 deg/√h, VRW 0.1 m/s/√h and gyro bias instability 2 deg/h as characterised for the ADIS16465
//    used in the i2Nav GNSS/INS datasets (IC-GVINS config/gvins.yaml "imumodel" and the i2Nav-Robot README; the
//    ADI datasheet lists 0.15 deg/√h, 2 deg/h in-run and 3.6 µg accelerometer in-run stability). Turn-on bias,
//    scale factor and misalignment are design values of this project (of the order of the datasheet tolerances).
//  - icm20602: a consumer MEMS class (TDK ICM-20602 class): ARW 0.2 deg/√h, VRW 0.2 m/s/√h, 10 deg/h bias
//    instability (design values for the class, not a datasheet copy).
//  - tactical: the KF-GINS example IMU (i2Nav-WHU/KF-GINS dataset/kf-gins.yaml): ARW 0.003 deg/√h,
//    VRW 0.03 m/s/√h, gyro bias 0.027 deg/h, accel bias 15 mGal, scale 300 ppm.
//  - icgvins: the noise IC-GVINS assumes for ADIS16465 data (config/gvins.yaml): 0.1 deg/√h, 0.1 m/s/√h,
//    gbstd 50 deg/h, abstd 50 mGal, corrtime 1 h. Meant as an *assumed* profile.
//  - ideal: noise-free.
#include <cmath>

#include "gvins/common/error.h"
#include "gvins/common/units.h"
#include "gvins/simulator/scenario.h"

namespace gvins::sim {

ImuErrorProfile imuProfile(const std::string& name) {
  ImuErrorProfile p;
  p.name = name;
  if (name == "ideal") return p;
  if (name == "adis16465") {
    p.noise.gyro_arw = 0.1 * kDegPerSqrtHour;
    p.noise.accel_vrw = 0.1 * kMPerSPerSqrtHour;
    p.noise.gyro_bias_std = 2.0 * kDegPerHour;
    p.gyro_bias_gm_tau = 300.0;
    p.noise.accel_bias_std = 3.6 * kMicroG;
    p.accel_bias_gm_tau = 300.0;
    p.gyro_turn_on = 5.0 * kDegPerHour;
    p.accel_turn_on = 100.0 * kMicroG;
    p.noise.gyro_scale_std = 300e-6;
    p.accel_scale = 300e-6;
    p.noise.gyro_misalignment_std = 0.02 * kDegToRad;
    p.accel_misalignment = 0.02 * kDegToRad;
    p.gyro_saturation = 2000.0 * kDegToRad;
    p.accel_saturation = 392.0;  // 40 g
    p.noise.bias_corr_time = kHour;
    return p;
  }
  if (name == "icm20602") {
    p.noise.gyro_arw = 0.2 * kDegPerSqrtHour;
    p.noise.accel_vrw = 0.2 * kMPerSPerSqrtHour;
    p.noise.gyro_bias_std = 10.0 * kDegPerHour;
    p.gyro_bias_gm_tau = 100.0;
    p.noise.accel_bias_std = 40.0 * kMicroG;
    p.accel_bias_gm_tau = 100.0;
    p.gyro_turn_on = 100.0 * kDegPerHour;
    p.accel_turn_on = 1000.0 * kMicroG;
    p.noise.gyro_scale_std = 3000e-6;
    p.accel_scale = 3000e-6;
    p.noise.gyro_misalignment_std = 0.1 * kDegToRad;
    p.accel_misalignment = 0.1 * kDegToRad;
    p.gyro_saturation = 2000.0 * kDegToRad;
    p.accel_saturation = 16.0 * kStandardGravity;
    p.noise.bias_corr_time = kHour;
    return p;
  }
  if (name == "tactical") {
    p.noise.gyro_arw = 0.003 * kDegPerSqrtHour;
    p.noise.accel_vrw = 0.03 * kMPerSPerSqrtHour;
    p.noise.gyro_bias_std = 0.027 * kDegPerHour;
    p.gyro_bias_gm_tau = 4.0 * kHour;
    p.noise.accel_bias_std = 15.0 * kMilliGal;
    p.accel_bias_gm_tau = 4.0 * kHour;
    p.gyro_turn_on = 0.05 * kDegPerHour;
    p.accel_turn_on = 25.0 * kMilliGal;
    p.noise.gyro_scale_std = 300e-6;
    p.accel_scale = 300e-6;
    p.noise.bias_corr_time = 4.0 * kHour;
    return p;
  }
  if (name == "icgvins") {
    p.noise.gyro_arw = 0.1 * kDegPerSqrtHour;
    p.noise.accel_vrw = 0.1 * kMPerSPerSqrtHour;
    p.noise.gyro_bias_std = 50.0 * kDegPerHour;
    p.gyro_bias_gm_tau = kHour;
    p.noise.accel_bias_std = 50.0 * kMilliGal;
    p.accel_bias_gm_tau = kHour;
    p.noise.bias_corr_time = kHour;
    return p;
  }
  throw InputError("unknown IMU profile '" + name + "' (known: adis16465, icm20602, tactical, icgvins, ideal)");
}

}  // namespace gvins::sim
