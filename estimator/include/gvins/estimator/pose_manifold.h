#pragma once
/// The pose manifold of the project for Ceres 2.1: a pose parameter block is 7 doubles
/// [p_w_b (m, w frame), q_w_b (x, y, z, w)], the tangent is 6 doubles [δp, δθ] with
///   x ⊞ δ = [p + δp, q ⊗ Exp(δθ)]   (position additive, attitude on the right, full angle; DESIGN §3).
/// Ceres' EigenQuaternionManifold uses a different convention (left, half angle) and must not be mixed in.
///
/// Analytic cost functions in this project compute Jacobians with respect to the tangent [δp, δθ]; the helper
/// poseTangentToAmbient() turns such an n×6 block into the n×7 ambient Jacobian Ceres expects, so that
/// J_ambient · PlusJacobian(x) == J_tangent exactly.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <ceres/manifold.h>

namespace gvins {

/// Number of doubles in a pose parameter block and in its tangent space.
inline constexpr int kPoseAmbientSize = 7;
inline constexpr int kPoseTangentSize = 6;

/// Right, full-angle pose manifold (see file comment).
class PoseManifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return kPoseAmbientSize; }
  int TangentSize() const override { return kPoseTangentSize; }
  /// x_plus_delta = x ⊞ delta; the quaternion is re-normalized.
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  /// 7×6 row-major Jacobian of Plus(x, δ) with respect to δ at δ = 0.
  bool PlusJacobian(const double* x, double* jacobian) const override;
  /// y_minus_x = y ⊟ x = [p_y − p_x, Log(q_x⁻¹ ⊗ q_y)], so that Plus(x, Minus(y, x)) == y.
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  /// 6×7 row-major Jacobian of Minus(y, x) with respect to y at y = x.
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

/// The 4×3 derivative of q ⊗ Exp(δθ) with respect to δθ at δθ = 0, rows in (x, y, z, w) storage order.
Eigen::Matrix<double, 4, 3> quaternionPlusJacobian(const Eigen::Quaterniond& q);

/// Converts an n×6 Jacobian with respect to the pose tangent [δp, δθ] at q into the n×7 ambient Jacobian
/// (row-major, as Ceres hands it out) with ambient · PlusJacobian == tangent. `ambient` has n rows (Rows may be
/// Eigen::Dynamic). `tangent` must not alias `ambient`.
template <int Rows>
void poseTangentToAmbient(const Eigen::Matrix<double, Rows, 6>& tangent, const Eigen::Quaterniond& q,
                          double* ambient) {
  Eigen::Map<Eigen::Matrix<double, Rows, 7, Eigen::RowMajor>> out(ambient, tangent.rows(), 7);
  out.template leftCols<3>() = tangent.template leftCols<3>();
  // PlusJacobian's quaternion block is ½ M with orthonormal columns M (unit q), so its pseudo-inverse is 2 Mᵀ.
  const Eigen::Matrix<double, 4, 3> plus_q = quaternionPlusJacobian(q);
  out.template rightCols<4>() = tangent.template rightCols<3>() * (4.0 * plus_q.transpose());
}

}  // namespace gvins
