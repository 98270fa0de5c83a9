#pragma once
/// Where the front-end gets its pose prior: the INS (or, in tests, the truth). No dependency on the INS code.

#include <optional>

#include <Eigen/Geometry>

#include "gvins/common/gps_time.h"

namespace gvins {

/// The pose a fraction s ∈ [0, 1] of the way from (q_a, p_a) to (q_b, p_b): slerp of the attitude, linear
/// interpolation of the position. One rule for every pose between two known ones (InsPoseBuffer between INS
/// samples, VisualFrontend::correctPoses between window nodes).
inline Eigen::Isometry3d interpolatePose(const Eigen::Quaterniond& q_a, const Eigen::Vector3d& p_a,
                                         const Eigen::Quaterniond& q_b, const Eigen::Vector3d& p_b, double s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q_a.slerp(s, q_b).normalized().toRotationMatrix();
  T.translation() = (1.0 - s) * p_a + s * p_b;
  return T;
}

/// A source of body poses T_w_b (body -> w) at arbitrary IMU times, e.g. the INS interpolated between its
/// samples. Implementations must be deterministic; they are called from the front-end's thread only.
class PoseSource {
 public:
  virtual ~PoseSource() = default;
  /// T_w_b at IMU time t_imu (ns), or nullopt when the source cannot give one (not initialized, out of range).
  virtual std::optional<Eigen::Isometry3d> poseAt(TimeNs t_imu) const = 0;
};

}  // namespace gvins
