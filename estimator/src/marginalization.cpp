#include "gvins/estimator/marginalization.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "gvins/common/rotation.h"
#include "gvins/estimator/pose_manifold.h"

namespace gvins {

namespace {

struct BlockInfo {
  int ambient = 0;
  int tangent = 0;
  bool pose = false;
  int offset = 0;
};

// Tangent difference x ⊟ x0 of one block.
Eigen::VectorXd blockMinus(const double* x, const std::vector<double>& x0, bool pose) {
  if (pose) {
    Eigen::VectorXd d(6);
    PoseManifold().Minus(x, x0.data(), d.data());
    return d;
  }
  Eigen::VectorXd d(x0.size());
  for (size_t i = 0; i < x0.size(); ++i) d[i] = x[i] - x0[i];
  return d;
}

class MarginalizationFactor final : public ceres::CostFunction {
 public:
  MarginalizationFactor(std::vector<int> ambient, std::vector<bool> pose, std::vector<std::vector<double>> x0,
                        Eigen::MatrixXd J0, Eigen::VectorXd e0)
      : ambient_(std::move(ambient)), pose_(std::move(pose)), x0_(std::move(x0)), J0_(std::move(J0)),
        e0_(std::move(e0)) {
    set_num_residuals(static_cast<int>(e0_.size()));
    for (int a : ambient_) mutable_parameter_block_sizes()->push_back(a);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int n = static_cast<int>(e0_.size());
    Eigen::VectorXd dx(n);
    int off = 0;
    std::vector<Eigen::Matrix3d> jr_inv(ambient_.size(), Eigen::Matrix3d::Identity());
    for (size_t b = 0; b < ambient_.size(); ++b) {
      for (int i = 0; i < ambient_[b]; ++i)
        if (!std::isfinite(parameters[b][i])) return false;
      const Eigen::VectorXd d = blockMinus(parameters[b], x0_[b], pose_[b]);
      dx.segment(off, d.size()) = d;
      if (pose_[b]) jr_inv[b] = rightJacobianInverse(d.tail<3>());
      off += static_cast<int>(d.size());
    }
    Eigen::Map<Eigen::VectorXd> r(residuals, n);
    r = e0_ + J0_ * dx;
    if (!r.allFinite()) return false;
    if (jacobians == nullptr) return true;
    off = 0;
    for (size_t b = 0; b < ambient_.size(); ++b) {
      const int t = pose_[b] ? 6 : ambient_[b];
      if (jacobians[b] != nullptr) {
        if (pose_[b]) {
          // d(x ⊟ x0)/dδ at x (δ on the right of x): I for position, Jr⁻¹(Log(q0⁻¹ q)) for attitude.
          Eigen::MatrixXd jt = J0_.middleCols(off, 6);
          jt.rightCols(3) = jt.rightCols(3) * jr_inv[b];
          const Eigen::Quaterniond q(parameters[b][6], parameters[b][3], parameters[b][4], parameters[b][5]);
          const Eigen::Matrix<double, 3, 4> pinv = 4.0 * quaternionPlusJacobian(q).transpose();
          Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 7, Eigen::RowMajor>> m(jacobians[b], n, 7);
          m.leftCols(3) = jt.leftCols(3);
          m.rightCols(4) = jt.rightCols(3) * pinv;
        } else {
          Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> m(jacobians[b], n, t);
          m = J0_.middleCols(off, t);
        }
      }
      off += t;
    }
    return true;
  }

 private:
  std::vector<int> ambient_;
  std::vector<bool> pose_;
  std::vector<std::vector<double>> x0_;
  Eigen::MatrixXd J0_;
  Eigen::VectorXd e0_;
};

}  // namespace

bool MarginalizationPrior::compute(const std::vector<MarginalizationResidual>& residuals,
                                   const std::vector<double*>& drop, const std::vector<double*>& pose_blocks) {
  kept_.clear();
  ambient_sizes_.clear();
  is_pose_.clear();
  x0_.clear();
  rank_ = 0;
  // Collect blocks: dropped ones first, then kept, in order of appearance.
  std::map<double*, BlockInfo> info;
  std::vector<double*> order_drop, order_keep;
  auto isPose = [&](double* p) { return std::find(pose_blocks.begin(), pose_blocks.end(), p) != pose_blocks.end(); };
  auto isDrop = [&](double* p) { return std::find(drop.begin(), drop.end(), p) != drop.end(); };
  for (const auto& res : residuals) {
    const auto& sizes = res.cost->parameter_block_sizes();
    for (size_t i = 0; i < res.blocks.size(); ++i) {
      double* p = res.blocks[i];
      if (info.count(p)) continue;
      BlockInfo bi;
      bi.ambient = sizes[i];
      bi.pose = isPose(p);
      bi.tangent = bi.pose ? 6 : sizes[i];
      info[p] = bi;
      (isDrop(p) ? order_drop : order_keep).push_back(p);
    }
  }
  int m = 0;
  for (double* p : order_drop) {
    info[p].offset = m;
    m += info[p].tangent;
  }
  int n = m;
  for (double* p : order_keep) {
    info[p].offset = n;
    n += info[p].tangent;
  }
  const int r = n - m;
  if (r == 0) return false;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  PoseManifold manifold;
  for (const auto& res : residuals) {
    const int nr = res.cost->num_residuals();
    const auto& sizes = res.cost->parameter_block_sizes();
    std::vector<std::vector<double>> jac(res.blocks.size());
    std::vector<double*> jptr(res.blocks.size());
    for (size_t i = 0; i < res.blocks.size(); ++i) {
      jac[i].resize(nr * sizes[i]);
      jptr[i] = jac[i].data();
    }
    Eigen::VectorXd rv(nr);
    std::vector<const double*> params(res.blocks.begin(), res.blocks.end());
    if (!res.cost->Evaluate(params.data(), rv.data(), jptr.data())) return false;
    if (res.huber_delta > 0.0) {
      const double s = rv.squaredNorm();
      if (s > res.huber_delta * res.huber_delta) {
        const double w = std::sqrt(res.huber_delta / std::sqrt(s));  // √ρ'(s), ρ'(s) = δ/√s beyond δ
        rv *= w;
        for (auto& j : jac)
          for (double& x : j) x *= w;
      }
    }
    std::vector<Eigen::MatrixXd> jt(res.blocks.size());
    for (size_t i = 0; i < res.blocks.size(); ++i) {
      const BlockInfo& bi = info[res.blocks[i]];
      const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> ja(
          jac[i].data(), nr, bi.ambient);
      if (bi.pose) {
        Eigen::Matrix<double, 7, 6, Eigen::RowMajor> plus;
        manifold.PlusJacobian(res.blocks[i], plus.data());
        jt[i] = ja * plus;
      } else {
        jt[i] = ja;
      }
    }
    for (size_t i = 0; i < res.blocks.size(); ++i) {
      const BlockInfo& bi = info[res.blocks[i]];
      b.segment(bi.offset, bi.tangent) += jt[i].transpose() * rv;
      for (size_t j = 0; j < res.blocks.size(); ++j) {
        const BlockInfo& bj = info[res.blocks[j]];
        H.block(bi.offset, bj.offset, bi.tangent, bj.tangent) += jt[i].transpose() * jt[j];
      }
    }
  }
  // Guarded eigen-decomposition of a symmetric information matrix A ≈ D V Λ Vᵀ D, with D = diag(A)^½. The rank is
  // decided on the Jacobi-scaled matrix D⁻¹ A D⁻¹ (unit diagonal), not on A itself: the window's information
  // spans many orders of magnitude (the relative pose of two nodes 0.1 s apart is known to ~1e-4 m, the absolute
  // position of a vins window after minutes without GNSS only to metres), and a threshold relative to A's
  // largest eigenvalue dropped the weakly known directions whole. Without GNSS the absolute position and yaw are
  // held by nothing else, so the window then moved freely along them: jumps of metres in one solve and divergence
  // of every vins run longer than a few minutes (tools/memory/long_camera_10min.yaml, 10 min on the campus
  // avenue: ATE 1310 m; with the scaled guard 1.9 m). A diagonal entry under kEigenFloor is no
  // information at all and is left out (its row and column zero).
  auto guardedEigen = [](const Eigen::MatrixXd& A, Eigen::VectorXd* vals, Eigen::MatrixXd* vecs,
                         Eigen::VectorXd* scale, Eigen::VectorXd* inv_scale) {
    const Eigen::Index size = A.rows();
    *scale = Eigen::VectorXd::Zero(size);
    *inv_scale = Eigen::VectorXd::Zero(size);
    for (Eigen::Index i = 0; i < size; ++i) {
      if (A(i, i) > kEigenFloor) {
        (*scale)[i] = std::sqrt(A(i, i));
        (*inv_scale)[i] = 1.0 / (*scale)[i];
      }
    }
    const Eigen::MatrixXd S = inv_scale->asDiagonal() * (0.5 * (A + A.transpose())) * inv_scale->asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(S);
    *vals = es.eigenvalues();
    *vecs = es.eigenvectors();
    const double lmax = std::max(vals->size() > 0 ? vals->maxCoeff() : 0.0, 0.0);
    const double thr = kEigenThreshold * lmax;
    int rank = 0;
    for (int i = 0; i < vals->size(); ++i) {
      if ((*vals)[i] > thr) {
        ++rank;
      } else {
        (*vals)[i] = 0.0;
      }
    }
    return rank;
  };
  Eigen::MatrixXd Hp;
  Eigen::VectorXd bp;
  if (m > 0) {
    Eigen::VectorXd vals, scale, inv_scale;
    Eigen::MatrixXd vecs;
    guardedEigen(H.topLeftCorner(m, m), &vals, &vecs, &scale, &inv_scale);
    Eigen::VectorXd inv_vals = vals;
    for (int i = 0; i < inv_vals.size(); ++i) inv_vals[i] = vals[i] > 0.0 ? 1.0 / vals[i] : 0.0;
    // A = D S D with S⁺ = V Λ⁺ Vᵀ: A⁺ = D⁻¹ V Λ⁺ Vᵀ D⁻¹ on the kept subspace.
    const Eigen::MatrixXd W = inv_scale.asDiagonal() * vecs;
    const Eigen::MatrixXd Hdd_inv = W * inv_vals.asDiagonal() * W.transpose();
    const Eigen::MatrixXd Hkd = H.block(m, 0, r, m);
    Hp = H.bottomRightCorner(r, r) - Hkd * Hdd_inv * Hkd.transpose();
    bp = b.tail(r) - Hkd * Hdd_inv * b.head(m);
  } else {
    Hp = H.bottomRightCorner(r, r);
    bp = b.tail(r);
  }
  Eigen::VectorXd vals, scale, inv_scale;
  Eigen::MatrixXd vecs;
  rank_ = guardedEigen(Hp, &vals, &vecs, &scale, &inv_scale);
  const Eigen::VectorXd s = vals.cwiseSqrt();
  Eigen::VectorXd s_inv = s;
  for (int i = 0; i < s.size(); ++i) s_inv[i] = s[i] > 0.0 ? 1.0 / s[i] : 0.0;
  // H_p = D V Λ Vᵀ D = J0ᵀ J0 with J0 = Λ^½ Vᵀ D, and J0ᵀ e0 = b_p with e0 = Λ^-½ Vᵀ D⁻¹ b_p.
  J0_ = s.asDiagonal() * vecs.transpose() * scale.asDiagonal();
  e0_ = s_inv.asDiagonal() * vecs.transpose() * inv_scale.asDiagonal() * bp;
  for (double* p : order_keep) {
    const BlockInfo& bi = info[p];
    kept_.push_back(p);
    ambient_sizes_.push_back(bi.ambient);
    is_pose_.push_back(bi.pose);
    x0_.emplace_back(p, p + bi.ambient);
  }
  return true;
}

ceres::CostFunction* MarginalizationPrior::makeCostFunction() const {
  return new MarginalizationFactor(ambient_sizes_, is_pose_, x0_, J0_, e0_);
}

}  // namespace gvins
