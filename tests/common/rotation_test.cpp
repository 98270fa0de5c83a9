#include "gvins/common/rotation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gvins/common/nav_state.h"

namespace gvins {
namespace {

TEST(So3, ExpLogRoundTripIncludingNearZeroAndPi) {
  const double angles[] = {0.0, 1e-12, 1e-9, 1e-6, 0.1, 1.0, 3.0, kPi - 1e-6, kPi - 1e-9};
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (double a : angles) {
    const Eigen::Vector3d phi = a * axis;
    const Eigen::Vector3d back = so3Log(so3Exp(phi));
    EXPECT_LT((back - phi).norm(), 1e-9 * std::max(1.0, a)) << a;
    EXPECT_LT((quatLog(quatExp(phi)) - phi).norm(), 1e-12 + 1e-9 * a) << a;
  }
}

TEST(So3, LogAtExactlyPiHasAnglePi) {
  const Eigen::Matrix3d R = so3Exp(kPi * Eigen::Vector3d::UnitY());
  EXPECT_NEAR(so3Log(R).norm(), kPi, 1e-9);
  EXPECT_NEAR(std::abs(so3Log(R).y()), kPi, 1e-9);
}

TEST(So3, MatrixAndQuaternionExpAgree) {
  const Eigen::Vector3d phi(0.2, -1.1, 0.7);
  EXPECT_LT((so3Exp(phi) - quatExp(phi).toRotationMatrix()).norm(), 1e-14);
}

TEST(So3, RightJacobianFirstOrder) {
  const Eigen::Vector3d phi(0.4, -0.3, 1.2);
  const Eigen::Vector3d d(1e-6, -2e-6, 0.5e-6);
  const Eigen::Matrix3d lhs = so3Exp(phi + d);
  const Eigen::Matrix3d rhs = so3Exp(phi) * so3Exp(rightJacobian(phi) * d);
  EXPECT_LT((lhs - rhs).norm(), 1e-11);
  EXPECT_LT((rightJacobian(phi) * rightJacobianInverse(phi) - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  const Eigen::Vector3d tiny(1e-9, 0, 0);
  EXPECT_LT((rightJacobian(tiny) * rightJacobianInverse(tiny) - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(Euler, RoundTripAndYawRange) {
  const Eigen::Vector3d rpy(0.1, -0.2, 3.5);
  const Eigen::Vector3d back = eulerFromRotation(rotationFromEuler(rpy));
  EXPECT_NEAR(back.x(), 0.1, 1e-12);
  EXPECT_NEAR(back.y(), -0.2, 1e-12);
  EXPECT_NEAR(back.z(), 3.5, 1e-12);
  const Eigen::Vector3d neg = eulerFromRotation(rotationFromEuler({0.0, 0.0, -0.5}));
  EXPECT_NEAR(neg.z(), 2 * kPi - 0.5, 1e-12);
}

TEST(Euler, ConventionIsZyxFrdInNed) {
  // Yaw 90°: the body x (forward) axis points east.
  const Eigen::Matrix3d R = rotationFromEuler({0.0, 0.0, kPi / 2});
  EXPECT_LT((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  // Pitch up 10°: the forward axis has a negative down component.
  const Eigen::Matrix3d P = rotationFromEuler({0.0, 10 * kDegToRad, 0.0});
  EXPECT_LT((P * Eigen::Vector3d::UnitX()).z(), 0.0);
  // Roll right 10°: the right (y) axis points down.
  const Eigen::Matrix3d Q = rotationFromEuler({10 * kDegToRad, 0.0, 0.0});
  EXPECT_GT((Q * Eigen::Vector3d::UnitY()).z(), 0.0);
}

TEST(Euler, GimbalLockGivesFiniteAngles) {
  const Eigen::Vector3d e = eulerFromRotation(rotationFromEuler({0.0, kPi / 2, 0.3}));
  EXPECT_TRUE(e.allFinite());
  EXPECT_NEAR(e.y(), kPi / 2, 1e-7);
}

TEST(NavState, BoxplusBoxminusAreInverse) {
  NavState a;
  a.p_w_b = {1, 2, 3};
  a.v_w_b = {0.5, -0.2, 0.1};
  a.q_w_b = quatExp({0.3, -0.2, 2.0});
  Eigen::Matrix<double, 9, 1> d;
  d << 0.1, -0.2, 0.3, 0.01, 0.02, -0.03, 0.05, -0.02, 0.4;
  const NavState b = a.boxplus(d);
  EXPECT_LT((b.boxminus(a) - d).norm(), 1e-12);
  // Right perturbation: the attitude moves in the body frame.
  EXPECT_LT((b.q_w_b.toRotationMatrix() - a.q_w_b.toRotationMatrix() * so3Exp(d.tail<3>())).norm(), 1e-12);
}

}  // namespace
}  // namespace gvins
