#pragma once
/// IMU error files, `imu_err.txt` (estimator output) and `truth_imu_err.txt` (simulator truth), DESIGN §4:
///   SOW (s), gyro bias xyz (deg/h), accel bias xyz (mGal) [, gyro scale factor xyz, accel scale factor xyz
///   (ppm)]   — 7 or 13 columns (the KF-GINS layout), the same on every line. Body FRD.
/// Also read: the 8-column OB_GINS layout, SOW, gyro bias xyz (deg/h), accel bias xyz (mGal), odometer
/// scale-factor error (a ratio, as OB_GINS writes its state).
///
/// Reading policy (errors throw InputError "file:line: field: message"; warnings go to the ReadReport):
/// - error: malformed number, NaN/Inf, column count not 7/8/13 or changing within the file, SOW outside
///   [0, 604800), time going backwards or jumping ahead by more than a day, the same timestamp twice with different values;
/// - warning + skip: a line identical to the previous one (read_warning::kDuplicateLine).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gvins/common/gps_time.h"
#include "gvins/common/io/read_result.h"
#include "gvins/common/nav_state.h"

namespace gvins {

/// IMU errors at one time (SI).
struct ImuErrorRecord {
  TimeNs t = 0;
  ImuBias bias;                              ///< gyro rad/s, accel m/s^2
  std::optional<Eigen::Vector3d> gyro_scale;   ///< scale-factor error (ratio, 1e-6 = 1 ppm)
  std::optional<Eigen::Vector3d> accel_scale;  ///< scale-factor error (ratio)
  std::optional<double> odometer_scale;        ///< odometer scale-factor error (ratio), OB_GINS layout
};

/// Reads an IMU error file (deg/h, mGal, ppm converted to SI). Throws InputError (see the policy above).
ReadResult<ImuErrorRecord> readImuErrorFile(const std::string& path, const TimeReadOptions& options = {});

/// The column layouts of an IMU error file (see above).
enum class ImuErrorLayout {
  kBiases,         ///< 7 columns: SOW, gyro bias, accel bias
  kOdometerScale,  ///< 8 columns: plus the odometer scale-factor error (OB_GINS)
  kScaleFactors,   ///< 13 columns: plus the gyro and accel scale factors (KF-GINS)
};
/// The `#` header lines of a file of `layout`, as writeImuErrorFile writes them.
std::string imuErrorFileHeader(ImuErrorLayout layout);
/// One record in `layout`, with its '\n', as writeImuErrorFile writes it (the fields of `layout` must be set).
std::string formatImuErrorLine(const ImuErrorRecord& record, ImuErrorLayout layout);

/// Writes records with a `#` header: SOW with 9 decimals, values with 17 significant digits in deg/h, mGal,
/// ppm. 13 columns if every record has both scale factors, 8 if every record has odometer_scale (and none
/// has IMU scale factors), 7 if none has either; a mix throws InputError, as does an I/O failure.
void writeImuErrorFile(const std::string& path, const std::vector<ImuErrorRecord>& records);

}  // namespace gvins
