#include "gvins/common/io/nav_record.h"

#include <cmath>
#include <cstdio>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "text_table.h"

namespace gvins {

namespace {
constexpr const char* kNames[] = {"week", "sow", "latitude", "longitude", "height", "velocity_north",
                                  "velocity_east", "velocity_down", "roll", "pitch", "yaw"};

std::string show(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
}  // namespace

ReadResult<NavRecord> readNavFile(const std::string& path, const TimeReadOptions& options) {
  io_detail::checkWeekOption(path, options.week);
  ReadResult<NavRecord> out;
  io_detail::TextTableReader reader(path);
  SowUnwrapper unwrapper(options.week);
  io_detail::TimeOrderCheck order;
  std::vector<double> v(11);
  while (reader.next()) {
    reader.requireColumns({11}, "11");
    for (std::size_t i = 0; i < 11; ++i) v[i] = reader.number(i, kNames[i]);
    if (v[0] < 0.0 || v[0] != std::floor(v[0]) || v[0] > io_detail::kMaxGpsWeek) {
      reader.fail("week", "must be an integer in [0, " + std::to_string(io_detail::kMaxGpsWeek) + "], got " +
                              std::string(reader.field(0)));
    }
    if (v[1] < 0.0 || v[1] >= static_cast<double>(kSecondsPerWeek)) {
      reader.fail("sow", "seconds of week out of range [0, 604800), got " + std::string(reader.field(1)));
    }
    if (std::abs(v[2]) > 90.0) reader.fail(kNames[2], "must be within [-90, 90] deg, got " + show(v[2]));
    if (std::abs(v[3]) > 180.0) reader.fail(kNames[3], "must be within [-180, 180] deg, got " + show(v[3]));
    if (v[4] < -1e4 || v[4] > 1e5) reader.fail(kNames[4], "must be within [-10000, 100000] m, got " + show(v[4]));
    if (std::abs(v[8]) > 180.0) reader.fail(kNames[8], "must be within [-180, 180] deg, got " + show(v[8]));
    if (std::abs(v[9]) > 90.0) reader.fail(kNames[9], "must be within [-90, 90] deg, got " + show(v[9]));
    if (v[10] < -180.0 || v[10] > 360.0) reader.fail(kNames[10], "must be within [-180, 360] deg, got " + show(v[10]));
    const int week = static_cast<int>(v[0]);
    // Keep the unwrapper fed even for explicit weeks, so that week-0 records after them stay consistent.
    const TimeNs t_unwrapped = unwrapper.toTime(v[1]);
    const TimeNs t = week > 0 ? fromWeekSow(week, v[1]) : t_unwrapped;
    if (!order.accept(reader, t, v, "", out.report)) continue;
    NavRecord r;
    r.t = t;
    r.position = Geodetic{v[2] * kDegToRad, v[3] * kDegToRad, v[4]};
    r.v_ned = Eigen::Vector3d(v[5], v[6], v[7]);
    r.roll_pitch_yaw = Eigen::Vector3d(v[8], v[9], v[10]) * kDegToRad;
    out.records.push_back(r);
  }
  return out;
}

std::string navFileHeader() {
  return "# i2Nav nav format: IMU centre, velocity in local NED, attitude R_n_b (ZYX, yaw 0..360)\n"
         "# week SOW(s) lat(deg) lon(deg) h(m) vn ve vd (m/s) roll pitch yaw (deg)\n";
}

std::string formatNavLine(const NavRecord& r) {
  const GpsWeekSow ws = toWeekSow(r.t);
  double yaw = std::fmod(r.roll_pitch_yaw.z() * kRadToDeg, 360.0);
  if (yaw < 0.0) yaw += 360.0;
  if (yaw >= 360.0) yaw -= 360.0;
  char buf[320];
  std::snprintf(buf, sizeof buf, "%d %s %.12f %.12f %.6f %.9f %.9f %.9f %.9f %.9f %.9f\n", ws.week,
                io_detail::formatSow(r.t).c_str(), r.position.lat * kRadToDeg, r.position.lon * kRadToDeg,
                r.position.h, r.v_ned.x(), r.v_ned.y(), r.v_ned.z(), r.roll_pitch_yaw.x() * kRadToDeg,
                r.roll_pitch_yaw.y() * kRadToDeg, yaw);
  return buf;
}

void writeNavFile(const std::string& path, const std::vector<NavRecord>& records) {
  io_detail::TextFileWriter w(path);
  w.write(navFileHeader());
  for (const NavRecord& r : records) w.write(formatNavLine(r));
  w.close();
}

}  // namespace gvins
