// Marginalization: eliminating a block of a linear-Gaussian problem gives the exact marginal on the kept
// blocks (Schur complement), also with a pose block on the manifold and a rank-deficient dropped block; the prior's
// pose-block Jacobian (right Jacobian inverse, quaternion pseudo-inverse) against central differences; a weakly
// known state beside a tight one keeps its information through the numerical guard.
#include "gvins/estimator/marginalization.h"

#include <array>
#include <cmath>
#include <memory>
#include <utility>

#include <gtest/gtest.h>

#include "gvins/common/rotation.h"
#include "gvins/estimator/factors.h"
#include "jacobian_check.h"

namespace gvins {
namespace {

TEST(Marginalization, ScalarChainGivesTheExactMarginal) {
  // x0 ~ N(1, 0.1²); x1 − x0 ~ N(0, 0.2²) (random walk)  ⇒  x1 ~ N(1, 0.1² + 0.2²).
  double x0[1] = {0.7}, x1[1] = {3.4};  // linearization point away from the optimum (linear problem)
  std::vector<MarginalizationResidual> res = {
      {std::shared_ptr<ceres::CostFunction>(makeScalarPriorFactor(1.0, 0.1)), {x0}},
      {std::shared_ptr<ceres::CostFunction>(makeScalarRandomWalkFactor(0.2)), {x0, x1}}};
  MarginalizationPrior prior;
  ASSERT_TRUE(prior.compute(res, {x0}, {}));
  ASSERT_EQ(prior.keptBlocks().size(), 1u);
  EXPECT_EQ(prior.keptBlocks()[0], x1);
  EXPECT_EQ(prior.rank(), 1);
  std::unique_ptr<ceres::CostFunction> f(prior.makeCostFunction());
  // Information of the marginal: 1 / (0.1² + 0.2²); minimizer: x1 = 1.
  auto evalAt = [&](double x, double* jac) {
    double r = 0.0;
    const double* p[] = {&x};
    double* j[] = {jac};
    EXPECT_TRUE(f->Evaluate(p, &r, jac ? j : nullptr));
    return r;
  };
  double J = 0.0;
  const double r_at_1 = evalAt(1.0, &J);
  EXPECT_NEAR(r_at_1, 0.0, 1e-9);
  EXPECT_NEAR(J * J, 1.0 / (0.01 + 0.04), 1e-9);
}

/// The prior on x left by eliminating y from {y − x ~ N(0, 1), y ~ N(10, 1) with a Huber loss of δ (0: none)},
/// linearized at x = y = at: its Jacobian J and residual r at x = at.
std::pair<double, double> priorOfHuberChain(double at, double delta) {
  double x[1] = {at}, y[1] = {at};
  std::vector<MarginalizationResidual> res = {
      {std::shared_ptr<ceres::CostFunction>(makeScalarRandomWalkFactor(1.0)), {x, y}, 0.0},
      {std::shared_ptr<ceres::CostFunction>(makeScalarPriorFactor(10.0, 1.0)), {y}, delta}};
  MarginalizationPrior prior;
  EXPECT_TRUE(prior.compute(res, {y}, {}));
  std::unique_ptr<ceres::CostFunction> f(prior.makeCostFunction());
  double r = 0.0, J = 0.0;
  const double* p[] = {x};
  double* j[] = {&J};
  EXPECT_TRUE(f->Evaluate(p, &r, j));
  return {J, r};
}

TEST(Marginalization, HuberLossGivesTheWeightOfTheSolve) {
  // At x = y = 0 the outlier's |r| = 10: Huber's ρ'(100) = δ/|r| = 0.1, so its information is 0.1 and
  // eliminating y leaves 0.1 / 1.1 on x (the weight the solve gives it). Without the loss it would be 1 / 2.
  for (const double delta : {0.0, 1.0}) {
    const auto [J, r] = priorOfHuberChain(0.0, delta);
    const double w2 = delta > 0.0 ? 0.1 : 1.0;
    EXPECT_NEAR(J * J, w2 / (1.0 + w2), 1e-9) << "delta " << delta;
    // The gradient at the linearization point is the weighted one too: Jᵀ r = −w² · 10 / (1 + w²).
    EXPECT_NEAR(J * r, -w2 * 10.0 / (1.0 + w2), 1e-9) << "delta " << delta;
  }
  // Inside δ (|r| = 0.5) the loss is quadratic: the same prior as without it.
  for (const double delta : {0.0, 1.0}) EXPECT_NEAR(std::pow(priorOfHuberChain(9.5, delta).first, 2), 0.5, 1e-9);
}

TEST(Marginalization, PoseBlockPriorMatchesDirectPrior) {
  // A pose prior marginalized through a "copy" factor (GNSS-like position + prior) must reproduce the
  // original prior information on the kept pose when the dropped block is only tied by a prior on it.
  std::array<double, 7> pose{};
  const Eigen::Quaterniond q = quaternionFromEuler(Eigen::Vector3d(0.1, -0.2, 1.0));
  pose = {1.0, 2.0, 3.0, q.x(), q.y(), q.z(), q.w()};
  double bias[1] = {0.5};
  std::vector<MarginalizationResidual> res = {
      {std::shared_ptr<ceres::CostFunction>(makePosePriorFactor(Eigen::Vector3d(1.1, 2.0, 3.0), q,
                                                                Eigen::Vector3d(0.1, 0.2, 0.3),
                                                                Eigen::Vector3d(0.01, 0.02, 0.03))),
       {pose.data()}},
      {std::shared_ptr<ceres::CostFunction>(makeScalarPriorFactor(0.0, 1.0)), {bias}}};
  MarginalizationPrior prior;
  ASSERT_TRUE(prior.compute(res, {bias}, {pose.data()}));
  ASSERT_EQ(prior.keptBlocks().size(), 1u);
  EXPECT_EQ(prior.dimension(), 6);
  EXPECT_EQ(prior.rank(), 6);
  std::unique_ptr<ceres::CostFunction> f(prior.makeCostFunction());
  const double* p[] = {pose.data()};
  Eigen::Matrix<double, 6, 1> r;
  ASSERT_TRUE(f->Evaluate(p, r.data(), nullptr));
  // Same cost as the original prior at the linearization point: position off by 0.1 m at σ 0.1 → 1.
  EXPECT_NEAR(r.squaredNorm(), 1.0, 1e-9);
}

TEST(Marginalization, RankDeficientDroppedBlockLeavesTheExactMarginal) {
  // Dropped: x0 (prior and random walk to the kept x1) and a speed-bias block of which only the velocity is
  // constrained (zero-velocity factor): H_dd has 6 zero eigenvalues (the biases). The guarded pseudo-inverse must
  // ignore them and give the same marginal on x1 as without that block: x1 ~ N(1, 0.1² + 0.2²).
  double x0[1] = {0.7}, x1[1] = {3.4};
  std::array<double, 9> sb = {0.1, -0.2, 0.05, 1e-4, 2e-4, -1e-4, 0.01, 0.02, -0.03};
  std::vector<MarginalizationResidual> res = {
      {std::shared_ptr<ceres::CostFunction>(makeScalarPriorFactor(1.0, 0.1)), {x0}},
      {std::shared_ptr<ceres::CostFunction>(makeScalarRandomWalkFactor(0.2)), {x0, x1}},
      {std::shared_ptr<ceres::CostFunction>(makeZeroVelocityFactor(0.01)), {sb.data()}}};
  MarginalizationPrior prior;
  ASSERT_TRUE(prior.compute(res, {x0, sb.data()}, {}));
  ASSERT_EQ(prior.keptBlocks().size(), 1u);
  EXPECT_EQ(prior.keptBlocks()[0], x1);
  EXPECT_EQ(prior.rank(), 1);
  std::unique_ptr<ceres::CostFunction> f(prior.makeCostFunction());
  for (double x : {1.0, 2.5}) {
    double r = 0.0, J = 0.0;
    const double* p[] = {&x};
    double* j[] = {&J};
    ASSERT_TRUE(f->Evaluate(p, &r, j));
    ASSERT_TRUE(std::isfinite(r) && std::isfinite(J));
    EXPECT_NEAR(J * J, 1.0 / (0.01 + 0.04), 1e-9);
    EXPECT_NEAR(r, J * (x - 1.0), 1e-9);  // zero at the marginal's mean
  }
}

TEST(Marginalization, WeaklyKnownStateBesideATightOneKeepsItsInformation) {
  // The dynamic range of a vins window after minutes without GNSS: the relative pose of nodes 0.1 s apart known to
  // ~1e-7, the absolute position only to metres. Dropped d ~ N(0, (1e-7)²); kept a − d ~ N(0, (1e-7)²) and
  // b − d ~ N(0, 10²). The exact marginal on (a, b) has covariance [[2e-14, 1e-14], [1e-14, 100 + 1e-14]], so the
  // information Λ = [[5e13, −0.005], [−0.005, 0.01]] (to 1e-15 relative): eigenvalues ~5e13 and ~0.01. A guard
  // relative to the largest eigenvalue of H (1e-12 · 5e13 = 50) dropped b's 0.01 whole, and with it the only
  // thing that holds b (in the window: the absolute position); the guard on the Jacobi-scaled matrix keeps it.
  double d[1] = {0.0}, a[1] = {3e-7}, b[1] = {4.0};
  std::vector<MarginalizationResidual> res = {
      {std::shared_ptr<ceres::CostFunction>(makeScalarPriorFactor(0.0, 1e-7)), {d}},
      {std::shared_ptr<ceres::CostFunction>(makeScalarRandomWalkFactor(1e-7)), {d, a}},
      {std::shared_ptr<ceres::CostFunction>(makeScalarRandomWalkFactor(10.0)), {d, b}}};
  MarginalizationPrior prior;
  ASSERT_TRUE(prior.compute(res, {d}, {}));
  ASSERT_EQ(prior.keptBlocks().size(), 2u);
  EXPECT_EQ(prior.rank(), 2);
  std::unique_ptr<ceres::CostFunction> f(prior.makeCostFunction());
  double r[2] = {0.0, 0.0}, Ja[2] = {0.0, 0.0}, Jb[2] = {0.0, 0.0};
  const double* p[2] = {prior.keptBlocks()[0] == a ? a : b, prior.keptBlocks()[0] == a ? b : a};
  double* j[2] = {prior.keptBlocks()[0] == a ? Ja : Jb, prior.keptBlocks()[0] == a ? Jb : Ja};
  ASSERT_TRUE(f->Evaluate(p, r, j));
  const double info_aa = Ja[0] * Ja[0] + Ja[1] * Ja[1];
  const double info_bb = Jb[0] * Jb[0] + Jb[1] * Jb[1];
  const double info_ab = Ja[0] * Jb[0] + Ja[1] * Jb[1];
  EXPECT_NEAR(info_aa / 5e13, 1.0, 1e-9);
  EXPECT_NEAR(info_bb / 0.01, 1.0, 1e-6);
  EXPECT_NEAR(info_ab / -0.005, 1.0, 1e-6);
}

TEST(Marginalization, PoseBlockJacobianMatchesCentralDifferences) {
  // A prior on two poses (one kept pose tied to a dropped one by a zero-rotation factor, GNSS positions on both),
  // evaluated far from its linearization point (0.4 rad, 2 m away) where the right Jacobian inverse and the
  // quaternion pseudo-inverse matter.
  const Eigen::Quaterniond q0 = quaternionFromEuler(Eigen::Vector3d(0.1, -0.2, 1.0));
  const Eigen::Quaterniond q1 = quaternionFromEuler(Eigen::Vector3d(-0.3, 0.25, -2.0));
  std::array<double, 7> dropped = {1.0, 2.0, 3.0, q0.x(), q0.y(), q0.z(), q0.w()};
  std::array<double, 7> kept_a = {-4.0, 0.5, 1.0, q1.x(), q1.y(), q1.z(), q1.w()};
  std::array<double, 7> kept_b = {3.0, -1.0, 0.2, q0.x(), q0.y(), q0.z(), q0.w()};
  const Eigen::Vector3d lever(0.3, -0.1, -0.5);
  std::vector<MarginalizationResidual> res = {
      {std::shared_ptr<ceres::CostFunction>(makePosePriorFactor(Eigen::Vector3d(1.1, 2.0, 3.0), q0,
                                                                Eigen::Vector3d(0.1, 0.2, 0.3),
                                                                Eigen::Vector3d(0.01, 0.02, 0.03))),
       {dropped.data()}},
      {std::shared_ptr<ceres::CostFunction>(makeZeroRotationFactor(0.05)), {dropped.data(), kept_a.data()}},
      {std::shared_ptr<ceres::CostFunction>(makeZeroRotationFactor(0.02)), {dropped.data(), kept_b.data()}},
      {std::shared_ptr<ceres::CostFunction>(
           makeGnssFactor(Eigen::Vector3d(-4.2, 0.4, 0.7), Eigen::Vector3d(0.02, 0.02, 0.05), lever)),
       {kept_a.data()}}};
  MarginalizationPrior prior;
  ASSERT_TRUE(prior.compute(res, {dropped.data()}, {dropped.data(), kept_a.data(), kept_b.data()}));
  ASSERT_EQ(prior.keptBlocks().size(), 2u);
  std::unique_ptr<ceres::CostFunction> f(prior.makeCostFunction());
  PoseManifold manifold;
  std::vector<std::vector<double>> at(2, std::vector<double>(7));
  const Eigen::Matrix<double, 6, 1> da = (Eigen::Matrix<double, 6, 1>() << 2.0, -1.0, 0.5, 0.3, -0.2, 0.25).finished();
  const Eigen::Matrix<double, 6, 1> db = (Eigen::Matrix<double, 6, 1>() << -0.5, 1.5, 1.0, -0.1, 0.4, -0.1).finished();
  // Block order as the prior keeps them.
  for (int k = 0; k < 2; ++k) {
    const double* x0 = prior.keptBlocks()[k];
    manifold.Plus(x0, (x0 == kept_a.data() ? da : db).data(), at[k].data());
  }
  test::checkJacobians(*f, at);
}

}  // namespace
}  // namespace gvins
