#include "gvins/simulator/clock_artifacts.h"

#include <algorithm>
#include <cmath>

namespace gvins::sim {

bool ClockArtifacts::active() const {
  return offset != 0.0 || jitter_std > 0.0 || drift != 0.0 || drop_rate > 0.0 || !lost_blocks.empty() ||
         duplicate_rate > 0.0;
}

ClockScheduler::ClockScheduler(const ClockArtifacts& a, double period, TimeNs start, double duration,
                               uint64_t sensor_seed, std::string_view purpose)
    : a_(a),
      // τ_k = offset + k·P/(1 + drift). With offset 0 and drift 0 this is k·P exactly (the clean grid, bit for bit as
      // k * period), so a clean log keeps its old increments and stamps.
      true_period_(period / (1.0 + a.drift)),
      start_(start),
      step_(static_cast<TimeNs>(std::llround(kNsPerSecond * period))),
      offset_ns_(static_cast<TimeNs>(std::llround(kNsPerSecond * a.offset))),
      rng_(sensor_seed, purpose) {
  while (tau(k_first_ - 1) < 0.0) ++k_first_;  // the first interval starts at or after the scenario start
  k_last_ = static_cast<long>(std::floor((duration - a.offset) * (1.0 + a.drift) / period + 1e-9));
  k_ = k_first_;
}

bool ClockScheduler::next(ClockSample* out) {
  if (k_ > k_last_) return false;
  const long k = k_++;
  // Three draws per sample, always, in this order.
  const double n_jitter = rng_.normal();
  const double u_drop = rng_.uniform();
  const double u_dup = rng_.uniform();
  ClockSample s;
  s.index = k;
  s.t_begin = tau(k - 1);
  s.t_end = tau(k);
  // Integer nanoseconds on the clean grid (exactly start + k·step there), the rounded τ_k with drift.
  s.true_time = start_ + offset_ns_ +
                (a_.drift == 0.0 ? k * step_
                                 : static_cast<TimeNs>(std::llround(static_cast<double>(k * step_) / (1.0 + a_.drift))));
  const double jitter = a_.jitter_std * std::clamp(n_jitter, -4.0, 4.0);
  s.stamp = start_ + offset_ns_ + k * step_ + static_cast<TimeNs>(std::llround(kNsPerSecond * jitter));
  s.copies = u_dup < a_.duplicate_rate ? 2 : 1;
  if (u_drop < a_.drop_rate) s.copies = 0;
  for (const ClockWindow& w : a_.lost_blocks) {
    if (s.t_end >= w.start && s.t_end < w.start + w.length) {
      s.copies = 0;
      s.lost = true;
    }
  }
  ++counts_.taken;
  counts_.records += static_cast<size_t>(s.copies);
  if (s.lost) {
    ++counts_.lost;
  } else if (s.copies == 0) {
    ++counts_.dropped;
  } else if (s.copies == 2) {
    ++counts_.duplicated;
  }
  *out = s;
  return true;
}

std::vector<ClockSample> clockSchedule(const ClockArtifacts& a, double period, TimeNs start, double duration,
                                       uint64_t sensor_seed, std::string_view purpose) {
  ClockScheduler scheduler(a, period, start, duration, sensor_seed, purpose);
  std::vector<ClockSample> out;
  out.reserve(scheduler.size());
  ClockSample s;
  while (scheduler.next(&s)) out.push_back(s);
  return out;
}

ClockLogCounts countLog(const std::vector<ClockSample>& schedule) {
  ClockLogCounts c;
  c.taken = schedule.size();
  for (const ClockSample& s : schedule) {
    c.records += static_cast<size_t>(s.copies);
    if (s.lost) {
      ++c.lost;
    } else if (s.copies == 0) {
      ++c.dropped;
    } else if (s.copies == 2) {
      ++c.duplicated;
    }
  }
  return c;
}

}  // namespace gvins::sim
