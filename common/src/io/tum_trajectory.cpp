#include "gvins/common/io/tum_trajectory.h"

#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <ostream>

#include "gvins/common/error.h"

namespace gvins {

namespace {

constexpr int kTumFields = 8;
const char* const kFieldNames[kTumFields] = {"t", "x", "y", "z", "qx", "qy", "qz", "qw"};
// Below this norm a quaternion carries no usable rotation (a zeroed or corrupted row).
constexpr double kMinQuaternionNorm = 1e-6;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Splits a line (comment already removed) into white-space separated tokens.
std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && !isSpace(line[j])) ++j;
    fields.push_back(line.substr(i, j - i));
    i = j;
  }
  return fields;
}

double parseField(const std::string& token, const std::string& name, int line, const char* field) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0') throw InputError(name, line, field, "not a number: '" + token + "'");
  if (!std::isfinite(value)) throw InputError(name, line, field, "value is not finite: '" + token + "'");
  if (errno == ERANGE && std::fabs(value) > 1.0) throw InputError(name, line, field, "out of range: '" + token + "'");
  return value;
}

}  // namespace

std::vector<StampedPose> parseTumTrajectory(std::istream& in, const std::string& name, int gps_week) {
  std::vector<StampedPose> poses;
  SowUnwrapper unwrap(gps_week);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const std::vector<std::string> fields = splitFields(line);
    if (fields.empty()) continue;
    if (static_cast<int>(fields.size()) != kTumFields) {
      throw InputError(name, line_number, "",
                       "expected 8 fields (t x y z qx qy qz qw), found " + std::to_string(fields.size()));
    }
    double v[kTumFields];
    for (int k = 0; k < kTumFields; ++k) v[k] = parseField(fields[k], name, line_number, kFieldNames[k]);
    StampedPose pose;
    pose.t = unwrap.toTime(v[0]);
    if (!poses.empty() && pose.t <= poses.back().t) {
      throw InputError(name, line_number, "t",
                       pose.t == poses.back().t ? "duplicate timestamp " + fields[0]
                                                : "timestamp " + fields[0] + " is before the previous one");
    }
    pose.p = Eigen::Vector3d(v[1], v[2], v[3]);
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);  // Eigen's constructor takes w first
    const double norm = q.norm();
    if (!(norm >= kMinQuaternionNorm)) {
      throw InputError(name, line_number, "qx qy qz qw", "quaternion has (near) zero norm");
    }
    pose.q = q.normalized();
    poses.push_back(pose);
  }
  if (in.bad()) throw InputError(name, line_number, "", "read error");
  return poses;
}

std::vector<StampedPose> readTumTrajectory(const std::string& path, int gps_week) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open trajectory file");
  return parseTumTrajectory(in, path, gps_week);
}

std::string formatTumLine(const StampedPose& pose, const TumWriteFormat& format) {
  // The SOW is printed from the integer nanoseconds so that it is exact (what %.9f of the exact value gives).
  const TimeNs week_ns = static_cast<TimeNs>(toWeekSow(pose.t).week) * kNsPerWeek;
  const int64_t in_week = pose.t - week_ns;
  char buffer[320];
  const int pd = format.position_decimals;
  const int qd = format.quaternion_decimals;
  const int n = std::snprintf(buffer, sizeof(buffer),
                              "%" PRId64 ".%09" PRId64 " %.*f %.*f %.*f %.*f %.*f %.*f %.*f",
                              in_week / kNsPerSecond, in_week % kNsPerSecond, pd, pose.p.x(), pd, pose.p.y(), pd,
                              pose.p.z(), qd, pose.q.x(), qd, pose.q.y(), qd, pose.q.z(), qd, pose.q.w());
  GVINS_ASSERT(n > 0 && n < static_cast<int>(sizeof(buffer)), "TUM line does not fit the buffer");
  return std::string(buffer, static_cast<std::size_t>(n));
}

void writeTumTrajectory(std::ostream& out, const std::vector<StampedPose>& poses, const std::string& header,
                        const TumWriteFormat& format) {
  if (!header.empty()) out << "# " << header << '\n';
  for (const StampedPose& pose : poses) out << formatTumLine(pose, format) << '\n';
}

void writeTumTrajectory(const std::string& path, const std::vector<StampedPose>& poses, const std::string& header,
                        const TumWriteFormat& format) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, "", "cannot open trajectory file for writing");
  writeTumTrajectory(out, poses, header, format);
  out.flush();
  if (!out) throw InputError(path, 0, "", "write failed");
}

}  // namespace gvins
