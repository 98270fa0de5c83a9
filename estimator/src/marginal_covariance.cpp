#include "gvins/estimator/marginal_covariance.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <ceres/crs_matrix.h>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseQR>

namespace gvins {

namespace {
using SparseColMajor = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// The active blocks in order of first use by the residual blocks (insertion order), with their column offsets.
/// The hash map is only looked up, never iterated, so its own (address-dependent) order does not leak out.
struct ColumnOrder {
  std::vector<double*> blocks;
  std::unordered_map<const double*, int> offset;
  int columns = 0;
};

ColumnOrder activeBlocksInOrderOfUse(const ceres::Problem& problem) {
  ColumnOrder order;
  std::vector<ceres::ResidualBlockId> residuals;
  problem.GetResidualBlocks(&residuals);
  std::vector<double*> used;
  for (const ceres::ResidualBlockId id : residuals) {
    problem.GetParameterBlocksForResidualBlock(id, &used);
    for (double* block : used) {
      if (problem.IsParameterBlockConstant(block) || order.offset.count(block) > 0) continue;
      order.offset.emplace(block, order.columns);
      order.blocks.push_back(block);
      order.columns += problem.ParameterBlockTangentSize(block);
    }
  }
  return order;
}

/// Largest over the columns of ‖d_j‖∞ / ‖x_j‖∞: the relative size of a correction, column by column (the columns
/// of H⁻¹ differ in scale by the states' units).
double relativeCorrection(const Eigen::MatrixXd& d, const Eigen::MatrixXd& x) {
  double worst = 0.0;
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    const double scale = x.col(j).cwiseAbs().maxCoeff();
    worst = std::max(worst, scale > 0.0 ? d.col(j).cwiseAbs().maxCoeff() / scale : INFINITY);
  }
  return worst;
}

/// X = H⁻¹ U, H = JᵀJ, by conjugate gradients preconditioned with the sparse LDLᵀ of H as formed in floating point,
/// the products with H taken as Jᵀ(J p), from J (after the corrected semi-normal equations and the preconditioned
/// CG for least squares in Björck, "Numerical Methods for Least Squares Problems", SIAM 1996). The LDLᵀ alone is
/// accurate to about κ² ε (κ: J's condition number after Jacobi scaling), because forming H squared κ; its errors
/// lie in the few directions where J is nearly singular, so the preconditioned operator has all but a few
/// eigenvalues at 1 and the iteration reaches the κ ε of a QR of J in a few steps. Each column is its own
/// iteration. Empty when H is not positive definite or the iteration does not converge (κ² ε near 1 or beyond):
/// the caller then takes the QR.
std::optional<Eigen::MatrixXd> solveByPreconditionedCg(const Eigen::Map<const SparseColMajor>& Jt,
                                                       const Eigen::MatrixXd& unit) {
  const SparseColMajor H = Jt * Jt.transpose();
  const Eigen::SimplicialLDLT<SparseColMajor> ldlt(H);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0.0)) return std::nullopt;
  const auto applyH = [&Jt](const Eigen::MatrixXd& v) -> Eigen::MatrixXd {
    const Eigen::MatrixXd jv = Jt.transpose() * v;
    return Jt * jv;
  };
  Eigen::MatrixXd x = ldlt.solve(unit);
  Eigen::MatrixXd r = unit - applyH(x);
  Eigen::MatrixXd z = ldlt.solve(r);
  Eigen::MatrixXd p = z;
  Eigen::VectorXd rz = r.cwiseProduct(z).colwise().sum().transpose();
  double rel = INFINITY;
  for (int step = 0; step < kMaxRefinementSteps; ++step) {
    const Eigen::MatrixXd q = applyH(p);
    const Eigen::VectorXd pq = p.cwiseProduct(q).colwise().sum().transpose();
    Eigen::VectorXd alpha = Eigen::VectorXd::Zero(rz.size());
    for (Eigen::Index j = 0; j < rz.size(); ++j) {
      if (pq[j] > 0.0) alpha[j] = rz[j] / pq[j];  // a column already solved exactly has p = 0: nothing to do
    }
    const Eigen::MatrixXd dx = p * alpha.asDiagonal();
    x += dx;
    rel = relativeCorrection(dx, x);
    if (!std::isfinite(rel)) return std::nullopt;
    if (rel <= kRefinedTolerance) return x;
    r -= q * alpha.asDiagonal();
    z = ldlt.solve(r);
    const Eigen::VectorXd rz_next = r.cwiseProduct(z).colwise().sum().transpose();
    Eigen::VectorXd beta = Eigen::VectorXd::Zero(rz.size());
    for (Eigen::Index j = 0; j < rz.size(); ++j) {
      if (rz[j] > 0.0) beta[j] = rz_next[j] / rz[j];
    }
    p = z + p * beta.asDiagonal();
    rz = rz_next;
  }
  if (rel <= kRefinementNoiseFloor) return x;
  return std::nullopt;
}

/// X = H⁻¹ U by a sparse QR of J, J P = Q R, H⁻¹ = P R⁻¹ R⁻ᵀ Pᵀ (COLAMD ordering, a function of J's pattern).
/// Empty when J is rank deficient by Eigen's default threshold 20 (m + n) ε max_j ‖J_j‖, SuiteSparseQR's default
/// tolerance, with which ceres::Covariance (SPARSE_QR) decides the same.
std::optional<Eigen::MatrixXd> solveByQr(const Eigen::Map<const SparseColMajor>& Jt, const Eigen::MatrixXd& unit) {
  SparseColMajor J = Jt.transpose();
  J.makeCompressed();
  const Eigen::SparseQR<SparseColMajor, Eigen::COLAMDOrdering<int>> qr(J);
  if (qr.info() != Eigen::Success || qr.rank() < J.cols()) return std::nullopt;
  Eigen::MatrixXd y = qr.colsPermutation().transpose() * unit;
  const SparseColMajor r = qr.matrixR().topLeftCorner(J.cols(), J.cols());
  r.triangularView<Eigen::Upper>().transpose().solveInPlace(y);
  r.triangularView<Eigen::Upper>().solveInPlace(y);
  return Eigen::MatrixXd(qr.colsPermutation() * y);
}
}  // namespace

std::optional<Eigen::MatrixXd> marginalCovariance(ceres::Problem* problem, const std::vector<const double*>& blocks) {
  const ColumnOrder order = activeBlocksInOrderOfUse(*problem);
  std::vector<int> first_column, size;
  int k = 0;
  for (const double* block : blocks) {
    const auto it = order.offset.find(block);
    if (it == order.offset.end()) return std::nullopt;
    first_column.push_back(it->second);
    size.push_back(problem->ParameterBlockTangentSize(block));
    k += size.back();
  }

  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = order.blocks;
  eo.apply_loss_function = true;  // as ceres::Covariance::Options::apply_loss_function (its default)
  eo.num_threads = 1;
  ceres::CRSMatrix crs;
  if (!problem->Evaluate(eo, nullptr, nullptr, nullptr, &crs)) return std::nullopt;
  if (crs.num_cols != order.columns) return std::nullopt;
  // A row-major J in CRS is a column-major Jᵀ: mapped without a copy.
  const Eigen::Map<const SparseColMajor> Jt(crs.num_cols, crs.num_rows, static_cast<int>(crs.values.size()),
                                            crs.rows.data(), crs.cols.data(), crs.values.data());

  Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(order.columns, k);
  for (size_t b = 0, c = 0; b < blocks.size(); ++b) {
    for (int j = 0; j < size[b]; ++j, ++c) unit(first_column[b] + j, static_cast<Eigen::Index>(c)) = 1.0;
  }
  std::optional<Eigen::MatrixXd> columns = solveByPreconditionedCg(Jt, unit);  // the requested columns of H⁻¹
  if (!columns) columns = solveByQr(Jt, unit);
  if (!columns || !columns->allFinite()) return std::nullopt;

  Eigen::MatrixXd cov(k, k);
  for (size_t b = 0, r = 0; b < blocks.size(); r += static_cast<size_t>(size[b]), ++b) {
    cov.middleRows(static_cast<Eigen::Index>(r), size[b]) = columns->middleRows(first_column[b], size[b]);
  }
  return Eigen::MatrixXd(0.5 * (cov + cov.transpose()));
}

}  // namespace gvins
