#include "gvins/common/io/imu_file.h"

#include <cmath>

#include "gvins/common/error.h"
#include "text_table.h"

namespace gvins {

using io_detail::TextTableReader;

ReadResult<ImuSample> readImuFile(const std::string& path, const ImuReadOptions& options) {
  if (!(options.nominal_rate_hz > 0.0) || !std::isfinite(options.nominal_rate_hz)) {
    throw InputError(path, 0, "nominal_rate_hz", "must be > 0, got " + std::to_string(options.nominal_rate_hz));
  }
  static constexpr const char* kNames[] = {"sow",    "dtheta_x", "dtheta_y", "dtheta_z",
                                           "dvel_x", "dvel_y",   "dvel_z",   "odometer_speed"};
  const double nominal_dt = 1.0 / options.nominal_rate_hz;
  ReadResult<ImuSample> out;
  TextTableReader reader(path);
  SowUnwrapper unwrapper(options.week);
  io_detail::TimeOrderCheck order;
  std::size_t columns = 0;
  std::vector<double> v(8);
  while (reader.next()) {
    reader.requireColumns({7, 8}, "7 or 8");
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

    ImuSample s;
    s.t = t;
    s.dtheta = Eigen::Vector3d(v[1], v[2], v[3]);
    s.dvel = Eigen::Vector3d(v[4], v[5], v[6]);
    if (columns == 8) s.odometer_speed = v[7];
    if (out.records.empty()) {
      s.dt = nominal_dt;
    } else {
      s.dt = nsToSeconds(t - out.records.back().t);
      if (s.dt > 1.5 * nominal_dt) {
        out.report.warn(read_warning::kImuGap,
                        reader.location("sow", "gap of " + std::to_string(s.dt) + " s (nominal " +
                                                   std::to_string(nominal_dt) + " s), sample kept"));
      }
    }
    out.records.push_back(s);
  }
  if (out.records.empty()) throw InputError(path, 0, "", "no IMU samples");
  return out;
}

void writeImuFile(const std::string& path, const std::vector<ImuSample>& samples) {
  std::size_t with_odo = 0;
  for (const ImuSample& s : samples) with_odo += s.odometer_speed.has_value() ? 1 : 0;
  if (with_odo != 0 && with_odo != samples.size()) {
    throw InputError(path, 0, "odometer_speed",
                     "present in " + std::to_string(with_odo) + " of " + std::to_string(samples.size()) +
                         " samples; imu.txt needs it in all or none");
  }
  const bool odo = with_odo != 0;
  io_detail::TextFileWriter w(path);
  w.write("# imu.txt: increments over the interval ending at SOW, body FRD\n");
  w.write(odo ? "# SOW(s) dtheta_x dtheta_y dtheta_z (rad) dvel_x dvel_y dvel_z (m/s) odometer_speed (m/s)\n"
              : "# SOW(s) dtheta_x dtheta_y dtheta_z (rad) dvel_x dvel_y dvel_z (m/s)\n");
  for (const ImuSample& s : samples) {
    w.printf("%s %.16e %.16e %.16e %.16e %.16e %.16e", io_detail::formatSow(s.t).c_str(), s.dtheta.x(),
             s.dtheta.y(), s.dtheta.z(), s.dvel.x(), s.dvel.y(), s.dvel.z());
    if (odo) w.printf(" %.16e", *s.odometer_speed);
    w.write("\n");
  }
  w.close();
}

}  // namespace gvins
