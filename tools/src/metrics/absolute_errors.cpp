#include "gvins/tools/absolute_errors.h"

#include <algorithm>
#include <cmath>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"

namespace gvins::tools {

namespace {

void checkPaired(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est) {
  GVINS_ASSERT(truth.size() == est.size(), "absolute errors need associated (paired) trajectories");
}

// Angle (rad, [0, π]) of a rotation given as a quaternion; atan2 keeps full precision near 0 and π.
double quaternionAngle(const Eigen::Quaterniond& q) { return 2.0 * std::atan2(q.vec().norm(), std::fabs(q.w())); }

double wrapDeg(double a) {
  // (−180, 180]: wrapToPi gives [−π, π); map −180 to +180.
  const double w = wrapToPi(a * kDegToRad) * kRadToDeg;
  return w <= -180.0 ? w + 360.0 : w;
}

}  // namespace

double horizontalError(const StampedPose& truth, const StampedPose& est) {
  return std::hypot(est.p.x() - truth.p.x(), est.p.y() - truth.p.y());
}

double verticalError(const StampedPose& truth, const StampedPose& est) { return std::fabs(est.p.z() - truth.p.z()); }

double translationError(const StampedPose& truth, const StampedPose& est) { return (truth.p - est.p).norm(); }

double rotationErrorDeg(const StampedPose& truth, const StampedPose& est) {
  return quaternionAngle(truth.q.conjugate() * est.q) * kRadToDeg;
}

Eigen::Vector3d attitudeAxisError(const StampedPose& truth, const StampedPose& est) {
  const Eigen::Matrix3d R_err = (truth.q.conjugate() * est.q).toRotationMatrix();
  const Eigen::Vector3d rpy = eulerFromRotation(R_err);
  return {wrapDeg(rpy.x() * kRadToDeg), wrapDeg(rpy.y() * kRadToDeg), wrapDeg(rpy.z() * kRadToDeg)};
}

std::vector<double> translationErrors(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est) {
  checkPaired(truth, est);
  std::vector<double> e(truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) e[k] = translationError(truth[k], est[k]);
  return e;
}

std::vector<double> rotationErrorsDeg(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est) {
  checkPaired(truth, est);
  std::vector<double> e(truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) e[k] = rotationErrorDeg(truth[k], est[k]);
  return e;
}

AttitudeAxisErrors attitudeAxisErrors(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est) {
  checkPaired(truth, est);
  AttitudeAxisErrors a;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const Eigen::Vector3d e = attitudeAxisError(truth[k], est[k]);
    a.roll_deg.push_back(e.x());
    a.pitch_deg.push_back(e.y());
    a.yaw_deg.push_back(e.z());
  }
  a.roll = computeStatistics(a.roll_deg);
  a.pitch = computeStatistics(a.pitch_deg);
  a.yaw = computeStatistics(a.yaw_deg);
  return a;
}

PositionComponentErrors positionComponentErrors(const std::vector<StampedPose>& truth,
                                                const std::vector<StampedPose>& est) {
  checkPaired(truth, est);
  PositionComponentErrors c;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    c.horizontal_m.push_back(horizontalError(truth[k], est[k]));
    c.vertical_m.push_back(verticalError(truth[k], est[k]));
  }
  c.horizontal = computeStatistics(c.horizontal_m);
  c.vertical = computeStatistics(c.vertical_m);
  return c;
}

OutageReport outageDrift(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est,
                         const std::vector<OutageInterval>& outages) {
  checkPaired(truth, est);
  OutageReport report;
  double sum_sq = 0.0;
  for (std::size_t o = 0; o < outages.size(); ++o) {
    const OutageInterval& iv = outages[o];
    const std::string field = "outage " + std::to_string(o + 1);
    if (iv.duration <= 0) throw InputError(field + ": duration must be positive");
    OutageDrift d;
    d.interval = iv;
    const TimeNs end = iv.start + iv.duration;
    // Associated poses are time ordered (by either trajectory; the truth time is used here).
    for (std::size_t k = 0; k < truth.size(); ++k) {
      if (truth[k].t < iv.start || truth[k].t > end) continue;
      const double h = horizontalError(truth[k], est[k]);
      if (d.n == 0 || h > d.max_horizontal_m) {
        d.max_horizontal_m = h;
        d.t_max = truth[k].t;
      }
      d.final_horizontal_m = h;
      ++d.n;
    }
    if (d.n == 0) throw InputError(field + ": no associated pose inside the outage interval");
    sum_sq += d.max_horizontal_m * d.max_horizontal_m;
    report.outages.push_back(d);
  }
  if (!outages.empty()) report.rms_max_horizontal_m = std::sqrt(sum_sq / static_cast<double>(outages.size()));
  return report;
}

}  // namespace gvins::tools
