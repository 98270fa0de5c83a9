#pragma once
// Deterministic trajectories for the eval tests and for the shipped example files tests/data/eval/
// (truth.txt, estimate.txt). Regenerate the files with
//   GVINS_WRITE_EVAL_DATA=1 build/release/tests/gvins_tools_tests --gtest_filter='EvalShippedData.*'
// No random numbers: the route and the errors are closed-form, so the files do not depend on an RNG.

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gvins/common/gps_time.h"
#include "gvins/common/io/tum_trajectory.h"
#include "gvins/common/rotation.h"

namespace gvins::testdata {

inline constexpr double kEvalStartSow = 357000.0;  // arbitrary start SOW (week 0)
inline constexpr int kEvalPoses = 300;             // 1 Hz, 300 s

// Yaw rate (rad/s) of the example route: static 10 s, then straight and turning sections.
inline double exampleYawRate(double t) {
  if (t < 40.0) return 0.0;
  if (t < 70.0) return 0.05 * std::sin(kPi * (t - 40.0) / 30.0);             // left bend, ~54°
  if (t < 120.0) return 0.0;
  if (t < 160.0) return -0.06 * std::sin(kPi * (t - 120.0) / 40.0);          // right bend, ~-88°
  if (t < 220.0) return 0.02 * std::sin(2.0 * kPi * (t - 160.0) / 60.0);     // S-curve
  return 0.04;                                                              // steady turn
}
// Speed (m/s): static for 10 s, ramps to 5 m/s over 10 s.
inline double exampleSpeed(double t) {
  if (t < 10.0) return 0.0;
  if (t < 20.0) return 5.0 * 0.5 * (1.0 - std::cos(kPi * (t - 10.0) / 10.0));
  return 5.0;
}

// Truth at 1 Hz: NED positions from integrating speed and yaw with 1 ms steps (midpoint), gentle
// pitch/roll and height wobble.
inline std::vector<StampedPose> makeExampleTruth() {
  std::vector<StampedPose> out;
  double yaw = 0.3;
  Eigen::Vector2d pn(0.0, 0.0);
  const int sub = 1000;
  const double h = 1.0 / sub;
  for (int k = 0; k < kEvalPoses; ++k) {
    const double t = static_cast<double>(k);
    if (k > 0) {
      for (int s = 0; s < sub; ++s) {
        const double tm = t - 1.0 + (s + 0.5) * h;
        const double yaw_mid = yaw + 0.5 * h * exampleYawRate(tm);
        pn += h * exampleSpeed(tm) * Eigen::Vector2d(std::cos(yaw_mid), std::sin(yaw_mid));
        yaw += h * exampleYawRate(tm);
      }
    }
    StampedPose p;
    p.t = fromWeekSow(0, kEvalStartSow + t);
    p.p = Eigen::Vector3d(pn.x(), pn.y(), -0.5 * std::sin(0.02 * t) * (t > 10.0 ? 1.0 : 0.0));
    const Eigen::Vector3d rpy(0.01 * std::sin(0.3 * t), 0.02 * std::sin(0.11 * t), yaw);
    p.q = quaternionFromEuler(rpy);
    out.push_back(p);
  }
  return out;
}

// Estimate: stamps 3 ms late, a 15 s hole (t in [150, 165)), slowly growing position and heading drift in
// w, then a global SE(3) offset (1.5° tilt, 1° yaw, translation) so that se3 alignment has work to do.
inline std::vector<StampedPose> makeExampleEstimate(const std::vector<StampedPose>& truth) {
  std::vector<StampedPose> out;
  const Eigen::Matrix3d R_off =
      (Eigen::AngleAxisd(1.0 * kDegToRad, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(1.5 * kDegToRad, Eigen::Vector3d(1.0, 1.0, 0.0).normalized()))
          .toRotationMatrix();
  const Eigen::Vector3d t_off(4.0, -2.5, 0.8);
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const double t = static_cast<double>(k);
    if (t >= 150.0 && t < 165.0) continue;
    StampedPose e = truth[k];
    e.t += 3'000'000;
    const Eigen::Vector3d drift(0.004 * t + 0.3 * std::sin(0.05 * t), 0.002 * t - 0.2 * std::cos(0.07 * t) + 0.2,
                                0.05 * std::sin(0.03 * t));
    const Eigen::Quaterniond dq = quatExp(Eigen::Vector3d(0.002 * std::sin(0.1 * t), 0.001 * std::cos(0.13 * t),
                                                          0.0005 * t * kDegToRad));
    e.p = R_off * (truth[k].p + drift) + t_off;
    e.q = (Eigen::Quaterniond(R_off) * truth[k].q * dq).normalized();
    out.push_back(e);
  }
  return out;
}

}  // namespace gvins::testdata
