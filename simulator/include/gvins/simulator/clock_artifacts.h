#pragma once
/// Real-log clock and logging artefacts of one sensor's record stream: where the sensor really sampled, what its
/// log stamps say, and which records the log holds (doc/scenario_schema.md, `sensors.imu.clock`). Written for any
/// sampled sensor; the IMU uses it today (Simulator), the odometer and GNSS can use it the same way.
///
/// Model. Sample k of a sensor with nominal period P ends at the true time (s since the scenario start)
///     τ_k = offset + k·P/(1 + drift)
/// (a constant phase of the sampling from the GNSS second grid, and an oscillator running fast by `drift`), and an
/// integrating sensor integrated over the true interval (τ_{k-1}, τ_k]. Its stamp is the sensor clock's count,
/// synchronized at the start, plus timetagging jitter:
///     stamp_k = start + offset + k·P + j_k,   j_k ~ N(0, jitter²) clipped at ±4 jitter,
/// so with drift and jitter 0 the stamps are the true (off-grid) instants, with drift the stamp error grows as
/// drift·τ, and jitter moves a stamp without changing the interval the sample integrated. The log then misses
/// dropped samples (independently, with probability `drop_rate`) and every sample whose τ_k lies in a lost block,
/// and holds some records twice (probability `duplicate_rate`: the same line written again). Every sample draws the
/// same three numbers from its stream (jitter, drop, duplicate) in a fixed order, so one artefact's setting never
/// moves another's draws.

#include <cstdint>
#include <string_view>
#include <vector>

#include "gvins/common/gps_time.h"
#include "gvins/simulator/random_stream.h"

namespace gvins::sim {

/// A window of true time, s since the scenario start.
struct ClockWindow {
  double start = 0.0;   ///< s
  double length = 0.0;  ///< s
};

/// Artefact settings of one sensor's log (SI). Everything 0 / empty = a clean log (the default).
struct ClockArtifacts {
  double offset = 0.0;                   ///< s, phase of the sampling instants from the GNSS grid, |offset| < period
  double jitter_std = 0.0;               ///< s, σ of the Gaussian stamp error (clipped at ±4σ; σ <= period/10)
  double drift = 0.0;                    ///< unitless (1e-6 = 1 ppm), > 0: the sensor clock runs fast
  double drop_rate = 0.0;                ///< probability that a sample's record is missing, [0, 0.5]
  std::vector<ClockWindow> lost_blocks;  ///< samples with τ_k inside a window are missing
  double duplicate_rate = 0.0;           ///< probability that a record is written twice, [0, 0.5]

  /// True when any artefact is on.
  bool active() const;
};

/// One sample the sensor took (whether or not its record reaches the log).
struct ClockSample {
  long index = 0;        ///< k
  double t_begin = 0.0;  ///< s since start, true start of the integrated interval (τ_{k-1})
  double t_end = 0.0;    ///< s since start, true instant (τ_k)
  TimeNs true_time = 0;  ///< τ_k as GPS time (start + τ_k, to the nanosecond)
  TimeNs stamp = 0;      ///< what the log says
  int copies = 1;        ///< records in the log: 0 (dropped or lost), 1, or 2 (duplicated)
  bool lost = false;     ///< inside a lost block (copies 0)
};

/// What the artefacts did to one log (manifest.yaml).
struct ClockLogCounts {
  size_t taken = 0;       ///< samples the sensor took
  size_t dropped = 0;     ///< single samples missing (drop_rate)
  size_t lost = 0;        ///< samples missing inside lost blocks
  size_t duplicated = 0;  ///< records written twice
  size_t records = 0;     ///< records in the log
};
ClockLogCounts countLog(const std::vector<ClockSample>& schedule);

/// clockSchedule one sample at a time (the streamed simulation, Simulator's streamed mode): the same samples, draws
/// and counts in the same order, without holding the schedule.
class ClockScheduler {
 public:
  ClockScheduler(const ClockArtifacts& artifacts, double period, TimeNs start, double duration, uint64_t sensor_seed,
                 std::string_view purpose);
  /// Samples the schedule holds (taken, whether or not logged).
  size_t size() const { return k_last_ >= k_first_ ? static_cast<size_t>(k_last_ - k_first_ + 1) : 0; }
  /// The next sample; false after the last.
  bool next(ClockSample* s);
  /// What the artefacts did to the samples given so far (countLog of them).
  const ClockLogCounts& counts() const { return counts_; }

 private:
  double tau(long k) const { return a_.offset + static_cast<double>(k) * true_period_; }
  ClockArtifacts a_;
  double true_period_;
  TimeNs start_, step_, offset_ns_;
  long k_first_ = 1, k_last_ = 0, k_ = 0;
  RandomStream rng_;
  ClockLogCounts counts_;
};

/// The sampling schedule of one sensor over [0, duration] (every interval inside it), with stamps and copies.
/// `purpose` names the random stream (e.g. "imu.clock"), seeded from the sensor seed.
std::vector<ClockSample> clockSchedule(const ClockArtifacts& artifacts, double period, TimeNs start, double duration,
                                       uint64_t sensor_seed, std::string_view purpose);

/// The records a log holds, in order: each taken sample `copies` times (the duplicate right after its original).
/// `records[i]` belongs to `schedule[i]` and already carries its stamp; `source_index` (optional) receives the
/// schedule index of every output record.
template <typename Record>
std::vector<Record> loggedRecords(const std::vector<ClockSample>& schedule, const std::vector<Record>& records,
                                  std::vector<size_t>* source_index = nullptr) {
  std::vector<Record> out;
  out.reserve(records.size());
  for (size_t i = 0; i < schedule.size() && i < records.size(); ++i) {
    for (int c = 0; c < schedule[i].copies; ++c) {
      out.push_back(records[i]);
      if (source_index) source_index->push_back(i);
    }
  }
  return out;
}

}  // namespace gvins::sim
