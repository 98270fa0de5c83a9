#include "gvins/common/io/dataset_writer.h"

#include <filesystem>
#include <system_error>

#include "gvins/common/error.h"
#include "gvins/common/io/camera_file.h"
#include "gvins/common/io/gnss_file.h"
#include "gvins/common/io/imu_file.h"
#include "gvins/common/io/odometer_file.h"

namespace gvins {

namespace fs = std::filesystem;

void writeDataset(const std::string& dir, const DatasetContents& c) {
  if (c.imu.empty()) throw InputError(dir, 0, "imu", "a dataset needs at least one IMU sample");
  const fs::path root(dir);
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) throw InputError(dir, 0, "", "cannot create folder: " + ec.message());
  writeSensorsConfig((root / "sensors.yaml").string(), datasetSensors(dir, c.sensors, c.imu.front().t));
  writeImuFile((root / "imu.txt").string(), c.imu);
  if (!c.gnss.empty()) writeGnssFile((root / "gnss.pos").string(), c.gnss);
  if (!c.odometer.empty()) writeOdometerFile((root / "odometer.txt").string(), c.odometer);
  if (!c.images.empty()) {
    fs::create_directories(root / "cam0", ec);
    if (ec) throw InputError((root / "cam0").string(), 0, "", "cannot create folder: " + ec.message());
    writeCameraFile((root / "cam0.txt").string(), c.images);
  }
  if (!c.truth.empty()) writeNavFile((root / "truth.nav").string(), c.truth);
  if (!c.truth_imu_errors.empty()) writeImuErrorFile((root / "truth_imu_err.txt").string(), c.truth_imu_errors);
}

SensorsConfig datasetSensors(const std::string& dir, const SensorsConfig& sensors, TimeNs first_imu) {
  SensorsConfig out = sensors;
  const int week = toWeekSow(first_imu).week;
  if (!out.gps_week && week > 0) out.gps_week = week;
  if (out.gps_week && *out.gps_week != week) {
    // The files carry SOW only: a wrong week would shift every time on reading.
    throw InputError(dir, 0, "sensors.gps_week",
                     std::to_string(*out.gps_week) + " differs from the week of the first IMU sample, " +
                         std::to_string(week));
  }
  return out;
}

}  // namespace gvins
