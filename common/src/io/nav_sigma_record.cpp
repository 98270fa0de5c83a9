#include "gvins/common/io/nav_sigma_record.h"

#include <cstdio>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/common/units.h"
#include "text_table.h"

namespace gvins {

namespace {
constexpr const char* kNames[] = {"sow",
                                  "sigma_north",
                                  "sigma_east",
                                  "sigma_down",
                                  "sigma_vn",
                                  "sigma_ve",
                                  "sigma_vd",
                                  "sigma_roll",
                                  "sigma_pitch",
                                  "sigma_yaw",
                                  "sigma_gyro_bias_x",
                                  "sigma_gyro_bias_y",
                                  "sigma_gyro_bias_z",
                                  "sigma_accel_bias_x",
                                  "sigma_accel_bias_y",
                                  "sigma_accel_bias_z"};
constexpr std::size_t kColumns = 16;
}  // namespace

ReadResult<NavSigmaRecord> readNavSigmaFile(const std::string& path, const TimeReadOptions& options) {
  io_detail::checkWeekOption(path, options.week);
  ReadResult<NavSigmaRecord> out;
  io_detail::TextTableReader reader(path);
  SowUnwrapper unwrapper(options.week);
  io_detail::TimeOrderCheck order;
  std::vector<double> v(kColumns);
  while (reader.next()) {
    reader.requireColumns({kColumns}, "16");
    v[0] = reader.sow();
    for (std::size_t i = 1; i < kColumns; ++i) {
      v[i] = reader.number(i, kNames[i]);
      if (v[i] < 0.0)
        reader.fail(kNames[i], "a standard deviation cannot be negative, got " + std::string(reader.field(i)));
    }
    const TimeNs t = unwrapper.toTime(v[0]);
    if (!order.accept(reader, t, v, "", out.report)) continue;
    NavSigmaRecord r;
    r.t = t;
    r.position_ned = Eigen::Vector3d(v[1], v[2], v[3]);
    r.velocity_ned = Eigen::Vector3d(v[4], v[5], v[6]);
    r.roll_pitch_yaw = Eigen::Vector3d(v[7], v[8], v[9]) * kDegToRad;
    r.gyro_bias = Eigen::Vector3d(v[10], v[11], v[12]) * kDegPerHour;
    r.accel_bias = Eigen::Vector3d(v[13], v[14], v[15]) * kMilliGal;
    out.records.push_back(r);
  }
  return out;
}

std::string navSigmaFileHeader() {
  return "# gvins standard deviations (the KF-GINS NavSTD columns): NED at the point, Euler angles of R_n_b, body "
         "biases\n"
         "# SOW(s) sigma_n sigma_e sigma_d (m) sigma_vn sigma_ve sigma_vd (m/s) sigma_roll sigma_pitch sigma_yaw "
         "(deg) sigma_gyro_bias xyz (deg/h) sigma_accel_bias xyz (mGal)\n";
}

std::string formatNavSigmaLine(const NavSigmaRecord& r) {
  const Eigen::Vector3d att = r.roll_pitch_yaw * kRadToDeg;
  const Eigen::Vector3d bg = r.gyro_bias / kDegPerHour;
  const Eigen::Vector3d ba = r.accel_bias / kMilliGal;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e\n",
                io_detail::formatSow(r.t).c_str(), r.position_ned.x(), r.position_ned.y(), r.position_ned.z(),
                r.velocity_ned.x(), r.velocity_ned.y(), r.velocity_ned.z(), att.x(), att.y(), att.z(), bg.x(), bg.y(),
                bg.z(), ba.x(), ba.y(), ba.z());
  return buf;
}

void writeNavSigmaFile(const std::string& path, const std::vector<NavSigmaRecord>& records) {
  io_detail::TextFileWriter w(path);
  w.write(navSigmaFileHeader());
  for (const NavSigmaRecord& r : records) w.write(formatNavSigmaLine(r));
  w.close();
}

}  // namespace gvins
