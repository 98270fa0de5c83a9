#pragma once
/// What a dataset reader tells its caller besides the data: counted warnings for records that were skipped
/// (or kept but noteworthy), with the first few messages. Hard errors are not here: they throw InputError.

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace gvins {

/// Warning kinds used by the readers (keys of ReadReport::counts).
namespace read_warning {
/// A data line identical (same parsed values) to the previous one: skipped. Any file.
inline constexpr std::string_view kDuplicateLine = "duplicate_line";
/// A GNSS epoch with a position σ of exactly 0 (receivers emit it for "unknown"): epoch skipped.
inline constexpr std::string_view kGnssSigmaZero = "gnss_sigma_zero";
/// A 13-column GNSS epoch with a velocity σ of exactly 0: velocity dropped, position kept.
inline constexpr std::string_view kGnssVelocitySigmaZero = "gnss_velocity_sigma_zero";
/// An IMU interval longer than 1.5 nominal periods: sample kept (its dt is the real interval); the INS
/// bridges the gap.
inline constexpr std::string_view kImuGap = "imu_gap";
}  // namespace read_warning

/// Counted warnings of one read (one file or one dataset folder).
struct ReadReport {
  /// At most this many messages are kept; counts keep counting.
  static constexpr std::size_t kMaxMessages = 10;

  /// Number of warnings per kind (read_warning::k...).
  std::map<std::string, std::size_t, std::less<>> counts;
  /// The first kMaxMessages messages, each "file:line: field: text".
  std::vector<std::string> messages;

  /// Records one warning of `kind`.
  void warn(std::string_view kind, const std::string& message);
  /// Warnings of one kind (0 if none).
  std::size_t count(std::string_view kind) const;
  /// All warnings of all kinds.
  std::size_t total() const;
  /// Adds the counts and (up to the limit) the messages of another report.
  void merge(const ReadReport& other);
};

}  // namespace gvins
