#pragma once
/// IMU files. The text format `imu.txt` (DESIGN §4, the i2Nav IMU text format): one line per sample,
///   SOW (s), dθx dθy dθz (rad), dvx dvy dvz (m/s) [, odometer forward speed (m/s) [, second wheel speed (m/s)]]
/// — 7, 8 or 9 columns; increments over the interval ending at SOW, body FRD. Every line of a file has the
/// same column count. The 9-column layout is OB_GINS' IMU/odometer file: OB_GINS takes column 8 as the
/// forward speed (and integrates it over the sample interval) and does not use column 9; we read both columns
/// and keep column 8 as ImuSample::odometer_speed.
/// The binary format (`imu.bin`, what the i2Nav GINS datasets and KF-GINS ship): records of 7 little-endian
/// IEEE doubles, SOW, dθ xyz, dv xyz, no header; messages name the record number (from 1) where a text file
/// has its line.
///
/// Reading policy, both formats (errors throw InputError "file:line: field: message"; warnings go to the
/// ReadReport):
/// - error: malformed number, NaN/Inf, column count not 7/8/9 or changing within the file, a truncated binary
///   record, SOW outside [0, 604800), time going backwards (also a single glitched stamp: see SowUnwrapper for
///   what counts as a week rollover), a step of more than one day, the same
///   timestamp twice with different values, a file without samples;
/// - warning + skip: a record identical to the previous one (read_warning::kDuplicateLine);
/// - warning, kept: an interval > 1.5 nominal periods (read_warning::kImuGap). dt is the real interval; the
///   INS bridges the gap (never by duplicating increments).
/// dt of each sample is t_k − t_{k−1}; the first sample's dt is 1 / nominal_rate_hz.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gvins/common/io/read_result.h"
#include "gvins/common/measurements.h"

namespace gvins {

/// Options of readImuFile.
struct ImuReadOptions {
  int week = 0;                   ///< GPS week of the first sample (SOW is unwrapped from it; 0 if unknown), [0, 10000]
  double nominal_rate_hz = 200.0; ///< IMU rate (Hz): dt of the first sample and the gap threshold
};

/// The two IMU file formats.
enum class ImuFileFormat { kText, kBinary };

/// Reads an IMU file one sample at a time, so that a log of hours never sits in memory whole (doc/memory.md).
/// The whole-file readers below are loops over it: the same policy, the same messages. Errors throw from the
/// constructor (the file cannot be opened, bad options) or from next() at the record at fault.
class ImuFileReader {
 public:
  /// Opens `path` in `format`. Throws InputError.
  ImuFileReader(const std::string& path, ImuFileFormat format, const ImuReadOptions& options = {});
  ~ImuFileReader();
  ImuFileReader(const ImuFileReader&) = delete;
  ImuFileReader& operator=(const ImuFileReader&) = delete;

  /// The next accepted sample (duplicates skipped with a warning), nullopt at the end of the file. Throws
  /// InputError naming the line (record) at fault, and at the end of a file without samples.
  std::optional<ImuSample> next();
  /// Warnings of the samples read so far.
  const ReadReport& report() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The format of an IMU file by its name: binary if it ends in ".bin", text otherwise.
ImuFileFormat imuFileFormatOf(const std::string& path);

/// Reads an IMU file: the binary format if the name ends in ".bin", the text format otherwise. Throws
/// InputError (see the policy above).
ReadResult<ImuSample> readImuFile(const std::string& path, const ImuReadOptions& options = {});
/// Reads an imu.txt text file (any name).
ReadResult<ImuSample> readImuTextFile(const std::string& path, const ImuReadOptions& options = {});
/// Reads a binary IMU file (any name).
ReadResult<ImuSample> readImuBinaryFile(const std::string& path, const ImuReadOptions& options = {});

/// Writes samples in the binary format (SOW of each sample's own week; odometer speeds are not part of it).
/// Throws InputError on an I/O failure.
void writeImuBinaryFile(const std::string& path, const std::vector<ImuSample>& samples);

/// Writes samples as imu.txt with a `#` header: SOW with 9 decimals, increments with 17 significant digits
/// (bit-exact round trip). 8 columns if every sample has odometer_speed, 7 if none has; a mix throws
/// InputError, as does an I/O failure. dt is not written (the reader recomputes it from the timestamps).
void writeImuFile(const std::string& path, const std::vector<ImuSample>& samples);

/// The `#` header lines of imu.txt as writeImuFile writes them ('\n' endings), with or without the odometer column.
std::string imuFileHeader(bool odometer_column);
/// One sample as writeImuFile writes it, with its '\n' (for writers that stream samples as they come); the
/// odometer column when `odometer_column` (the sample must then carry odometer_speed).
std::string formatImuLine(const ImuSample& sample, bool odometer_column);

}  // namespace gvins
