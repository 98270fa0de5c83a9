#pragma once
/// Marginal covariance of some parameter blocks of a ceres::Problem at its current values, bit-reproducible: the
/// result is a function of the problem's content (its residual blocks, their order and their values) only, never
/// of where the parameter blocks live in memory.
///
/// Why not ceres::Covariance: Ceres 2.1 orders the Jacobian's columns by the parameter blocks' addresses
/// (CovarianceImpl::ComputeCovarianceSparsity sorts the double* of the active blocks), so the fill-reducing
/// ordering of its sparse QR, and with it the order of every floating-point sum, follows the heap layout: gvins.std
/// differed in its last digits (~1e-14 relative) between two runs of the same input when the allocation history
/// differed (issue #12, "Deterministic by default"). Problem::GetParameterBlocks is no way around it: it lists the
/// blocks in address order too (it walks ProblemImpl's std::map keyed by the pointer).
///
/// What is computed instead, with Ceres' semantics:
/// - the active blocks are those not held constant and used by some residual block (a block used by none is
///   treated as constant, as Ceres does); their columns are ordered by first use in the residual blocks, taken in
///   the order they were added (Problem::GetResidualBlocks keeps it), each block's parameters in its cost
///   function's order;
/// - the Jacobian J comes from Problem::Evaluate with those blocks: in each block's tangent space (the manifold's
///   PlusJacobian applied) and with the loss functions applied (Ceres' corrector, so that JᵀJ is the robust cost's
///   Gauss-Newton Hessian), exactly as ceres::Covariance evaluates it;
/// - the requested columns of H⁻¹, H = JᵀJ, are solved for (unit right-hand sides, one per requested tangent
///   coordinate) by a sparse LDLᵀ of H (Eigen's SimplicialLDLT, AMD ordering: a function of H's pattern, which the
///   column order above fixes), refined by conjugate gradients preconditioned with it whose products with H are
///   taken through J. Forming H squares J's condition number κ: a window with two nodes a few milliseconds apart (a
///   keyframe next to a GNSS second) has κ ≈ 2e7 after Jacobi scaling, and the plain LDLᵀ then gave σ off by up to
///   4 % (ci_camera); the iteration recovers the accuracy of a QR of J (κ ε) in 2 to 5 steps. Where it does not
///   converge, or H is not positive definite, a sparse QR of J (Eigen's SparseQR, COLAMD ordering; ~10x slower,
///   so only then) takes over, and decides the rank as ceres::Covariance does.
/// Everything runs on Eigen's own kernels on one thread, whose results depend on the data only. (SuiteSparseQR
/// with this column order, tried first, was as fast but still differed by 1e-15 between heap layouts.)

#include <optional>
#include <vector>

#include <ceres/problem.h>
#include <Eigen/Core>

namespace gvins {

/// The joint covariance of `blocks` in their tangent spaces, (Σ tangent sizes)² in the order of `blocks` (block i's
/// rows and columns follow block i − 1's), symmetric. `problem` is evaluated at the values its parameter blocks
/// hold now (as after a solve) and is not changed. Empty when a requested block is not active (absent, constant
/// or used by no residual block), when the evaluation fails, or when J is rank deficient (by the rank threshold of
/// SuiteSparseQR that ceres::Covariance uses): then there is no covariance to report, as when
/// ceres::Covariance::Compute returns false.
std::optional<Eigen::MatrixXd> marginalCovariance(ceres::Problem* problem, const std::vector<const double*>& blocks);

/// Conjugate-gradient steps at most before the QR takes over (each costs two products with J and an LDLᵀ solve;
/// ci_camera's windows take 2 to 5, ci_outage's 1 or 2).
inline constexpr int kMaxRefinementSteps = 20;
/// Converged when the last step changed no column of the solution by more than this, relative to the column: what
/// is left is this times the iteration's contraction per step (about κ² ε, tiny where a step changes this little).
/// On ci_outage the first step is below it in 68 of 99 windows, which then take one step instead of two.
inline constexpr double kRefinedTolerance = 1e-9;
/// After kMaxRefinementSteps, a last step below this is the rounding noise of the products (of order κ ε) and the
/// solution is kept; above it (κ beyond ~5e7) the QR takes over.
inline constexpr double kRefinementNoiseFloor = 1e-8;

}  // namespace gvins
