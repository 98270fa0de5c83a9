#include "gvins/common/rotation.h"

#include <cmath>

namespace gvins {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Quaterniond quatExp(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const double half = 0.5 * theta;
  double w;
  double k;  // sin(theta/2) / theta
  if (theta < 1e-8) {
    w = 1.0 - theta * theta / 8.0;
    k = 0.5 - theta * theta / 48.0;
  } else {
    w = std::cos(half);
    k = std::sin(half) / theta;
  }
  Eigen::Quaterniond q(w, k * phi.x(), k * phi.y(), k * phi.z());
  return q.normalized();
}

Eigen::Matrix3d so3Exp(const Eigen::Vector3d& phi) {
  const double theta2 = phi.squaredNorm();
  const Eigen::Matrix3d K = skew(phi);
  if (theta2 < 1e-16) return Eigen::Matrix3d::Identity() + K + 0.5 * K * K;
  const double theta = std::sqrt(theta2);
  return Eigen::Matrix3d::Identity() + (std::sin(theta) / theta) * K +
         ((1.0 - std::cos(theta)) / theta2) * K * K;
}

Eigen::Vector3d quatLog(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // shortest rotation, angle in [0, π]
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  if (s < 1e-10) {
    // theta ≈ 2 s; 2 atan2(s, w)/s → 2/w (1 - s²/(3w²)) for small s.
    return (2.0 / q.w()) * (1.0 - s * s / (3.0 * q.w() * q.w())) * v;
  }
  const double theta = 2.0 * std::atan2(s, q.w());
  return (theta / s) * v;
}

Eigen::Vector3d so3Log(const Eigen::Matrix3d& R) { return quatLog(Eigen::Quaterniond(R)); }

Eigen::Matrix3d rightJacobian(const Eigen::Vector3d& phi) {
  const double theta2 = phi.squaredNorm();
  const Eigen::Matrix3d K = skew(phi);
  if (theta2 < 1e-10) return Eigen::Matrix3d::Identity() - 0.5 * K + K * K / 6.0;
  const double theta = std::sqrt(theta2);
  return Eigen::Matrix3d::Identity() - ((1.0 - std::cos(theta)) / theta2) * K +
         ((theta - std::sin(theta)) / (theta2 * theta)) * K * K;
}

Eigen::Matrix3d rightJacobianInverse(const Eigen::Vector3d& phi) {
  const double theta2 = phi.squaredNorm();
  const Eigen::Matrix3d K = skew(phi);
  if (theta2 < 1e-10) return Eigen::Matrix3d::Identity() + 0.5 * K + K * K / 12.0;
  const double theta = std::sqrt(theta2);
  const double coeff = 1.0 / theta2 - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  return Eigen::Matrix3d::Identity() + 0.5 * K + coeff * K * K;
}

double rotationAngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return quatLog(a.conjugate() * b).norm();
}

Eigen::Vector3d eulerFromRotation(const Eigen::Matrix3d& R) {
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  double roll;
  double yaw;
  if (std::hypot(R(0, 0), R(1, 0)) < 1e-12) {
    roll = 0.0;
    yaw = std::atan2(-R(0, 1), R(1, 1));
  } else {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  }
  if (yaw < 0.0) yaw += 2.0 * kPi;
  if (yaw >= 2.0 * kPi) yaw -= 2.0 * kPi;
  return {roll, pitch, yaw};
}

Eigen::Matrix3d rotationFromEuler(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Quaterniond quaternionFromEuler(const Eigen::Vector3d& rpy) {
  return Eigen::Quaterniond(rotationFromEuler(rpy)).normalized();
}

double wrapToPi(double angle) {
  double a = std::fmod(angle + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  return a - kPi;
}

}  // namespace gvins
