#pragma once
/// `odometer.txt` (DESIGN §4): one sample per line,
///   SOW (s), forward speed (m/s) [, per-wheel speeds (m/s) ...]   — 2 or more columns, the same on every line.
/// Used when the odometer is not in imu.txt column 8. A negative speed is valid (reversing).
///
/// Reading policy (errors throw InputError "file:line: field: message"; warnings go to the ReadReport):
/// - error: malformed number, NaN/Inf, fewer than 2 columns or a count changing within the file, SOW outside
///   [0, 604800), time going backwards or jumping ahead by more than a day, the same timestamp twice with different values;
/// - warning + skip: a line identical to the previous one (read_warning::kDuplicateLine).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gvins/common/io/read_result.h"
#include "gvins/common/measurements.h"

namespace gvins {

/// Reads an odometer.txt file one sample at a time (readOdometerFile is a loop over it), so that a long log
/// never sits in memory whole (doc/memory.md). Errors throw from the constructor or from next().
class OdometerFileReader {
 public:
  /// Opens `path`. Throws InputError.
  explicit OdometerFileReader(const std::string& path, const TimeReadOptions& options = {});
  ~OdometerFileReader();
  OdometerFileReader(const OdometerFileReader&) = delete;
  OdometerFileReader& operator=(const OdometerFileReader&) = delete;

  /// The next accepted sample (duplicates skipped with a warning), nullopt at the end. Throws InputError.
  std::optional<OdometerSample> next();
  /// Warnings of the samples read so far.
  const ReadReport& report() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reads an odometer.txt file. Throws InputError (see the policy above).
ReadResult<OdometerSample> readOdometerFile(const std::string& path, const TimeReadOptions& options = {});

/// Writes samples as odometer.txt with a `#` header (SOW with 9 decimals, speeds with 17 significant digits).
/// Every sample must have the same number of wheel speeds (else InputError); I/O failure throws InputError.
void writeOdometerFile(const std::string& path, const std::vector<OdometerSample>& samples);

/// The `#` header lines of odometer.txt as writeOdometerFile writes them ('\n' endings), for `wheels` wheel speeds.
std::string odometerFileHeader(std::size_t wheels);
/// One sample as writeOdometerFile writes it, with its '\n' (for writers that stream samples as they come).
std::string formatOdometerLine(const OdometerSample& sample);

}  // namespace gvins
