#pragma once
/// `gnss.pos` (DESIGN §4, the i2Nav GNSS position format): one epoch per line,
///   SOW (s), latitude (deg), longitude (deg), ellipsoidal height (m), σN σE σD (m)           — 7 columns,
///   ... the same, then velocity N E D (m/s) and its σ N E D (m/s)                          — 13 columns.
/// Every line of a file has the same column count. The format has no fix-state column: epochs read are
/// GnssFixState::kFixed, and the writer cannot store another state (it writes the position and σ as given).
///
/// Reading policy (errors throw InputError "file:line: field: message"; warnings go to the ReadReport):
/// - error: malformed number, NaN/Inf, column count not 7/13 or changing within the file, SOW outside
///   [0, 604800), |latitude| > 90°, |longitude| > 180°, height outside [−10 km, 100 km], a negative σ,
///   time going backwards or jumping ahead by more than a day, the same timestamp twice with different values;
/// - warning + skip: a position σ of exactly 0 (receivers write 0 for "unknown"; read_warning::kGnssSigmaZero),
///   a line identical to the previous one (read_warning::kDuplicateLine);
/// - warning, velocity dropped: a velocity σ of exactly 0 (read_warning::kGnssVelocitySigmaZero).
/// σ that are merely large are kept: rejecting them is the estimator's decision (its own threshold).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gvins/common/io/read_result.h"
#include "gvins/common/measurements.h"

namespace gvins {

/// Reads a gnss.pos file one epoch at a time (readGnssFile is a loop over it: one parser, the same epochs and
/// warnings), so that a long log never sits in memory whole (doc/memory.md); lat/lon in rad. Errors throw from
/// the constructor or from next().
class GnssFileReader {
 public:
  /// Opens `path`. Throws InputError.
  explicit GnssFileReader(const std::string& path, const TimeReadOptions& options = {});
  ~GnssFileReader();
  GnssFileReader(const GnssFileReader&) = delete;
  GnssFileReader& operator=(const GnssFileReader&) = delete;

  /// The next accepted epoch (duplicates and σ = 0 epochs skipped with a warning), nullopt at the end. Throws
  /// InputError.
  std::optional<GnssFix> next();
  /// Warnings of the lines read so far.
  const ReadReport& report() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reads a gnss.pos file; lat/lon are returned in rad. Throws InputError (see the policy above).
ReadResult<GnssFix> readGnssFile(const std::string& path, const TimeReadOptions& options = {});

/// Writes fixes as gnss.pos with a `#` header: SOW with 9 decimals, lat/lon in deg with 12 decimals
/// (< 0.2 µm), height with 6 decimals, σ and velocity with 17 significant digits. 13 columns if every fix has
/// velocity_ned and velocity_std_ned, 7 if none has; a mix throws InputError, as does an I/O failure.
void writeGnssFile(const std::string& path, const std::vector<GnssFix>& fixes);

/// The `#` header lines of gnss.pos as writeGnssFile writes them ('\n' endings), with or without velocity columns.
std::string gnssFileHeader(bool velocity_columns);
/// One fix as writeGnssFile writes it, with its '\n' (for writers that stream fixes as they come); the velocity
/// columns when `velocity_columns` (the fix must then carry velocity_ned and velocity_std_ned).
std::string formatGnssLine(const GnssFix& fix, bool velocity_columns);

/// A position as gnss.pos stores it: what readGnssFile returns for `p` written by writeGnssFile (lat/lon rounded
/// to 12 decimals of a degree, height to 1 µm). A simulator reports its fixes at this resolution, like a
/// receiver's log, so that its data in memory and in the written dataset are the same numbers.
Geodetic gnssPositionAsStored(const Geodetic& p);

}  // namespace gvins
