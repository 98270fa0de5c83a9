#include "gvins/estimator/frontend/ins_pose_buffer.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "gvins/common/error.h"

namespace gvins {

InsPoseBuffer::InsPoseBuffer(double max_span_s, double max_gap_s)
    : max_span_(secondsToNs(max_span_s)), max_gap_(secondsToNs(max_gap_s)) {
  if (!(max_span_s > 0.0) || !(max_gap_s > 0.0))
    throw InputError("", 0, "ins_pose_buffer", "max_span_s and max_gap_s must be > 0");
}

void InsPoseBuffer::add(TimeNs t, const Eigen::Isometry3d& T_w_b) {
  Pose p;
  p.t = t;
  p.p = T_w_b.translation();
  p.q = Eigen::Quaterniond(T_w_b.linear()).normalized();
  if (!poses_.empty()) {
    if (t < poses_.back().t)
      throw InputError("", 0, "ins_pose_buffer",
                       "pose at " + std::to_string(t) + " ns before the newest " + std::to_string(poses_.back().t));
    if (t == poses_.back().t) poses_.pop_back();  // the INS re-mechanized this sample: the newer value wins
  }
  poses_.push_back(p);
  while (poses_.size() > 2 && poses_.front().t < t - max_span_) poses_.pop_front();
}

void InsPoseBuffer::add(const NavState& s) { add(s.t, s.pose()); }

std::optional<Eigen::Isometry3d> InsPoseBuffer::poseAt(TimeNs t_imu) const {
  if (poses_.empty() || t_imu < poses_.front().t || t_imu > poses_.back().t) return std::nullopt;
  // First sample at or after t_imu.
  const auto hi = std::lower_bound(poses_.begin(), poses_.end(), t_imu,
                                   [](const Pose& p, TimeNs t) { return p.t < t; });
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (hi->t == t_imu) {
    T.linear() = hi->q.toRotationMatrix();
    T.translation() = hi->p;
    return T;
  }
  const auto lo = std::prev(hi);
  if (hi->t - lo->t > max_gap_) return std::nullopt;
  const double a = static_cast<double>(t_imu - lo->t) / static_cast<double>(hi->t - lo->t);
  return interpolatePose(lo->q, lo->p, hi->q, hi->p, a);
}

}  // namespace gvins
