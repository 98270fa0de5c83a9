#include "gvins/estimator/pose_manifold.h"

#include "gvins/common/rotation.h"

namespace gvins {

namespace {
using Vec3Map = Eigen::Map<const Eigen::Vector3d>;
using QuatMap = Eigen::Map<const Eigen::Quaterniond>;
}  // namespace

Eigen::Matrix<double, 4, 3> quaternionPlusJacobian(const Eigen::Quaterniond& q) {
  // d/dδ (q ⊗ [δ/2, 1]) = ½ L(q)[:, vector part], L(q) the left-multiplication matrix in (x, y, z, w) order.
  const double x = q.x(), y = q.y(), z = q.z(), w = q.w();
  Eigen::Matrix<double, 4, 3> j;
  j << w, -z, y,   //
      z, w, -x,    //
      -y, x, w,    //
      -x, -y, -z;
  return 0.5 * j;
}

bool PoseManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  Eigen::Map<Eigen::Vector3d> p_out(x_plus_delta);
  Eigen::Map<Eigen::Quaterniond> q_out(x_plus_delta + 3);
  p_out = Vec3Map(x) + Vec3Map(delta);
  q_out = (QuatMap(x + 3) * quatExp(Vec3Map(delta + 3))).normalized();
  return true;
}

bool PoseManifold::PlusJacobian(const double* x, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 7, 6, Eigen::RowMajor>> j(jacobian);
  j.setZero();
  j.topLeftCorner<3, 3>().setIdentity();
  j.bottomRightCorner<4, 3>() = quaternionPlusJacobian(QuatMap(x + 3));
  return true;
}

bool PoseManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  Eigen::Map<Eigen::Vector3d> dp(y_minus_x);
  Eigen::Map<Eigen::Vector3d> dtheta(y_minus_x + 3);
  dp = Vec3Map(y) - Vec3Map(x);
  dtheta = quatLog(QuatMap(x + 3).conjugate() * QuatMap(y + 3));
  return true;
}

bool PoseManifold::MinusJacobian(const double* x, double* jacobian) const {
  Eigen::Map<Eigen::Matrix<double, 6, 7, Eigen::RowMajor>> j(jacobian);
  j.setZero();
  j.topLeftCorner<3, 3>().setIdentity();
  // Log(q_x⁻¹ ⊗ y) ≈ 2 vec(q_x⁻¹ ⊗ y) near y = q_x; its derivative is 4 (PlusJacobian block)ᵀ (orthonormal).
  j.bottomRightCorner<3, 4>() = 4.0 * quaternionPlusJacobian(QuatMap(x + 3)).transpose();
  return true;
}

}  // namespace gvins
