#pragma once
/// Normalized estimation error squared (NEES) of one pose against the truth, given the covariance of its tangent
/// [δp (w, m), δθ (body, rad)] as the window reports it (OptimizationStats::newest_pose_covariance). Bar-Shalom,
/// Li, Kirubarajan, "Estimation with Applications to Tracking and Navigation" (2001), §5.4: ε = eᵀ P⁻¹ e, χ² with
/// dim(e) degrees of freedom for a consistent estimator.

#include <Eigen/Core>

#include "gvins/common/io/tum_trajectory.h"

namespace gvins::tools {

/// The NEES of a pose, each block on its own.
struct PoseNees {
  double position = 0.0;  ///< 3 DoF: e = p_est − p_truth (w)
  double attitude = 0.0;  ///< 3 DoF: e = Log(R_truth⁻¹ R_est) (body, right perturbation)
  /// 1 DoF: the w-frame vertical component of the attitude error (the heading; ideal mean 1).
  double yaw = 0.0;
};

/// NEES of `est` against `truth` with the pose covariance `cov` (order δp, δθ).
PoseNees poseNees(const StampedPose& est, const StampedPose& truth, const Eigen::Matrix<double, 6, 6>& cov);

}  // namespace gvins::tools
