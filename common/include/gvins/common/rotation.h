#pragma once
/// SO(3) helpers. Conventions (DESIGN §3): Hamilton quaternions, perturbation on the right with the full
/// angle, R ⊗ Exp(δ). Euler angles are ZYX (yaw, pitch, roll applied in that order), body FRD in NED,
/// returned as (roll, pitch, yaw) with yaw in [0, 2π) — the i2Nav convention.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gvins/common/units.h"  // kPi, kDegToRad, kRadToDeg: most callers of the Euler helpers need them

namespace gvins {

/// Skew-symmetric matrix [v×], so that skew(a) * b = a × b.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

/// Exp: rotation vector (rad) to rotation matrix. Exact; Taylor branch for |phi| < 1e-8.
Eigen::Matrix3d so3Exp(const Eigen::Vector3d& phi);
/// Exp: rotation vector (rad) to unit quaternion.
Eigen::Quaterniond quatExp(const Eigen::Vector3d& phi);
/// Log: rotation matrix to rotation vector with |phi| in [0, π]. Accurate near 0 and near π.
Eigen::Vector3d so3Log(const Eigen::Matrix3d& R);
/// Log: unit quaternion to rotation vector with |phi| in [0, π] (q and -q give the same result).
Eigen::Vector3d quatLog(const Eigen::Quaterniond& q);

/// Right Jacobian of SO(3): Exp(phi + d) ≈ Exp(phi) Exp(Jr(phi) d).
Eigen::Matrix3d rightJacobian(const Eigen::Vector3d& phi);
/// Inverse of the right Jacobian: Log(Exp(phi) Exp(d)) ≈ phi + Jr^-1(phi) d.
Eigen::Matrix3d rightJacobianInverse(const Eigen::Vector3d& phi);

/// Rotation angle (rad, in [0, π]) between two rotations: |Log(A^T B)|.
double rotationAngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

/// (roll, pitch, yaw) in rad of R_n_b (body FRD to NED), ZYX order, yaw in [0, 2π).
/// At pitch = ±90° (gimbal lock) roll is set to 0 and yaw carries the whole rotation about the vertical.
Eigen::Vector3d eulerFromRotation(const Eigen::Matrix3d& R_n_b);
/// R_n_b from (roll, pitch, yaw) in rad: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rotationFromEuler(const Eigen::Vector3d& roll_pitch_yaw);
/// Quaternion form of rotationFromEuler.
Eigen::Quaterniond quaternionFromEuler(const Eigen::Vector3d& roll_pitch_yaw);

/// Wraps an angle (rad) into [-π, π).
double wrapToPi(double angle);

}  // namespace gvins
