#pragma once
/// Writing a dataset folder (DESIGN §4) from vectors of measurements — what `gvins simulate` writes and
/// DatasetReader reads back.

#include <string>
#include <vector>

#include "gvins/common/io/camera_file.h"
#include "gvins/common/io/imu_error_record.h"
#include "gvins/common/io/nav_record.h"
#include "gvins/common/io/sensors_config.h"
#include "gvins/common/measurements.h"

namespace gvins {

/// Everything one dataset folder holds, except the TUM truth.txt (written with the TUM writer) and the
/// manifest (written by the simulator). Empty vectors mean "file not written".
struct DatasetContents {
  SensorsConfig sensors;                  ///< sensors.yaml (always written)
  std::vector<ImuSample> imu;             ///< imu.txt (required: at least one sample)
  std::vector<GnssFix> gnss;              ///< gnss.pos
  std::vector<OdometerSample> odometer;   ///< odometer.txt
  std::vector<ImageFrame> images;         ///< cam0.txt (file names only; see writeDataset)
  std::vector<NavRecord> truth;           ///< truth.nav
  std::vector<ImuErrorRecord> truth_imu_errors;  ///< truth_imu_err.txt
};

/// Writes the folder `dir` (created if needed, with cam0/ when there are images). Existing files of the same
/// names are overwritten. Pixels are not written: cam0.txt lists each frame's file name (the last component
/// of ImageFrame::path, or imageFileName(t) if empty) and the caller writes the PNGs into `dir`/cam0/ under
/// those names. If contents.sensors.gps_week is absent it is set from the first IMU sample's week when that
/// is > 0, so that the reader can restore absolute times; a gps_week that differs from that week throws
/// InputError, as do an empty IMU vector, inconsistent optional columns and I/O failure.
void writeDataset(const std::string& dir, const DatasetContents& contents);

/// The sensors.yaml of a dataset in `dir` whose first IMU sample is stamped `first_imu`, as writeDataset writes it:
/// gps_week set from that sample's week when absent and > 0; a gps_week that differs from it throws InputError
/// (the files carry SOW only: a wrong week would shift every time on reading). For writers that stream the files.
SensorsConfig datasetSensors(const std::string& dir, const SensorsConfig& sensors, TimeNs first_imu);

}  // namespace gvins
