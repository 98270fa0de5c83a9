#include "gvins/common/io/imu_error_record.h"

#include "gvins/common/error.h"
#include "text_table.h"

namespace gvins {

namespace {
constexpr const char* kNames[] = {"sow",           "gyro_bias_x",   "gyro_bias_y",   "gyro_bias_z",  "accel_bias_x",
                                  "accel_bias_y",  "accel_bias_z",  "gyro_scale_x",  "gyro_scale_y", "gyro_scale_z",
                                  "accel_scale_x", "accel_scale_y", "accel_scale_z"};
}  // namespace

ReadResult<ImuErrorRecord> readImuErrorFile(const std::string& path, const TimeReadOptions& options) {
  ReadResult<ImuErrorRecord> out;
  io_detail::TextTableReader reader(path);
  SowUnwrapper unwrapper(options.week);
  io_detail::TimeOrderCheck order;
  std::size_t columns = 0;
  std::vector<double> v;
  while (reader.next()) {
    reader.requireColumns({7, 13}, "7 or 13");
    if (columns == 0) columns = reader.columns();
    if (reader.columns() != columns) {
      reader.fail("columns", "expected " + std::to_string(columns) + " columns as on the first line, got " +
                                 std::to_string(reader.columns()));
    }
    v.resize(columns);
    v[0] = reader.sow();
    for (std::size_t i = 1; i < columns; ++i) v[i] = reader.number(i, kNames[i]);
    const TimeNs t = unwrapper.toTime(v[0]);
    if (!order.accept(reader, t, v, "", out.report)) continue;
    ImuErrorRecord r;
    r.t = t;
    r.bias.gyro = Eigen::Vector3d(v[1], v[2], v[3]) * kDegPerHourToRadPerSecond;
    r.bias.accel = Eigen::Vector3d(v[4], v[5], v[6]) * kMilliGalToMeterPerSecond2;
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
  io_detail::TextFileWriter w(path);
  w.write("# IMU errors, body FRD\n");
  w.write(scale ? "# SOW(s) gyro_bias xyz (deg/h) accel_bias xyz (mGal) gyro_scale xyz (ppm) accel_scale xyz (ppm)\n"
                : "# SOW(s) gyro_bias xyz (deg/h) accel_bias xyz (mGal)\n");
  for (const ImuErrorRecord& r : records) {
    const Eigen::Vector3d bg = r.bias.gyro / kDegPerHourToRadPerSecond;
    const Eigen::Vector3d ba = r.bias.accel / kMilliGalToMeterPerSecond2;
    w.printf("%s %.16e %.16e %.16e %.16e %.16e %.16e", io_detail::formatSow(r.t).c_str(), bg.x(), bg.y(), bg.z(),
             ba.x(), ba.y(), ba.z());
    if (scale) {
      const Eigen::Vector3d sg = *r.gyro_scale / kPpm;
      const Eigen::Vector3d sa = *r.accel_scale / kPpm;
      w.printf(" %.16e %.16e %.16e %.16e %.16e %.16e", sg.x(), sg.y(), sg.z(), sa.x(), sa.y(), sa.z());
    }
    w.write("\n");
  }
  w.close();
}

}  // namespace gvins
