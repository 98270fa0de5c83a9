#include "gvins/tools/montecarlo/slurm_client.h"

#include "gvins/tools/montecarlo/slurm_scripts.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "gvins/common/error.h"
#include "gvins/simulator/random_stream.h"

namespace gvins::tools::montecarlo {

namespace fs = std::filesystem;

namespace {

/// What a command printed and how it ended.
struct CommandResult {
  int code = -1;  ///< exit code; -1: could not run, killed, or past the time limit
  std::string out, err;
};

/// Runs `program args...` with stdin from /dev/null, collects stdout and stderr, kills it after `timeout_s`.
CommandResult runCommand(const std::string& program, const std::vector<std::string>& args, double timeout_s = 60.0) {
  CommandResult r;
  int out_pipe[2], err_pipe[2];
  if (pipe2(out_pipe, O_CLOEXEC) != 0) return r;
  if (pipe2(err_pipe, O_CLOEXEC) != 0) {
    close(out_pipe[0]);
    close(out_pipe[1]);
    return r;
  }
  std::vector<const char*> argv = {program.c_str()};
  for (const std::string& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (null_fd < 0 || dup2(null_fd, 0) < 0 || dup2(out_pipe[1], 1) < 0 || dup2(err_pipe[1], 2) < 0) _exit(127);
    execv(program.c_str(), const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  close(out_pipe[1]);
  close(err_pipe[1]);
  if (pid < 0) {
    close(out_pipe[0]);
    close(err_pipe[0]);
    r.err = std::string("cannot start a process: ") + std::strerror(errno);
    return r;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&r.out, &r.err};
  int open_fds = 2;
  bool timed_out = false;
  while (open_fds > 0) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    if (poll(fds, 2, static_cast<int>(left.count())) < 0 && errno != EINTR) break;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[4096];
      const ssize_t n = read(fds[i].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[i]->append(buf, static_cast<size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      }
    }
  }
  for (pollfd& f : fds) {
    if (f.fd >= 0) close(f.fd);
  }
  if (timed_out) kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) {
    r.err += "\n(killed after " + std::to_string(static_cast<int>(timeout_s)) + " s without an answer)";
  } else if (WIFEXITED(status)) {
    r.code = WEXITSTATUS(status);
  }
  return r;
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

/// "CANCELLED by 0" -> "CANCELLED".
std::string firstWord(const std::string& s) {
  const std::string t = trim(s);
  return t.substr(0, t.find(' '));
}

/// The value of KEY=value in a `scontrol -o` line ("" when absent).
std::string field(const std::string& line, const std::string& key) {
  const std::string k = key + "=";
  size_t p = 0;
  while ((p = line.find(k, p)) != std::string::npos) {
    if (p == 0 || line[p - 1] == ' ') {
      const size_t b = p + k.size();
      return line.substr(b, line.find(' ', b) - b);
    }
    p += k.size();
  }
  return "";
}

}  // namespace

bool isEndedState(const std::string& state) {
  for (const char* running : {"PENDING", "RUNNING", "CONFIGURING", "COMPLETING", "SUSPENDED", "REQUEUED", "REQUEUE_FED",
                              "REQUEUE_HOLD", "RESIZING", "STOPPED", "SIGNALING", "STAGE_OUT"}) {
    if (state == running) return false;
  }
  return !state.empty();
}

std::map<uint64_t, SlurmJobState> parseScontrolTasks(const std::string& text, const std::string& array_job) {
  std::map<uint64_t, SlurmJobState> states;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    if (field(line, "ArrayJobId") != array_job) continue;
    const SlurmJobState st{field(line, "JobState"), field(line, "ExitCode"), "scontrol"};
    for (uint64_t i : parseArraySpec(field(line, "ArrayTaskId"))) states[i] = st;
  }
  return states;
}

std::map<uint64_t, SlurmJobState> parseSacctTasks(const std::string& text, const std::string& array_job) {
  std::map<uint64_t, SlurmJobState> states;
  std::stringstream ss(text);
  std::string line;
  const std::string prefix = array_job + "_";
  while (std::getline(ss, line)) {
    std::stringstream ls(line);
    std::string id, state, exit_code;
    if (!std::getline(ls, id, '|') || !std::getline(ls, state, '|')) continue;
    std::getline(ls, exit_code, '|');
    if (id.compare(0, prefix.size(), prefix) != 0) continue;
    const SlurmJobState st{firstWord(state), trim(exit_code), "sacct"};
    for (uint64_t i : parseArraySpec(id.substr(prefix.size()))) states[i] = st;
  }
  return states;
}

SlurmClient::SlurmClient(const std::string& bin_dir) : bin_dir_(bin_dir) {
  if (bin_dir_.empty()) {
    const char* env = std::getenv("GVINS_SLURM_BIN");
    if (env) bin_dir_ = env;
  }
}

std::string SlurmClient::find(const std::string& command) const {
  std::error_code ec;
  auto runnable = [&](const fs::path& p) { return fs::is_regular_file(p, ec) && access(p.c_str(), X_OK) == 0; };
  if (!bin_dir_.empty()) {
    const fs::path p = fs::path(bin_dir_) / command;
    return runnable(p) ? p.string() : "";
  }
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string folder;
  while (std::getline(ss, folder, ':')) {
    if (folder.empty()) continue;
    const fs::path p = fs::path(folder) / command;
    if (runnable(p)) return p.string();
  }
  return "";
}

std::string SlurmClient::searchedWhere() const {
  return bin_dir_.empty() ? "on PATH (or give --slurm-bin DIR / GVINS_SLURM_BIN)" : "in " + bin_dir_;
}

std::string SlurmClient::submit(const std::string& script) const {
  const std::string sbatch = find("sbatch");
  if (sbatch.empty()) {
    throw InputError(script, 0, "", "sbatch not found " + searchedWhere() + ": is this a Slurm login node?");
  }
  const CommandResult r = runCommand(sbatch, {"--parsable", script}, 120.0);
  if (r.code != 0) {
    throw InputError(script, 0, "", "sbatch refused the script: " + trim(r.err.empty() ? r.out : r.err));
  }
  // --parsable prints "jobid" or "jobid;cluster".
  const std::string id = trim(r.out).substr(0, trim(r.out).find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw InputError(script, 0, "", "sbatch printed no job id: '" + trim(r.out) + "'");
  }
  return id;
}

std::optional<std::vector<std::string>> SlurmClient::unfinished(const std::vector<std::string>& job_ids) const {
  const std::string squeue = find("squeue");
  if (squeue.empty()) return std::nullopt;
  std::vector<std::string> left;  // in the order asked
  // One job at a time: a job Slurm has forgotten (MinJobAge after its end) makes `squeue -j` fail with "Invalid job
  // id", and must not hide another that is still queued.
  for (const std::string& job : job_ids) {
    // %F: the array job id of a task (the job id otherwise); without -t, squeue lists only jobs not ended.
    const CommandResult r = runCommand(squeue, {"-h", "-o", "%F %i %T", "-j", job});
    if (r.code != 0) {
      if (r.err.find("Invalid job id") != std::string::npos) continue;  // forgotten: it has ended
      return std::nullopt;
    }
    std::stringstream ss(r.out);
    std::string array_id, id, state;
    while (ss >> array_id >> id >> state) {
      if (!isEndedState(state) && (array_id == job || id == job)) {
        left.push_back(job);
        break;
      }
    }
  }
  return left;
}

std::optional<SlurmJobState> SlurmClient::jobState(const std::string& job_id) const {
  if (const std::string sacct = find("sacct"); !sacct.empty()) {
    const CommandResult r = runCommand(sacct, {"-n", "-P", "-X", "-j", job_id, "--format=JobID,State,ExitCode"});
    std::stringstream ss(r.out);
    std::string line;
    while (r.code == 0 && std::getline(ss, line)) {
      std::stringstream ls(line);
      std::string id, state, exit_code;
      std::getline(ls, id, '|');
      std::getline(ls, state, '|');
      std::getline(ls, exit_code, '|');
      if (id == job_id) return SlurmJobState{firstWord(state), trim(exit_code), "sacct"};
    }
  }
  if (const std::string scontrol = find("scontrol"); !scontrol.empty()) {
    const CommandResult r = runCommand(scontrol, {"show", "job", "-o", job_id});
    if (r.code == 0 && field(r.out, "JobId") == job_id) {
      return SlurmJobState{field(r.out, "JobState"), field(r.out, "ExitCode"), "scontrol"};
    }
  }
  return std::nullopt;
}

std::map<uint64_t, SlurmJobState> SlurmClient::taskStates(const std::string& array_job) const {
  if (const std::string sacct = find("sacct"); !sacct.empty()) {
    // Without accounting storage sacct says so and exits non-zero: then scontrol.
    const CommandResult r = runCommand(sacct, {"-n", "-P", "-X", "-j", array_job, "--format=JobID,State,ExitCode"});
    if (r.code == 0) {
      std::map<uint64_t, SlurmJobState> s = parseSacctTasks(r.out, array_job);
      if (!s.empty()) return s;
    }
  }
  if (const std::string scontrol = find("scontrol"); !scontrol.empty()) {
    const CommandResult r = runCommand(scontrol, {"show", "job", "-o", array_job});
    if (r.code == 0) return parseScontrolTasks(r.out, array_job);
  }
  return {};
}

void SlurmClient::cancel(const std::string& job_id) const {
  if (const std::string scancel = find("scancel"); !scancel.empty()) runCommand(scancel, {job_id});
}

}  // namespace gvins::tools::montecarlo
