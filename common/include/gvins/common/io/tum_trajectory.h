#pragma once
/// TUM trajectory files (`truth.txt`, `trajectory.txt`, DESIGN §4): one pose per line,
/// `t x y z qx qy qz qw` with t in GPS seconds of week, position (m) of the body (IMU centre) in w and the
/// Hamilton quaternion of R_w_b, stored x y z w. This is the format evo reads
/// (github.com/MichaelGrupp/evo, tools/file_interface.py): its reader splits on single spaces and rejects
/// double or trailing spaces, so the writer emits exactly 8 single-space separated fields.

#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gvins/common/gps_time.h"

namespace gvins {

/// One pose of a trajectory: T_w_b at time t.
struct StampedPose {
  TimeNs t = 0;                                             ///< GPS time (ns)
  Eigen::Vector3d p = Eigen::Vector3d::Zero();              ///< p_w_b (m), body origin in w
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();    ///< R_w_b, unit Hamilton quaternion
};

/// Number formatting of the writer.
struct TumWriteFormat {
  int position_decimals = 6;    ///< decimals of x y z (m); 6 = micrometres
  int quaternion_decimals = 9;  ///< decimals of qx qy qz qw; 9 ≈ 2e-9 rad
};

/// Parses a TUM trajectory from a stream. `name` is used in error messages (the file name).
/// Accepts any white space between fields, `#` comments (whole line or trailing), blank lines, CRLF endings.
/// SOW values are turned into times with SowUnwrapper(gps_week), so a week rollover inside the file keeps
/// time increasing. Quaternions are normalized.
/// Throws InputError "name:line: field: message" on a wrong field count, an unparsable, NaN or Inf value,
/// a timestamp not strictly greater than the previous one (duplicates included), or a quaternion of norm
/// below 1e-6.
std::vector<StampedPose> parseTumTrajectory(std::istream& in, const std::string& name, int gps_week = 0);

/// Reads a TUM trajectory file (see parseTumTrajectory). Throws InputError if the file cannot be opened.
std::vector<StampedPose> readTumTrajectory(const std::string& path, int gps_week = 0);

/// One TUM line without newline: `sow x y z qx qy qz qw`, single spaces, no trailing space. The time is
/// written as the SOW of its own GPS week with 9 decimals, exactly (from the integer nanoseconds).
std::string formatTumLine(const StampedPose& pose, const TumWriteFormat& format = {});

/// Writes poses to a stream, one formatTumLine per line ('\n' endings), after an optional `# ...` header
/// line (`header` without the '#'; empty for none).
void writeTumTrajectory(std::ostream& out, const std::vector<StampedPose>& poses, const std::string& header = "",
                        const TumWriteFormat& format = {});

/// Writes poses to a file (see the stream overload). Throws InputError if the file cannot be written.
void writeTumTrajectory(const std::string& path, const std::vector<StampedPose>& poses,
                        const std::string& header = "", const TumWriteFormat& format = {});

}  // namespace gvins
