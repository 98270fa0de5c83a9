#pragma once
/// Marginalization of old states into a linear prior (Schur complement), as in sliding-window estimators
/// (Leutenegger et al., OKVIS, IJRR 2015; IC-GVINS/OB_GINS keep the same structure).
///
/// The residual blocks touching the dropped parameter blocks are linearized at the current estimate,
/// H = Jᵀ J and b = Jᵀ r are formed in the tangent spaces, the dropped part is eliminated
///   H_p = H_kk − H_kd H_dd⁺ H_dk,   b_p = b_k − H_kd H_dd⁺ b_d,
/// with H_dd⁺ an eigen-decomposition pseudo-inverse that discards the directions without information (numerical
/// guard, decided on the Jacobi-scaled matrix so that weakly known states are not dropped beside well known ones),
/// and the prior is stored as a residual e(x) = e0 + J0 (x ⊟ x0) with J0ᵀJ0 = H_p and J0ᵀ e0 = b_p (again via a
/// guarded eigen-decomposition).

#include <map>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <ceres/cost_function.h>

namespace gvins {

/// A residual block to be linearized: the cost function (not owned by the prior afterwards) and its blocks.
struct MarginalizationResidual {
  std::shared_ptr<ceres::CostFunction> cost;
  std::vector<double*> blocks;
  /// > 0: the block had a Huber loss of this δ (whitened units) in the solve, so it enters the prior with the
  /// weight the solve gave it: residual and Jacobian scaled by √ρ'(|r|²) (Ceres' corrector for ρ'' = 0; the
  /// Huber ρ'' is 0 beyond δ and ρ' = 1 inside), as IC-GVINS and VINS-Mono marginalize their robust factors.
  /// Without it, an outlier the solve had down-weighted would enter the prior at full weight.
  double huber_delta = 0.0;
};

/// The linear prior left by a marginalization.
class MarginalizationPrior {
 public:
  /// Linearizes `residuals` and eliminates the blocks in `drop`. `pose_blocks` lists the blocks that use the
  /// pose manifold (7 ambient, 6 tangent); all others are Euclidean. Returns false (and leaves an empty prior)
  /// when a residual cannot be evaluated.
  bool compute(const std::vector<MarginalizationResidual>& residuals, const std::vector<double*>& drop,
               const std::vector<double*>& pose_blocks);

  bool empty() const { return kept_.empty(); }
  /// Parameter blocks the prior constrains, in its column order.
  const std::vector<double*>& keptBlocks() const { return kept_; }
  const std::vector<int>& keptAmbientSizes() const { return ambient_sizes_; }
  /// Cost function for these blocks (ownership to the caller).
  ceres::CostFunction* makeCostFunction() const;
  /// Rank of the prior information (after the guard) and its dimension.
  int rank() const { return rank_; }
  int dimension() const { return static_cast<int>(e0_.size()); }

  /// Relative eigenvalue threshold of the guard, on the Jacobi-scaled information D⁻¹ H D⁻¹ (D = diag(H)^½, unit
  /// diagonal): its eigenvalues < threshold · λ_max are dropped, i.e. combinations of states so nearly collinear
  /// (correlation beyond 1 − 1e-8) that their information is numerical noise or the linearization's, not data.
  /// 1e-12 there kept such combinations too: on ci_camera_calibration (gvins, seeds 11–20) 2 seeds then ended
  /// with GNSS fixes down-weighted against the prior and 0.13–0.17 m position errors (0.05 m at 1e-8, as before
  /// the scaled guard); mode vins on the 10-minute avenue: ATE 1.3 m at 1e-12, 1.9 m at 1e-8, 1310 m (diverged)
  /// with the old guard relative to H's largest eigenvalue.
  static constexpr double kEigenThreshold = 1e-8;
  /// Absolute floor (IC-GVINS uses 1e-8 on the eigenvalues): a state whose diagonal information is below it has
  /// none.
  static constexpr double kEigenFloor = 1e-8;

 private:
  std::vector<double*> kept_;
  std::vector<int> ambient_sizes_;
  std::vector<bool> is_pose_;
  std::vector<std::vector<double>> x0_;
  Eigen::MatrixXd J0_;
  Eigen::VectorXd e0_;
  int rank_ = 0;
};

}  // namespace gvins
