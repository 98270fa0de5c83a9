#pragma once
// The setting of the preintegration Jacobian tests (bias, gyro-error and factor Jacobians): 1.05 s of exact IMU
// along a turning, accelerating path at 30.5° N with Earth rotation, the odometer mounted slightly off the body
// axes, and linearization biases and a gyro error matrix away from zero.
#include "exact_imu.h"
#include "gvins/common/earth.h"
#include "gvins/common/rotation.h"
#include "gvins/estimator/preintegration.h"

namespace gvins::test {

struct JacobianTestRun {
  MotionParams motion;
  ExactRun run;
  PreintegrationParams params;  ///< odometer on, gyro errors off
  ImuBias bias;                 ///< linearization biases
  GyroErrors gyro_errors;       ///< a linearization K of a few 100 ppm
};

inline JacobianTestRun jacobianTestRun() {
  JacobianTestRun t;
  const LocalFrame frame(Geodetic{30.5 * kDegToRad, 114.0 * kDegToRad, 20.0});
  t.motion.omega_ie_w = frame.earthRateW();
  t.run = generateExactRun(t.motion, 1.05);
  t.params.noise = ImuNoiseModel::fromDatasheet(0.1, 0.1, 50.0, 50.0, 1.0);
  t.params.gravity_w = t.motion.gravity_w;
  t.params.earth_rate_w = t.motion.omega_ie_w;
  t.params.use_odometer = true;
  t.params.odometer.lever_b = t.motion.lever_b;
  t.params.odometer.R_b_v = quaternionFromEuler(Eigen::Vector3d(0.0, -0.005, 0.02)).toRotationMatrix();
  t.bias.gyro = Eigen::Vector3d(2e-4, -1e-4, 3e-4);
  t.bias.accel = Eigen::Vector3d(0.02, 0.01, -0.03);
  t.gyro_errors << 3e-4, -2e-4, 1e-4, 2.5e-4, -4e-4, 3e-4, -1e-4, 2e-4, 5e-4;
  return t;
}

}  // namespace gvins::test
