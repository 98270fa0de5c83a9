#pragma once
/// The i2Nav navigation-result format, used for `truth.nav` and `gvins.nav` (DESIGN §4): one record per line,
///   week, SOW (s), latitude (deg), longitude (deg), ellipsoidal height (m), vN vE vD (m/s),
///   roll pitch yaw (deg)   — 11 columns.
/// Velocity is in the local NED frame of the point; attitude is R_n_b (body FRD to that NED), ZYX Euler,
/// yaw in [0, 360) as written by i2Nav tools (readers accept [-180, 360]).
/// Week 0 is the i2Nav placeholder for "unknown": such records take their week from the read option.
///
/// Reading policy (errors throw InputError "file:line: field: message"; warnings go to the ReadReport):
/// - error: malformed number, NaN/Inf, column count not 11, a week that is not an integer in [0, 10000], SOW
///   outside [0, 604800), |latitude| > 90°, |longitude| > 180°, height outside [−10 km, 100 km],
///   |roll| > 180°, |pitch| > 90°, yaw outside [−180, 360], time going backwards or jumping ahead by more than a day, the same timestamp twice with
///   different values;
/// - warning + skip: a line identical to the previous one (read_warning::kDuplicateLine).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gvins/common/earth.h"
#include "gvins/common/gps_time.h"
#include "gvins/common/io/read_result.h"

namespace gvins {

/// One navigation record (SI: rad, m, m/s).
struct NavRecord {
  TimeNs t = 0;                                            ///< GPS time
  Geodetic position;                                       ///< IMU centre: lat/lon rad, ellipsoidal height m
  Eigen::Vector3d v_ned = Eigen::Vector3d::Zero();         ///< velocity in local NED (m/s)
  Eigen::Vector3d roll_pitch_yaw = Eigen::Vector3d::Zero(); ///< attitude of R_n_b (rad), rotation.h convention
};

/// Reads a .nav file. A record with week > 0 is placed in that week; week 0 uses options.week (unwrapped
/// across rollovers). Throws InputError (see the policy above).
ReadResult<NavRecord> readNavFile(const std::string& path, const TimeReadOptions& options = {});

/// The `#` header lines of a nav file as writeNavFile writes them ('\n' endings).
std::string navFileHeader();
/// One record as writeNavFile writes it, with its '\n' (for writers that stream records as they come).
std::string formatNavLine(const NavRecord& record);

/// Writes records in the nav format with a `#` header: the week of t (0 for times in week 0, the i2Nav
/// placeholder), SOW with 9 decimals, lat/lon in deg with 12 decimals, height with 6, velocity with 9,
/// angles in deg with 9 decimals, yaw wrapped to [0, 360). I/O failure throws InputError.
void writeNavFile(const std::string& path, const std::vector<NavRecord>& records);

}  // namespace gvins
