// The pose manifold satisfies Ceres' manifold invariants (the checks of ceres/manifold_test_utils.h, written
// out here because the test target links GoogleTest without gmock).
#include "gvins/estimator/pose_manifold.h"

#include <random>

#include <gtest/gtest.h>

#include "gvins/common/rotation.h"

namespace gvins {
namespace {

using Vec7 = Eigen::Matrix<double, 7, 1>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

Vec7 randomPose(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec7 x;
  for (int i = 0; i < 3; ++i) x[i] = 10.0 * n(rng);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  x.tail<4>() = q.normalized().coeffs();
  return x;
}

Vec6 randomDelta(std::mt19937& rng, double scale) {
  std::normal_distribution<double> n(0.0, scale);
  Vec6 d;
  for (int i = 0; i < 6; ++i) d[i] = n(rng);
  return d;
}

// Distance between poses that treats q and −q as equal.
double poseDistance(const Vec7& a, const Vec7& b) {
  const double dq = std::min((a.tail<4>() - b.tail<4>()).norm(), (a.tail<4>() + b.tail<4>()).norm());
  return (a.head<3>() - b.head<3>()).norm() + dq;
}

TEST(PoseManifold, CeresInvariantsHold) {
  PoseManifold m;
  std::mt19937 rng(42);
  constexpr double kTol = 1e-9;
  constexpr double kStep = 1e-6;       // central-difference step for the Jacobian checks
  constexpr double kJacTol = 1e-8;
  for (int trial = 0; trial < 50; ++trial) {
    const Vec7 x = randomPose(rng);
    Vec6 delta = randomDelta(rng, trial < 25 ? 0.3 : 1.0);
    // Minus(Plus(x, δ), x) = δ holds for rotation angles below π (as in Ceres' own checks).
    while (delta.tail<3>().norm() > 3.0) delta = randomDelta(rng, 1.0);
    const Vec7 y = randomPose(rng);
    Vec7 out;
    Vec6 d;
    // Plus(x, 0) = x
    m.Plus(x.data(), Vec6::Zero().eval().data(), out.data());
    EXPECT_LT(poseDistance(out, x), kTol);
    // Minus(x, x) = 0
    m.Minus(x.data(), x.data(), d.data());
    EXPECT_LT(d.norm(), kTol);
    // Minus(Plus(x, δ), x) = δ  (|δθ| < π)
    m.Plus(x.data(), delta.data(), out.data());
    m.Minus(out.data(), x.data(), d.data());
    EXPECT_LT((d - delta).norm(), kTol);
    // Plus(x, Minus(y, x)) = y
    m.Minus(y.data(), x.data(), d.data());
    m.Plus(x.data(), d.data(), out.data());
    EXPECT_LT(poseDistance(out, y), kTol);
    // PlusJacobian vs central differences of Plus at δ = 0.
    Eigen::Matrix<double, 7, 6, Eigen::RowMajor> jp;
    m.PlusJacobian(x.data(), jp.data());
    for (int i = 0; i < 6; ++i) {
      Vec6 e = Vec6::Zero();
      e[i] = kStep;
      Vec7 a, b;
      m.Plus(x.data(), e.data(), a.data());
      const Vec6 me = -e;
      m.Plus(x.data(), me.data(), b.data());
      EXPECT_LT(((a - b) / (2 * kStep) - jp.col(i)).norm(), kJacTol) << "column " << i;
    }
    // MinusJacobian vs central differences of Minus(x ⊞ ε along the ambient direction, x).
    Eigen::Matrix<double, 6, 7, Eigen::RowMajor> jm;
    m.MinusJacobian(x.data(), jm.data());
    // (a) MinusJacobian · PlusJacobian = I.
    EXPECT_LT((jm * jp - Eigen::Matrix<double, 6, 6>::Identity()).norm(), kTol);
    // (b) Along each ambient axis projected on the quaternion sphere.
    for (int i = 0; i < 7; ++i) {
      Vec7 a = x, b = x;
      a[i] += kStep;
      b[i] -= kStep;
      a.tail<4>().normalize();
      b.tail<4>().normalize();
      Vec6 da, db;
      m.Minus(a.data(), x.data(), da.data());
      m.Minus(b.data(), x.data(), db.data());
      // The normalization removes the radial component, which MinusJacobian annihilates as well.
      Vec7 dir = Vec7::Zero();
      dir[i] = 1.0;
      if (i >= 3) dir.tail<4>() -= x.tail<4>().dot(dir.tail<4>()) * x.tail<4>();
      EXPECT_LT(((da - db) / (2 * kStep) - jm * dir).norm(), 1e-7) << "column " << i;
    }
  }
}

TEST(PoseManifold, TangentToAmbientReproducesTangentJacobian) {
  std::mt19937 rng(7);
  const Vec7 x = randomPose(rng);
  const Eigen::Quaterniond q(x.tail<4>());
  Eigen::Matrix<double, 2, 6> jt;
  jt << 1, 2, 3, 4, 5, 6, -1, 0.5, 2, -3, 0.1, 9;
  Eigen::Matrix<double, 2, 7, Eigen::RowMajor> ja;
  poseTangentToAmbient<2>(jt, q, ja.data());
  PoseManifold m;
  Eigen::Matrix<double, 7, 6, Eigen::RowMajor> jp;
  m.PlusJacobian(x.data(), jp.data());
  EXPECT_LT((ja * jp - jt).norm(), 1e-12);
}

}  // namespace
}  // namespace gvins
