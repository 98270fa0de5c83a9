#pragma once
/// Ceres cost functions of the GNSS/INS factor graph. Parameter blocks:
///   pose  (7)  [p_w_b (m), q_w_b (x, y, z, w)] with PoseManifold;
///   sb    (9)  [v_w_b (m/s), b_g (rad/s), b_a (m/s^2)];
///   scale (1)  odometer scale factor s (true speed = (1 + s) · measured);
///   gyro errors (9)  the gyro scale-factor and misalignment matrix K, row-major (preintegration.h).
/// Every cost function holds whitened data and returns false on non-finite input or output.

#include <memory>

#include <Eigen/Core>
#include <ceres/cost_function.h>

#include "gvins/estimator/preintegration.h"

namespace gvins {

inline constexpr int kSpeedBiasSize = 9;

/// IMU (+ odometer) preintegration factor, paper eq. (4), analytic Jacobians. Blocks: pose_i, sb_i, pose_j,
/// sb_j [, scale when the preintegration uses the odometer] [, gyro errors when it corrects them]. Residual whitened
/// by sqrtInformation().
class PreintegrationFactor final : public ceres::CostFunction {
 public:
  explicit PreintegrationFactor(std::shared_ptr<const Preintegration> preintegration);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  std::shared_ptr<const Preintegration> pre_;
  Eigen::MatrixXd sqrt_info_;
};

/// GNSS-RTK position factor, paper eq. (7): r = diag(1/σ) (p_w_b + R_w_b l_ant − p_gnss^w). Block: pose.
/// Autodiff. σ (m) per w axis (the NED σ of the fix; w and local NED differ by < 0.1° within 10 km).
ceres::CostFunction* makeGnssFactor(const Eigen::Vector3d& p_gnss_w, const Eigen::Vector3d& std_w,
                                    const Eigen::Vector3d& lever_b);

/// Bias-error factor (weak bound on the absolute biases and scale): r = [b_g/σ_g, b_a/σ_a]. Block: sb.
ceres::CostFunction* makeBiasErrorFactor(double gyro_std, double accel_std);

/// Prior on a pose: r = [(p − p0)/σ_p, Log(q0⁻¹ q)/σ_θ] with per-axis σ (m, rad). Block: pose.
ceres::CostFunction* makePosePriorFactor(const Eigen::Vector3d& p0, const Eigen::Quaterniond& q0,
                                         const Eigen::Vector3d& std_p, const Eigen::Vector3d& std_theta);

/// Prior on a speed-bias block: r = (x − x0)/σ per component. Block: sb.
ceres::CostFunction* makeSpeedBiasPriorFactor(const Eigen::Matrix<double, 9, 1>& x0,
                                              const Eigen::Matrix<double, 9, 1>& std);

/// Random walk between two scalar blocks (odometer scale of consecutive nodes): r = (s_j − s_i)/σ.
ceres::CostFunction* makeScalarRandomWalkFactor(double std);

/// Zero-velocity update (ZUPT) for a node at rest: r = v_w_b/σ_v (σ in m/s). Block: sb.
ceres::CostFunction* makeZeroVelocityFactor(double std_v);
/// Zero angular rate between two nodes at rest: r = Log(q_i⁻¹ q_j)/σ_θ (σ in rad). Blocks: pose_i, pose_j.
/// With the preintegration it pins the gyro bias to the static mean rate (minus the Earth rate).
ceres::CostFunction* makeZeroRotationFactor(double std_theta);
/// Prior on a scalar block (odometer scale): r = (s − s0)/σ.
ceres::CostFunction* makeScalarPriorFactor(double s0, double std);

}  // namespace gvins
