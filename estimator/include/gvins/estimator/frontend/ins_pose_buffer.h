#pragma once
/// The front-end's pose prior from the INS: a time-ordered buffer of INS poses (one per IMU sample, as the
/// GNSS/INS estimator outputs them) that answers T_w_b at any time inside the buffered range by linear
/// interpolation of the position and slerp of the attitude (IC-GVINS paper §III.C: the camera pose prior is
/// the INS at image time + td, interpolated between the IMU samples).

#include <cstddef>
#include <deque>
#include <optional>

#include <Eigen/Geometry>

#include "gvins/common/gps_time.h"
#include "gvins/common/nav_state.h"
#include "gvins/estimator/frontend/pose_source.h"

namespace gvins {

class InsPoseBuffer final : public PoseSource {
 public:
  /// `max_span_s`: poses older than the newest minus this are dropped (s, > 0). `max_gap_s`: no pose is
  /// interpolated across two samples further apart than this (an IMU gap), s (> 0).
  explicit InsPoseBuffer(double max_span_s = 10.0, double max_gap_s = 0.1);

  /// Appends the INS pose T_w_b (body -> w) at IMU time t (ns). A sample at the newest time replaces it; a
  /// sample before the newest throws InputError (time going backwards).
  void add(TimeNs t, const Eigen::Isometry3d& T_w_b);
  /// Same from an INS state (position and attitude of s, at s.t).
  void add(const NavState& s);
  /// Forgets every pose (e.g. when the INS is re-initialized).
  void clear() { poses_.clear(); }

  /// T_w_b at IMU time t_imu: exact at a sample, interpolated between the two samples around it; nullopt before
  /// the first pose (INS not initialized), outside the buffered range or inside a gap longer than max_gap_s.
  std::optional<Eigen::Isometry3d> poseAt(TimeNs t_imu) const override;

  size_t size() const { return poses_.size(); }
  bool empty() const { return poses_.empty(); }
  /// Oldest / newest buffered time (ns); only when not empty.
  TimeNs oldestTime() const { return poses_.front().t; }
  TimeNs newestTime() const { return poses_.back().t; }

 private:
  struct Pose {
    TimeNs t = 0;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  };
  TimeNs max_span_;
  TimeNs max_gap_;
  std::deque<Pose> poses_;
};

}  // namespace gvins
