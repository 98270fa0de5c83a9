#pragma once
/// Absolute trajectory errors of associated (paired, same length) and, where stated, aligned poses.

#include <vector>

#include "gvins/common/gps_time.h"
#include "gvins/common/io/tum_trajectory.h"
#include "gvins/tools/error_statistics.h"

namespace gvins::tools {

/// The error of one associated pose, as the per-pose vectors below hold it (they are made of these): translation
/// ‖p_truth − p_est‖ (m), rotation angle (deg), ZYX Euler angles of R_truth⁻¹ R_est (deg, each in (−180, 180]),
/// horizontal sqrt(dx² + dy²) and vertical |dz| of w (m). For scorers that see the poses one at a time (gins_run_scorer.h).
double translationError(const StampedPose& truth, const StampedPose& est);
double rotationErrorDeg(const StampedPose& truth, const StampedPose& est);
Eigen::Vector3d attitudeAxisError(const StampedPose& truth, const StampedPose& est);
double horizontalError(const StampedPose& truth, const StampedPose& est);
double verticalError(const StampedPose& truth, const StampedPose& est);

/// Per-pose translation errors ‖p_truth − p_est‖ (m): evo APE trans_part, rpg e_trans.
std::vector<double> translationErrors(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est);

/// Per-pose rotation errors (deg): the angle of R_truth⁻¹ R_est (evo APE angle_deg, rpg e_rot), computed
/// as 2·atan2(‖vec‖, |w|) of the error quaternion, accurate near 0 and π.
std::vector<double> rotationErrorsDeg(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est);

/// Attitude error per axis (deg): ZYX Euler angles (roll, pitch, yaw) of the error rotation
/// R_err = R_truth⁻¹ R_est, i.e. R_est = R_truth Exp(δθ) (the project's right perturbation); for small
/// errors roll ≈ δθx, pitch ≈ δθy, yaw ≈ δθz in the body frame. Each in (−180, 180].
struct AttitudeAxisErrors {
  std::vector<double> roll_deg, pitch_deg, yaw_deg;  ///< signed per-pose errors
  ErrorStatistics roll, pitch, yaw;                  ///< statistics of the signed errors (rmse = RMS)
};
AttitudeAxisErrors attitudeAxisErrors(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est);

/// Horizontal (x, y of w: north, east) and vertical (z: down) position errors, used by the GNSS/INS
/// accuracy targets; pass unaligned poses for "no alignment" figures.
struct PositionComponentErrors {
  std::vector<double> horizontal_m;      ///< sqrt(dx² + dy²) per pose (m)
  std::vector<double> vertical_m;        ///< |dz| per pose (m)
  ErrorStatistics horizontal, vertical;  ///< statistics (rmse = horizontal / vertical RMS)
};
PositionComponentErrors positionComponentErrors(const std::vector<StampedPose>& truth,
                                                const std::vector<StampedPose>& est);

/// A GNSS outage: [start, start + duration] (both ends included).
struct OutageInterval {
  TimeNs start = 0;     ///< GPS time (ns)
  TimeNs duration = 0;  ///< ns, > 0
};

/// Drift during one outage (OB_GINS / KF-GINS style outage test).
struct OutageDrift {
  OutageInterval interval;
  std::size_t n = 0;                ///< associated poses inside the interval
  double max_horizontal_m = 0.0;    ///< largest horizontal error inside the interval (m)
  TimeNs t_max = 0;                 ///< time of that largest error
  double final_horizontal_m = 0.0;  ///< horizontal error at the last pose inside the interval (m)
};

/// Outage report: one entry per interval and the RMS of the per-outage maxima.
struct OutageReport {
  std::vector<OutageDrift> outages;
  double rms_max_horizontal_m = 0.0;  ///< sqrt(mean(max_horizontal_m²)) over the outages (m)
};

/// Evaluates the horizontal error of associated poses (normally unaligned) inside each outage. Throws
/// InputError if an interval has a non-positive duration or contains no associated pose.
OutageReport outageDrift(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est,
                         const std::vector<OutageInterval>& outages);

}  // namespace gvins::tools
