#pragma once
/// `imu.txt` (DESIGN §4, the i2Nav IMU text format): one line per sample,
///   SOW (s), dθx dθy dθz (rad), dvx dvy dvz (m/s) [, odometer forward speed (m/s)]   — 7 or 8 columns,
/// increments over the interval ending at SOW, body FRD. Every line of a file has the same column count.
///
/// Reading policy (errors throw InputError "file:line: field: message"; warnings go to the ReadReport):
/// - error: malformed number, NaN/Inf, column count not 7/8 or changing within the file, SOW outside
///   [0, 604800), time going backwards, the same timestamp twice with different values, a file without samples;
/// - warning + skip: a line identical to the previous one (read_warning::kDuplicateLine);
/// - warning, kept: an interval > 1.5 nominal periods (read_warning::kImuGap). dt is the real interval; the
///   INS bridges the gap (never by duplicating increments).
/// dt of each sample is t_k − t_{k−1}; the first sample's dt is 1 / nominal_rate_hz.

#include <string>
#include <vector>

#include "gvins/common/io/read_result.h"
#include "gvins/common/measurements.h"

namespace gvins {

/// Options of readImuFile.
struct ImuReadOptions {
  int week = 0;                   ///< GPS week of the first sample (SOW is unwrapped from it; 0 if unknown)
  double nominal_rate_hz = 200.0; ///< IMU rate (Hz): dt of the first sample and the gap threshold
};

/// Reads an imu.txt file. Throws InputError (see the policy above).
ReadResult<ImuSample> readImuFile(const std::string& path, const ImuReadOptions& options = {});

/// Writes samples as imu.txt with a `#` header: SOW with 9 decimals, increments with 17 significant digits
/// (bit-exact round trip). 8 columns if every sample has odometer_speed, 7 if none has; a mix throws
/// InputError, as does an I/O failure. dt is not written (the reader recomputes it from the timestamps).
void writeImuFile(const std::string& path, const std::vector<ImuSample>& samples);

}  // namespace gvins
