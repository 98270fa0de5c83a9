// First-Estimate Jacobians (estimator/include/gvins/estimator/first_estimate_factor.h): the wrapped factor's
// residual is its inner factor's at the current values, and its Jacobian, as Ceres uses it (ambient ·
// PlusJacobian at the current value), is the inner factor's tangent Jacobian at the first estimate, for pose and
// Euclidean blocks alike; blocks without a first estimate keep the current Jacobian.
#include <memory>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "gvins/estimator/first_estimate_factor.h"
#include "gvins/estimator/pose_manifold.h"
#include "gvins/estimator/reprojection_factor.h"

namespace gvins {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::vector<double> pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond u = q.normalized();
  return {p.x(), p.y(), p.z(), u.x(), u.y(), u.z(), u.w()};
}

// A landmark seen from two keyframes 1.5 m apart, camera looking along body x.
std::shared_ptr<ceres::CostFunction> reprojection() {
  ReprojectionMeasurement m;
  m.bearing_i = Eigen::Vector3d(0.10, -0.05, 1.0).normalized();
  m.velocity_i = Eigen::Vector2d(0.3, -0.1);
  m.bearing_j = Eigen::Vector3d(0.16, -0.08, 1.0).normalized();
  m.velocity_j = Eigen::Vector2d(0.4, -0.2);
  return std::make_shared<ReprojectionFactor>(m, 1.5 / 400.0);
}

const Eigen::Quaterniond kCameraToBody(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) *
                                       Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));

struct Blocks {
  std::vector<std::vector<double>> values;
  std::vector<const double*> pointers() const {
    std::vector<const double*> p;
    for (const auto& v : values) p.push_back(v.data());
    return p;
  }
};

Blocks current() {
  return {{pose(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitZ()))),
           pose(Eigen::Vector3d(1.5, 0.03, -0.01), Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ()))),
           pose(Eigen::Vector3d(0.1, 0.0, -1.2), kCameraToBody),
           {0.1},
           {0.004}}};
}

// The first estimates, a little off the current values (as a state that moved after entering the prior).
Blocks firstEstimates() {
  return {{pose(Eigen::Vector3d(0.02, -0.01, 0.005), Eigen::Quaterniond(Eigen::AngleAxisd(0.03, Eigen::Vector3d(0.1, 0.2, 1.0).normalized()))),
           pose(Eigen::Vector3d(1.45, 0.05, 0.0), Eigen::Quaterniond(Eigen::AngleAxisd(0.07, Eigen::Vector3d::UnitZ()))),
           pose(Eigen::Vector3d(0.11, 0.01, -1.19), kCameraToBody * Eigen::Quaterniond(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX()))),
           {0.12},
           {0.0}}};
}

const std::vector<bool> kPose = {true, true, true, false, false};

/// Residual and tangent Jacobians (ambient · PlusJacobian at `at` for pose blocks) of f at `at`.
struct Linearization {
  Eigen::Vector2d residual;
  std::vector<Eigen::MatrixXd> tangent;
};

Linearization linearize(const ceres::CostFunction& f, const Blocks& at) {
  Linearization out;
  std::vector<std::vector<double>> jac(at.values.size());
  std::vector<double*> jp;
  for (size_t i = 0; i < at.values.size(); ++i) {
    jac[i].assign(2 * at.values[i].size(), 0.0);
    jp.push_back(jac[i].data());
  }
  const std::vector<const double*> p = at.pointers();
  EXPECT_TRUE(f.Evaluate(p.data(), out.residual.data(), jp.data()));
  PoseManifold manifold;
  for (size_t i = 0; i < at.values.size(); ++i) {
    const Eigen::Map<const RowMajor> ambient(jac[i].data(), 2, static_cast<Eigen::Index>(at.values[i].size()));
    if (kPose[i]) {
      Eigen::Matrix<double, 7, 6, Eigen::RowMajor> plus;
      manifold.PlusJacobian(at.values[i].data(), plus.data());
      out.tangent.push_back(ambient * plus);
    } else {
      out.tangent.push_back(ambient);
    }
  }
  return out;
}

std::vector<FirstEstimate> estimatesFor(const std::vector<bool>& which) {
  const Blocks fe = firstEstimates();
  std::vector<FirstEstimate> e(which.size());
  for (size_t i = 0; i < which.size(); ++i) {
    e[i].pose = kPose[i];
    if (which[i]) e[i].value = fe.values[i];
  }
  return e;
}

TEST(FirstEstimateFactor, ResidualAtTheCurrentValuesJacobianAtTheFirstEstimates) {
  const auto inner = reprojection();
  const FirstEstimateFactor wrapped(inner, estimatesFor({true, true, true, true, true}));
  const Linearization now = linearize(*inner, current());
  const Linearization first = linearize(*inner, firstEstimates());
  const Linearization w = linearize(wrapped, current());
  EXPECT_EQ(w.residual, now.residual);
  ASSERT_GT((now.residual - first.residual).norm(), 1.0);  // the two points differ: the test can tell them apart
  for (size_t i = 0; i < w.tangent.size(); ++i) {
    const double scale = first.tangent[i].cwiseAbs().maxCoeff();
    EXPECT_LT((w.tangent[i] - first.tangent[i]).cwiseAbs().maxCoeff(), 1e-12 * scale) << "block " << i;
    EXPECT_GT((now.tangent[i] - first.tangent[i]).cwiseAbs().maxCoeff(), 1e-4 * scale) << "block " << i;
  }
}

TEST(FirstEstimateFactor, BlocksWithoutAFirstEstimateKeepTheCurrentJacobian) {
  const auto inner = reprojection();
  // Only pose_i and td are fixed; pose_j, the extrinsic and the inverse depth are taken where they are, with
  // pose_i and td at their first estimates.
  const FirstEstimateFactor wrapped(inner, estimatesFor({true, false, false, false, true}));
  Blocks mixed = current();
  mixed.values[0] = firstEstimates().values[0];
  mixed.values[4] = firstEstimates().values[4];
  const Linearization expected = linearize(*inner, mixed);
  const Linearization w = linearize(wrapped, current());
  EXPECT_EQ(w.residual, linearize(*inner, current()).residual);
  for (size_t i = 0; i < w.tangent.size(); ++i) {
    const double scale = expected.tangent[i].cwiseAbs().maxCoeff();
    EXPECT_LT((w.tangent[i] - expected.tangent[i]).cwiseAbs().maxCoeff(), 1e-12 * scale) << "block " << i;
  }
  // Without any first estimate it is the inner factor.
  const FirstEstimateFactor plain(inner, estimatesFor({false, false, false, false, false}));
  const Linearization p = linearize(plain, current());
  const Linearization n = linearize(*inner, current());
  for (size_t i = 0; i < p.tangent.size(); ++i) EXPECT_EQ(p.tangent[i], n.tangent[i]) << "block " << i;
}

TEST(FirstEstimateFactor, RejectsEstimatesThatDoNotFitTheBlocks) {
  const auto inner = reprojection();
  EXPECT_THROW(FirstEstimateFactor(inner, estimatesFor({true, true, true, true})), std::invalid_argument);
  std::vector<FirstEstimate> e = estimatesFor({false, false, false, true, false});
  e[3].value = std::vector<double>{0.1, 0.2};  // an inverse depth is one number
  EXPECT_THROW(FirstEstimateFactor(inner, e), std::invalid_argument);
  e = estimatesFor({false, false, false, false, false});
  e[3].pose = true;  // a 1-parameter block is no pose
  EXPECT_THROW(FirstEstimateFactor(inner, e), std::invalid_argument);
  EXPECT_THROW(FirstEstimateFactor(nullptr, {}), std::invalid_argument);
}

}  // namespace
}  // namespace gvins
