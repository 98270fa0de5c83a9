#pragma once
/// First-Estimate Jacobians (FEJ) for the factors of a sliding window: a cost function that returns its inner
/// factor's residual at the current values but its Jacobians at fixed linearization points for some blocks.
///
/// Why: the marginalization prior is linear, r = e0 + J0 (x ⊟ x0), with J0 evaluated when the oldest node left. A
/// prior built from visual-inertial factors has no information along the system's unobservable directions
/// (global position and yaw once GNSS is gone: the zero eigenvalues the prior's guard drops), but those
/// directions depend on the state (a yaw turns every position about the vertical), so once the other factors
/// are re-linearized at newer estimates their null space and the prior's no longer match and the sum can hold
/// information along directions nothing observes. Evaluating every factor's Jacobian with respect to a block the
/// prior keeps at the value the block had when it first entered the prior keeps one linearization point per
/// state, and the null space with it (Huang, Mourikis, Roumeliotis, "A First-Estimates Jacobian EKF for Improving
/// SLAM Consistency", ISER 2008; Dong-Si, Mourikis, "Consistency Analysis for Sliding-Window Visual Odometry",
/// ICRA 2012). Opt-in (GinsConfig::first_estimate_jacobians): on our runs the over-confidence it was built for
/// came from nodes milliseconds apart instead (GinsEstimator::createDueNodes), and with that fixed it changed
/// neither the consistency nor the accuracy measurably, at 80 % more CPU (doc/visual_estimator.md).
///
/// Pose blocks (PoseManifold, 7 ambient / 6 tangent): the inner factor's ambient Jacobian at the first estimate
/// x_f is turned back into its tangent Jacobian there (· PlusJacobian(x_f)) and then into the ambient Jacobian
/// at the current value (poseTangentToAmbient), so that Ceres' product with PlusJacobian(x) gives exactly the
/// tangent Jacobian at x_f.

#include <memory>
#include <optional>
#include <vector>

#include <ceres/cost_function.h>

namespace gvins {

/// The linearization point of one parameter block, or none (the block's Jacobian at the current value).
struct FirstEstimate {
  std::optional<std::vector<double>> value;  ///< the block's ambient values (size of the block)
  bool pose = false;                         ///< a PoseManifold block (7 ambient, 6 tangent)
};

class FirstEstimateFactor final : public ceres::CostFunction {
 public:
  /// `estimates` has one entry per parameter block of `inner`; a value must have the block's size, a pose block
  /// 7 doubles. Throws std::invalid_argument otherwise.
  FirstEstimateFactor(std::shared_ptr<ceres::CostFunction> inner, std::vector<FirstEstimate> estimates);

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  std::shared_ptr<ceres::CostFunction> inner_;
  std::vector<FirstEstimate> estimates_;
};

}  // namespace gvins
