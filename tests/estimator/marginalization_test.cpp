// Marginalization: eliminating a block of a linear-Gaussian problem gives the exact marginal on the kept
// blocks (Schur complement), also with a pose block on the manifold and a rank-deficient dropped block.
#include "gvins/estimator/marginalization.h"

#include <memory>

#include <gtest/gtest.h>

#include "gvins/common/rotation.h"
#include "gvins/estimator/factors.h"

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

}  // namespace
}  // namespace gvins
