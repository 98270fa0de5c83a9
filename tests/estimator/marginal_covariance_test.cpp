// marginalCovariance: on a small window-like problem (poses on the project's manifold, speed-bias blocks, GNSS
// fixes with a lever arm, robust losses with residuals beyond their knee, a constant block and an unused one) it
// equals ceres::Covariance's dense-SVD reference; it is bit-identical when the same problem's blocks sit at other
// addresses in the opposite order (ceres::Covariance with SPARSE_QR is not: on this problem its two results differ
// by up to 1.1e-15, measured when this was written); two states tied far tighter than they are known keep their
// variance on both paths (preconditioned iteration, QR); it reports no covariance for a singular information or a
// block that is not estimated.
#include "gvins/estimator/marginal_covariance.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include <ceres/autodiff_cost_function.h>
#include <ceres/covariance.h>
#include <ceres/loss_function.h>
#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "gvins/estimator/factors.h"
#include "gvins/estimator/pose_manifold.h"

namespace gvins {
namespace {

/// Motion between consecutive nodes, in the body frame of the first: r = (R_iᵀ (p_j − p_i − v_i dt)) / σ_p and
/// (sb_j − sb_i) / σ_sb (velocity and biases as random walks). Couples pose_i, sb_i, pose_j, sb_j with rotation.
struct MotionLink {
  double dt, sigma_p, sigma_sb;
  template <typename T>
  bool operator()(const T* pose_i, const T* sb_i, const T* pose_j, const T* sb_j, T* r) const {
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_i(pose_i), p_j(pose_j), v_i(sb_i);
    const Eigen::Map<const Eigen::Quaternion<T>> q_i(pose_i + 3);
    const Eigen::Matrix<T, 3, 1> dp = q_i.conjugate() * (p_j - p_i - v_i * T(dt));
    for (int k = 0; k < 3; ++k) r[k] = dp[k] / T(sigma_p);
    for (int k = 0; k < 9; ++k) r[3 + k] = (sb_j[k] - sb_i[k]) / T(sigma_sb);
    return true;
  }
};

/// A residual on a speed-bias block and the constant scale block (whose column must not appear): r = (v_x s − 1) / σ.
struct ScaledSpeed {
  template <typename T>
  bool operator()(const T* sb, const T* scale, T* r) const {
    r[0] = (sb[0] * scale[0] - T(1.0)) / T(0.5);
    return true;
  }
};

/// The blocks of a small window, placed in one buffer either in node order or in reverse node order, so that the
/// two layouts give the blocks' addresses opposite orders while the problem's content is the same.
struct TestWindow {
  static constexpr int kNodes = 8;
  std::vector<double> storage;
  std::vector<double*> pose, sb;
  double* scale = nullptr;
  double* unused = nullptr;
  PoseManifold manifold;

  explicit TestWindow(bool reversed) : storage(kNodes * 16 + 2 + 64) {
    std::vector<double*> slots;
    for (int i = 0; i < kNodes; ++i) slots.push_back(storage.data() + 16 * i);
    if (reversed) std::reverse(slots.begin(), slots.end());
    for (int i = 0; i < kNodes; ++i) {
      pose.push_back(slots[i]);
      sb.push_back(slots[i] + 7);
    }
    scale = storage.data() + 16 * kNodes + (reversed ? 32 : 0);
    unused = storage.data() + 16 * kNodes + (reversed ? 0 : 32);
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    for (int i = 0; i < kNodes; ++i) {
      const Eigen::Quaterniond q =
          Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * i + 0.1 * n(rng), Eigen::Vector3d(0.1, 0.2, 1.0).normalized()))
              .normalized();
      const double p[3] = {2.0 * i + 0.1 * n(rng), 0.5 * i + 0.1 * n(rng), 0.05 * n(rng)};
      std::copy(p, p + 3, pose[i]);
      std::copy(q.coeffs().data(), q.coeffs().data() + 4, pose[i] + 3);
      for (int k = 0; k < 9; ++k) sb[i][k] = (k < 3 ? 2.0 : 1e-3) * (1.0 + 0.1 * n(rng));
    }
    scale[0] = 1.01;
    unused[0] = 3.0;
  }

  /// The problem, built in the same order for both layouts (it owns its cost and loss functions); without the
  /// robust losses when `losses` is false.
  std::unique_ptr<ceres::Problem> build(bool losses = true) {
    ceres::Problem::Options po;
    po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    auto problem = std::make_unique<ceres::Problem>(po);
    for (int i = 0; i < kNodes; ++i) {
      problem->AddParameterBlock(pose[i], 7, &manifold);
      problem->AddParameterBlock(sb[i], 9);
    }
    problem->AddParameterBlock(scale, 1);
    problem->SetParameterBlockConstant(scale);
    problem->AddParameterBlock(unused, 1);  // used by no residual: not estimated (Ceres treats it as constant)
    problem->AddResidualBlock(makePosePriorFactor(Eigen::Vector3d(0.1, -0.1, 0.0), Eigen::Quaterniond::Identity(),
                                                  Eigen::Vector3d::Constant(0.5), Eigen::Vector3d::Constant(0.2)),
                              nullptr, pose[0]);
    Eigen::Matrix<double, 9, 1> sb0 = Eigen::Matrix<double, 9, 1>::Zero(), sb_std;
    sb0.head<3>().setConstant(2.0);
    sb_std << 1.0, 1.0, 1.0, 1e-2, 1e-2, 1e-2, 0.1, 0.1, 0.1;
    problem->AddResidualBlock(makeSpeedBiasPriorFactor(sb0, sb_std), nullptr, sb[0]);
    const Eigen::Vector3d lever(0.3, -0.2, -1.1);
    for (int i = 0; i < kNodes; ++i) {
      // Fixes near the node (a lever arm, so attitude enters); two of them far off, beyond their loss's knee.
      Eigen::Vector3d fix = Eigen::Map<const Eigen::Vector3d>(pose[i]) +
                            Eigen::Map<const Eigen::Quaterniond>(pose[i] + 3) * lever +
                            Eigen::Vector3d(0.02 * i, -0.01, 0.03);
      ceres::LossFunction* loss = nullptr;
      if (i == 3) {
        fix += Eigen::Vector3d(0.8, 0.0, 0.0);
        loss = new ceres::HuberLoss(1.0);
      } else if (i == 5) {
        fix += Eigen::Vector3d(0.0, 0.5, 0.4);
        loss = new ceres::CauchyLoss(1.0);  // ρ'' < 0: Ceres' corrector's general branch
      }
      if (!losses) {
        delete loss;
        loss = nullptr;
      }
      problem->AddResidualBlock(makeGnssFactor(fix, Eigen::Vector3d(0.1, 0.1, 0.2), lever), loss, pose[i]);
      problem->AddResidualBlock(makeBiasErrorFactor(0.05, 0.5), nullptr, sb[i]);
      problem->AddResidualBlock(new ceres::AutoDiffCostFunction<ScaledSpeed, 1, 9, 1>(new ScaledSpeed), nullptr, sb[i],
                                scale);
      if (i + 1 < kNodes) {
        problem->AddResidualBlock(
            new ceres::AutoDiffCostFunction<MotionLink, 12, 7, 9, 7, 9>(new MotionLink{1.0, 0.05, 0.02}), nullptr,
            pose[i], sb[i], pose[i + 1], sb[i + 1]);
        problem->AddResidualBlock(makeZeroRotationFactor(0.5), nullptr, pose[i], pose[i + 1]);
      }
    }
    return problem;
  }
};

/// ceres::Covariance's joint covariance of (pose, sb) in the tangent spaces, assembled as marginalCovariance's.
std::optional<Eigen::MatrixXd> ceresCovariance(ceres::Problem* problem, const double* pose, const double* sb,
                                               ceres::CovarianceAlgorithmType algorithm) {
  ceres::Covariance::Options co;
  co.algorithm_type = algorithm;
  if (algorithm == ceres::SPARSE_QR) co.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  ceres::Covariance cov(co);
  if (!cov.Compute({{pose, pose}, {sb, sb}, {pose, sb}}, problem)) return std::nullopt;
  Eigen::Matrix<double, 6, 6, Eigen::RowMajor> pp;
  Eigen::Matrix<double, 9, 9, Eigen::RowMajor> ss;
  Eigen::Matrix<double, 6, 9, Eigen::RowMajor> ps;
  if (!cov.GetCovarianceBlockInTangentSpace(pose, pose, pp.data()) ||
      !cov.GetCovarianceBlockInTangentSpace(sb, sb, ss.data()) ||
      !cov.GetCovarianceBlockInTangentSpace(pose, sb, ps.data()))
    return std::nullopt;
  Eigen::MatrixXd c(15, 15);
  c << pp, ps, ps.transpose(), ss;
  return c;
}

TEST(MarginalCovariance, EqualsCeresDenseSvdReference) {
  TestWindow w(false);
  std::unique_ptr<ceres::Problem> problem = w.build();
  for (const int node : {TestWindow::kNodes - 1, 5, 3, 0}) {
    const std::optional<Eigen::MatrixXd> ours = marginalCovariance(problem.get(), {w.pose[node], w.sb[node]});
    const std::optional<Eigen::MatrixXd> ref =
        ceresCovariance(problem.get(), w.pose[node], w.sb[node], ceres::DENSE_SVD);
    ASSERT_TRUE(ours && ref) << "node " << node;
    ASSERT_EQ(ours->rows(), 15);
    ASSERT_EQ(ours->cols(), 15);
    // Scale-free: each entry against √(C_ii C_jj) (the entry of a correlation of 1); the states span 1e-6..1 in σ.
    double worst = 0.0;
    for (int i = 0; i < 15; ++i) {
      for (int j = 0; j < 15; ++j) {
        worst = std::max(worst, std::abs((*ours)(i, j) - (*ref)(i, j)) / std::sqrt((*ref)(i, i) * (*ref)(j, j)));
      }
    }
    EXPECT_LT(worst, 1e-9) << "node " << node;
    EXPECT_TRUE(ours->isApprox(ours->transpose(), 0.0)) << "symmetric";
  }
}

TEST(MarginalCovariance, RobustLossEntersTheInformation) {
  // The Huber and Cauchy fixes lie beyond their knees, so the losses reduce their weight: with them the position
  // covariance of their nodes is larger than without (the dense-SVD comparison above includes both nodes).
  TestWindow robust(false), plain(false);
  std::unique_ptr<ceres::Problem> with_losses = robust.build(true);
  std::unique_ptr<ceres::Problem> without = plain.build(false);
  for (const int node : {3, 5}) {
    const std::optional<Eigen::MatrixXd> c_robust = marginalCovariance(with_losses.get(), {robust.pose[node]});
    const std::optional<Eigen::MatrixXd> c_plain = marginalCovariance(without.get(), {plain.pose[node]});
    ASSERT_TRUE(c_robust && c_plain);
    const double robust_var = c_robust->topLeftCorner(3, 3).trace();
    const double plain_var = c_plain->topLeftCorner(3, 3).trace();
    EXPECT_GT(robust_var, 1.05 * plain_var) << "node " << node;
  }
}

TEST(MarginalCovariance, SameContentAtOtherAddressesIsBitIdentical) {
  TestWindow forward(false), reversed(true);
  ASSERT_LT(forward.pose[0], forward.pose[1]);
  ASSERT_GT(reversed.pose[0], reversed.pose[1]);  // the addresses' order flips, the content is the same
  std::unique_ptr<ceres::Problem> a = forward.build();
  std::unique_ptr<ceres::Problem> b = reversed.build();
  const int last = TestWindow::kNodes - 1;
  const std::optional<Eigen::MatrixXd> ca = marginalCovariance(a.get(), {forward.pose[last], forward.sb[last]});
  const std::optional<Eigen::MatrixXd> cb = marginalCovariance(b.get(), {reversed.pose[last], reversed.sb[last]});
  ASSERT_TRUE(ca && cb);
  ASSERT_EQ(ca->size(), cb->size());
  EXPECT_EQ(std::memcmp(ca->data(), cb->data(), sizeof(double) * static_cast<size_t>(ca->size())), 0)
      << "max |difference| " << (*ca - *cb).cwiseAbs().maxCoeff();
}

/// Var(x2) for x1 ~ N(0, 0.3²), x2 ~ N(0, 0.3²), x2 − x1 ~ N(0, σ²): two states tied far tighter than they are
/// known, as two window nodes a few milliseconds apart. Information [[p + w, −w], [−w, p + w]], p = 1/0.3², w = 1/σ².
double tightlyTiedVariance(double sigma) {
  double x1[1] = {0.3}, x2[1] = {-0.2};
  ceres::Problem problem;
  problem.AddResidualBlock(makeScalarPriorFactor(0.0, 0.3), nullptr, x1);
  problem.AddResidualBlock(makeScalarPriorFactor(0.0, 0.3), nullptr, x2);
  problem.AddResidualBlock(makeScalarRandomWalkFactor(sigma), nullptr, x1, x2);
  const std::optional<Eigen::MatrixXd> c = marginalCovariance(&problem, {x2});
  return c ? (*c)(0, 0) : -1.0;
}

double exactTightlyTiedVariance(double sigma) {
  const double p = 1.0 / (0.3 * 0.3), w = 1.0 / (sigma * sigma);
  return (p + w) / (p * (p + 2.0 * w));  // (p + w) / ((p + w)² − w²), without the cancellation
}

TEST(MarginalCovariance, TightlyTiedStatesKeepTheirAccuracy) {
  // σ = 1e-7 (κ(J) ≈ 4e6): in JᵀJ, p is rounded beside w = 1e14, and its LDLᵀ alone gives Var(x2) off by 1.6e-4
  // (κ² ε; worked out in double precision when this was written); the preconditioned iteration recovers it.
  // σ = 1e-9: p is lost in p + 1e18, JᵀJ is singular in floating point, and the QR of J takes over, accurate to
  // its κ ε (κ ≈ 4e8). Measured: 3e-16 and 1.2e-8.
  EXPECT_NEAR(tightlyTiedVariance(1e-7) / exactTightlyTiedVariance(1e-7), 1.0, 1e-9);
  EXPECT_NEAR(tightlyTiedVariance(1e-9) / exactTightlyTiedVariance(1e-9), 1.0, 1e-6);
}

TEST(MarginalCovariance, NoCovarianceWithoutFullInformation) {
  // A pose held by one position fix with a lever arm: J = [I, −R [l]×] has rank 3 of 6, so H = JᵀJ is singular
  // (its LDLᵀ pivots are rounding noise, not exactly 0).
  PoseManifold manifold;
  const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()));
  double pose[7] = {1.0, 2.0, 3.0, q.x(), q.y(), q.z(), q.w()};
  double constant[1] = {1.0}, unused[1] = {2.0}, absent[1] = {3.0};
  ceres::Problem::Options po;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddParameterBlock(pose, 7, &manifold);
  problem.AddResidualBlock(
      makeGnssFactor(Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::Vector3d::Constant(0.1), Eigen::Vector3d(0.5, -0.3, 1.2)),
      nullptr, pose);
  EXPECT_FALSE(marginalCovariance(&problem, {pose}));
  // With an attitude prior it has one.
  problem.AddResidualBlock(
      makePosePriorFactor(Eigen::Vector3d::Zero(), q, Eigen::Vector3d::Constant(100.0), Eigen::Vector3d::Constant(0.1)),
      nullptr, pose);
  EXPECT_TRUE(marginalCovariance(&problem, {pose}));
  // A constant block, a block of no residual and a block not in the problem are not estimated: nothing to report.
  problem.AddResidualBlock(makeScalarPriorFactor(1.0, 0.1), nullptr, constant);
  problem.SetParameterBlockConstant(constant);
  problem.AddParameterBlock(unused, 1);
  EXPECT_FALSE(marginalCovariance(&problem, {pose, constant}));
  EXPECT_FALSE(marginalCovariance(&problem, {unused}));
  EXPECT_FALSE(marginalCovariance(&problem, {absent}));
  EXPECT_TRUE(marginalCovariance(&problem, {pose}));
}

}  // namespace
}  // namespace gvins
