#pragma once
/// The local engine of `gvins montecarlo`: each seed in a child process of its own (fork + exec of this program
/// as `gvins montecarlo --worker DIR --seed S`), at most `jobs` at a time, so that a crash or a hang of one seed
/// is isolated and recorded. The children's stdout/stderr go to the seed's log; a child past the time limit is
/// killed. Ctrl-C (SIGINT), SIGTERM and SIGHUP kill the children and return with the finished results kept.

#include <cstdint>
#include <string>
#include <vector>

namespace gvins::tools::montecarlo {

struct LocalEngineOptions {
  std::string program = "/proc/self/exe";  ///< the gvins program the workers run
  int jobs = 1;                            ///< child processes at a time (>= 1)
  int threads_per_job = 1;                 ///< LP_NUM_THREADS of each child (llvmpipe rendering threads)
  double timeout_s = 600.0;                ///< per seed; then SIGKILL and status timeout
  bool terminal = false;                   ///< progress bar (else one line per seed)
  std::size_t total_seeds = 0;             ///< seeds in the study (for the progress)
  std::size_t done_before = 0;             ///< of which had finished before (resume)
};

struct LocalEngineOutcome {
  std::size_t finished = 0;  ///< seeds finished in this session (any status)
  std::size_t failed = 0;    ///< of which failed (no estimate, error, crash, timeout)
  bool interrupted = false;  ///< stopped by a signal before every seed finished
  int signal = 0;            ///< the signal that stopped it
};

/// Runs `seeds` of the study in `dir` (study.json written). Every seed that finishes has its result file when
/// this returns: written by the worker, or by the engine for a crash or a timeout (with a line in the log).
/// Seeds still running at an interruption are killed and left without a result (a resume runs them again).
LocalEngineOutcome runLocalEngine(const std::string& dir, const std::vector<uint64_t>& seeds,
                                  const LocalEngineOptions& options);

}  // namespace gvins::tools::montecarlo
