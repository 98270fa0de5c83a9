#pragma once
/// The estimator's standard deviations beside its nav output, `gvins.std` (doc/dataset_io.md): one record per
/// line,
///   SOW (s), σN σE σD (m), σvN σvE σvD (m/s), σroll σpitch σyaw (deg), σ gyro bias xyz (deg/h),
///   σ accel bias xyz (mGal)   — 16 columns,
/// the first 16 columns of KF-GINS' NavSTD.txt (position and velocity in the local NED of the point, attitude
/// as the ZYX Euler angles of gvins.nav, biases in body FRD as imu_err.txt). KF-GINS goes on with the scale
/// factors, which our state does not hold.
///
/// Reading policy (errors throw InputError "file:line: field: message"; warnings go to the ReadReport):
/// - error: malformed number, NaN/Inf, a column count other than 16, SOW outside [0, 604800), a negative σ,
///   time going backwards or jumping ahead by more than a day, the same timestamp twice with different values;
/// - warning + skip: a line identical to the previous one (read_warning::kDuplicateLine).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gvins/common/gps_time.h"
#include "gvins/common/io/read_result.h"

namespace gvins {

/// Standard deviations of one estimate (SI: m, m/s, rad, rad/s, m/s²).
struct NavSigmaRecord {
  TimeNs t = 0;
  Eigen::Vector3d position_ned = Eigen::Vector3d::Zero();    ///< σ north, east, down (m)
  Eigen::Vector3d velocity_ned = Eigen::Vector3d::Zero();    ///< σ vN vE vD (m/s)
  Eigen::Vector3d roll_pitch_yaw = Eigen::Vector3d::Zero();  ///< σ of the Euler angles of R_n_b (rad)
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();       ///< σ of the gyro bias, body (rad/s)
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();      ///< σ of the accel bias, body (m/s²)
};

/// Reads a gvins.std file (deg, deg/h, mGal converted to SI). Throws InputError (see the policy above).
ReadResult<NavSigmaRecord> readNavSigmaFile(const std::string& path, const TimeReadOptions& options = {});

/// The `#` header lines of the file ('\n' endings).
std::string navSigmaFileHeader();
/// One record with its '\n': SOW with 9 decimals, values with 17 significant digits (exact round trip).
std::string formatNavSigmaLine(const NavSigmaRecord& record);
/// Writes records with the header. I/O failure throws InputError.
void writeNavSigmaFile(const std::string& path, const std::vector<NavSigmaRecord>& records);

}  // namespace gvins
