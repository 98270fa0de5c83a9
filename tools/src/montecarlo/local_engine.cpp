#include "gvins/tools/montecarlo/local_engine.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <optional>
#include <thread>

#include "gvins/common/error.h"
#include "gvins/tools/montecarlo/progress.h"
#include "gvins/tools/montecarlo/seed_result.h"

namespace gvins::tools::montecarlo {

namespace {

volatile sig_atomic_t g_stop_signal = 0;

void onStopSignal(int sig) { g_stop_signal = sig; }

/// Installs the stop handlers for its lifetime and restores the previous ones.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = onStopSignal;
    sigemptyset(&sa.sa_mask);
    for (size_t i = 0; i < kCount; ++i) sigaction(kSignals[i], &sa, &old_[i]);
  }
  ~StopSignals() {
    for (size_t i = 0; i < kCount; ++i) sigaction(kSignals[i], &old_[i], nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  static constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
  static constexpr size_t kCount = 3;
  struct sigaction old_[kCount] {};
};

struct Child {
  pid_t pid = -1;
  uint64_t seed = 0;
  std::chrono::steady_clock::time_point start;
  bool timed_out = false;
};

/// fork + exec of the worker; its stdout and stderr go to the seed's log (truncated: a rerun starts it afresh).
pid_t spawnWorker(const std::string& dir, uint64_t seed, const LocalEngineOptions& o) {
  const std::string log = seedLogPath(dir, seed);
  const std::string seed_text = std::to_string(seed);
  const std::string threads = std::to_string(o.threads_per_job);
  const pid_t parent = getpid();
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw InputError(dir, 0, "", std::string("cannot start a worker process: ") + std::strerror(errno));
  if (pid > 0) return pid;
  // Child. The parent is single-threaded, so the calls below are safe between fork and exec.
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the engine, even when it is killed with SIGKILL
  if (getppid() != parent) _exit(127);
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (fd < 0 || null_fd < 0 || dup2(fd, 1) < 0 || dup2(fd, 2) < 0 || dup2(null_fd, 0) < 0) _exit(127);
  setenv("LP_NUM_THREADS", threads.c_str(), 1);
  const char* argv[] = {"gvins", "montecarlo", "--worker", dir.c_str(), "--seed", seed_text.c_str(), nullptr};
  execv(o.program.c_str(), const_cast<char* const*>(argv));
  std::fprintf(stderr, "gvins montecarlo: cannot run %s: %s\n", o.program.c_str(), std::strerror(errno));
  _exit(127);
}

void appendToLog(const std::string& dir, uint64_t seed, const std::string& line) {
  std::ofstream log(seedLogPath(dir, seed), std::ios::app);
  log << "gvins montecarlo: " << line << "\n";
}

std::string describeExit(int status) {
  char buf[128];
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    std::snprintf(buf, sizeof buf, "worker killed by signal %d (%s)%s", sig, strsignal(sig),
                  WCOREDUMP(status) ? ", core dumped" : "");
  } else {
    std::snprintf(buf, sizeof buf, "worker exited with code %d without writing a result", WEXITSTATUS(status));
  }
  return buf;
}

}  // namespace

LocalEngineOutcome runLocalEngine(const std::string& dir, const std::vector<uint64_t>& seeds,
                                  const LocalEngineOptions& o) {
  const StopSignals stop_signals;
  LocalEngineOutcome out;
  StudyProgress progress(o.total_seeds, o.done_before, o.terminal);
  std::deque<uint64_t> queue(seeds.begin(), seeds.end());
  std::vector<Child> running;
  const auto timeout = std::chrono::duration<double>(o.timeout_s);

  // A child has ended: record what it left (its result, or a crash / timeout record written here).
  auto finish = [&](const Child& c, int status) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count();
    std::optional<SeedResult> r;
    try {
      r = readSeedResult(dir, c.seed, NeesReading::kSkip);  // its status; the series are the aggregation's
    } catch (const InputError& e) {
      appendToLog(dir, c.seed, std::string("unreadable result: ") + e.what());
    }
    if (!r) {
      SeedResult rec;
      rec.seed = c.seed;
      rec.wall_s = wall;
      if (c.timed_out) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "no result after the time limit of %g s: killed", o.timeout_s);
        rec.status = SeedStatus::kTimeout;
        rec.reason = buf;
      } else {
        rec.status = SeedStatus::kCrashed;
        rec.reason = describeExit(status);
      }
      appendToLog(dir, c.seed, rec.reason);
      writeSeedResult(dir, rec);
      r = rec;
    }
    ++out.finished;
    if (isFailure(r->status)) ++out.failed;
    progress.finished(c.seed, toString(r->status), isFailure(r->status), r->status == SeedStatus::kDiverged, r->wall_s);
  };

  while (!queue.empty() || !running.empty()) {
    if (g_stop_signal) break;
    while (static_cast<int>(running.size()) < o.jobs && !queue.empty() && !g_stop_signal) {
      Child c;
      c.seed = queue.front();
      c.start = std::chrono::steady_clock::now();
      c.pid = spawnWorker(dir, c.seed, o);
      queue.pop_front();
      running.push_back(c);
    }
    for (size_t i = 0; i < running.size();) {
      int status = 0;
      const pid_t r = waitpid(running[i].pid, &status, WNOHANG);
      if (r != running[i].pid) {
        ++i;
        continue;
      }
      const Child c = running[i];
      running.erase(running.begin() + static_cast<long>(i));
      // A worker stopped by the terminal's Ctrl-C belongs to the interruption, not to the seed's record.
      if (WIFSIGNALED(status) && WTERMSIG(status) == SIGINT && !c.timed_out) {
        if (!g_stop_signal) g_stop_signal = SIGINT;
        continue;
      }
      finish(c, status);
    }
    for (Child& c : running) {
      if (!c.timed_out && std::chrono::steady_clock::now() - c.start > timeout) {
        kill(c.pid, SIGKILL);
        c.timed_out = true;  // reaped (and recorded) on a following pass
      }
    }
    progress.tick(running.size());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (g_stop_signal) {
    // Kill what is still running and leave those seeds without a result; finished ones stay as they are.
    for (const Child& c : running) kill(c.pid, SIGKILL);
    for (const Child& c : running) {
      int status = 0;
      waitpid(c.pid, &status, 0);
    }
    out.interrupted = true;
    out.signal = g_stop_signal;
  }
  progress.close();
  return out;
}

}  // namespace gvins::tools::montecarlo
