#pragma once
/// Where the front-end gets its pose prior: the INS (or, in tests, the truth). No dependency on the INS code.

#include <optional>

#include <Eigen/Geometry>

#include "gvins/common/gps_time.h"

namespace gvins {

/// A source of body poses T_w_b (body -> w) at arbitrary IMU times, e.g. the INS interpolated between its
/// samples. Implementations must be deterministic; they are called from the front-end's thread only.
class PoseSource {
 public:
  virtual ~PoseSource() = default;
  /// T_w_b at IMU time t_imu (ns), or nullopt when the source cannot give one (not initialized, out of range).
  virtual std::optional<Eigen::Isometry3d> poseAt(TimeNs t_imu) const = 0;
};

}  // namespace gvins
