#include "gvins/common/io/imu_error_record.h"

#include <cstdio>

#include "gvins/common/error.h"
#include "gvins/common/units.h"
#include "text_table.h"

namespace gvins {

namespace {
constexpr const char* kNames[] = {"sow",           "gyro_bias_x",   "gyro_bias_y",   "gyro_bias_z",  "accel_bias_x",
                                  "accel_bias_y",  "accel_bias_z",  "gyro_scale_x",  "gyro_scale_y", "gyro_scale_z",
                                  "accel_scale_x", "accel_scale_y", "accel_scale_z"};
// The 8-column OB_GINS layout: column 8 is the odometer scale-factor error (a ratio, written unscaled).
constexpr const char* kOdometerScaleName = "odometer_scale";
}  // namespace

ReadResult<ImuErrorRecord> readImuErrorFile(const std::string& path, const TimeReadOptions& options) {
  io_detail::checkWeekOption(path, options.week);
  ReadResult<ImuErrorRecord> out;
  io_detail::TextTableReader reader(path);
  SowUnwrapper unwrapper(options.week);
  io_detail::TimeOrderCheck order;
  std::size_t columns = 0;
  std::vector<double> v;
  while (reader.next()) {
    reader.requireColumns({7, 8, 13}, "7, 8 or 13");
    columns = reader.columns();
    v.resize(columns);
    v[0] = reader.sow();
    for (std::size_t i = 1; i < columns; ++i) v[i] = reader.number(i, columns == 8 && i == 7 ? kOdometerScaleName : kNames[i]);
    const TimeNs t = unwrapper.toTime(v[0]);
    if (!order.accept(reader, t, v, "", out.report)) continue;
    ImuErrorRecord r;
    r.t = t;
    r.bias.gyro = Eigen::Vector3d(v[1], v[2], v[3]) * kDegPerHour;
    r.bias.accel = Eigen::Vector3d(v[4], v[5], v[6]) * kMilliGal;
    if (columns == 8) r.odometer_scale = v[7];
    if (columns == 13) {
      r.gyro_scale = Eigen::Vector3d(v[7], v[8], v[9]) * kPpm;
      r.accel_scale = Eigen::Vector3d(v[10], v[11], v[12]) * kPpm;
    }
    out.records.push_back(r);
  }
  return out;
}

void writeImuErrorFile(const std::string& path, const std::vector<ImuErrorRecord>& records) {
  std::size_t with_scale = 0;
  for (const ImuErrorRecord& r : records) with_scale += (r.gyro_scale && r.accel_scale) ? 1 : 0;
  if (with_scale != 0 && with_scale != records.size()) {
    throw InputError(path, 0, "gyro_scale",
                     "scale factors present in " + std::to_string(with_scale) + " of " +
                         std::to_string(records.size()) + " records; the file needs them in all or none");
  }
  const bool scale = with_scale != 0;
  std::size_t with_odometer = 0;
  for (const ImuErrorRecord& r : records) with_odometer += r.odometer_scale ? 1 : 0;
  if (with_odometer != 0 && (with_odometer != records.size() || scale)) {
    throw InputError(path, 0, "odometer_scale",
                     "present in " + std::to_string(with_odometer) + " of " + std::to_string(records.size()) +
                         " records; the 8-column layout needs it in all and no IMU scale factors");
  }
  const ImuErrorLayout layout = scale                   ? ImuErrorLayout::kScaleFactors
                               : with_odometer != 0 ? ImuErrorLayout::kOdometerScale
                                                    : ImuErrorLayout::kBiases;
  io_detail::TextFileWriter w(path);
  w.write(imuErrorFileHeader(layout));
  for (const ImuErrorRecord& r : records) w.write(formatImuErrorLine(r, layout));
  w.close();
}

std::string imuErrorFileHeader(ImuErrorLayout layout) {
  std::string s = "# IMU errors, body FRD\n";
  switch (layout) {
    case ImuErrorLayout::kScaleFactors:
      return s + "# SOW(s) gyro_bias xyz (deg/h) accel_bias xyz (mGal) gyro_scale xyz (ppm) accel_scale xyz (ppm)\n";
    case ImuErrorLayout::kOdometerScale:
      return s + "# SOW(s) gyro_bias xyz (deg/h) accel_bias xyz (mGal) odometer_scale (ratio)\n";
    case ImuErrorLayout::kBiases:
      break;
  }
  return s + "# SOW(s) gyro_bias xyz (deg/h) accel_bias xyz (mGal)\n";
}

std::string formatImuErrorLine(const ImuErrorRecord& r, ImuErrorLayout layout) {
  const Eigen::Vector3d bg = r.bias.gyro / kDegPerHour;
  const Eigen::Vector3d ba = r.bias.accel / kMilliGal;
  char buf[512];
  int n = std::snprintf(buf, sizeof buf, "%s %.16e %.16e %.16e %.16e %.16e %.16e", io_detail::formatSow(r.t).c_str(),
                        bg.x(), bg.y(), bg.z(), ba.x(), ba.y(), ba.z());
  if (layout == ImuErrorLayout::kOdometerScale)
    n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), " %.16e", *r.odometer_scale);
  if (layout == ImuErrorLayout::kScaleFactors) {
    const Eigen::Vector3d sg = *r.gyro_scale / kPpm;
    const Eigen::Vector3d sa = *r.accel_scale / kPpm;
    std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), " %.16e %.16e %.16e %.16e %.16e %.16e", sg.x(),
                  sg.y(), sg.z(), sa.x(), sa.y(), sa.z());
  }
  return std::string(buf) + "\n";
}

}  // namespace gvins
