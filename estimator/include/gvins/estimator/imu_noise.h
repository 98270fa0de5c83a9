#pragma once
/// Assumed IMU noise of the estimator, in SI, converted once from datasheet units (the i2Nav keys).

namespace gvins {

/// IMU noise model the estimator assumes (continuous-time, SI).
struct ImuNoise {
  double gyro_arw = 0.0;        ///< angle random walk (rad/√s)
  double accel_vrw = 0.0;       ///< velocity random walk (m/s/√s)
  double gyro_bias_std = 0.0;   ///< Gauss-Markov σ of the gyro bias (rad/s)
  double accel_bias_std = 0.0;  ///< Gauss-Markov σ of the accelerometer bias (m/s^2)
  double corr_time = 3600.0;    ///< Gauss-Markov correlation time of both biases (s)

  /// From datasheet units: ARW deg/√h, VRW m/s/√h, bias σ deg/h and mGal, correlation time h.
  static ImuNoise fromDatasheet(double arw_deg_per_sqrt_hr, double vrw_m_per_s_per_sqrt_hr, double gyro_bias_deg_per_hr,
                                double accel_bias_mgal, double corr_time_hr);
};

}  // namespace gvins
