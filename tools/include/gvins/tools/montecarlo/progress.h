#pragma once
/// Progress of a Monte Carlo study on stderr: a bar redrawn in place on a terminal (seeds done, failures, ETA),
/// one line per finished seed otherwise (logs, CI).

#include <chrono>
#include <cstdint>
#include <string>

namespace gvins::tools::montecarlo {

class StudyProgress {
 public:
  /// `total` seeds in the study, of which `done_before` had finished before this session; `terminal`: draw a bar.
  StudyProgress(std::size_t total, std::size_t done_before, bool terminal);

  /// A seed finished with `status` ("ok", "crashed", ...) after `wall_s` s; `failed`: counts as a failure.
  void finished(uint64_t seed, const std::string& status, bool failed, bool diverged, double wall_s);
  /// Redraws the bar (terminal only; at most a few times a second): `running` seeds in flight.
  void tick(std::size_t running);
  /// Ends the bar's line (terminal) before other output.
  void close();

 private:
  std::string etaText() const;
  void draw(std::size_t running);

  std::size_t total_, done_before_, done_ = 0, failed_ = 0, diverged_ = 0, running_ = 0;
  bool terminal_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace gvins::tools::montecarlo
