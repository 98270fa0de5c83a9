#include "gvins/tools/report_figures.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

extern char** environ;

namespace gvins::tools {

namespace {

bool holdsScript(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_regular_file(dir / kReportScript, ec);
}

/// The last non-empty line of `path` (the script ends its log with the reason of a failure).
std::string lastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

}  // namespace

std::optional<std::string> findReportTools(const std::string& exe_path) {
  std::vector<std::filesystem::path> candidates;
  if (const char* env = std::getenv("GVINS_REPORT_TOOLS"); env && *env) candidates.emplace_back(env);
  if (!exe_path.empty())
    candidates.push_back(
        (std::filesystem::path(exe_path).parent_path() / ".." / "share" / "gvins" / "report").lexically_normal());
#ifdef GVINS_REPORT_SOURCE_DIR
  candidates.emplace_back(GVINS_REPORT_SOURCE_DIR);
#endif
  for (const std::filesystem::path& c : candidates)
    if (holdsScript(c)) return std::filesystem::weakly_canonical(c).string();
  return std::nullopt;
}

std::string reportPython() {
  if (const char* env = std::getenv("GVINS_PYTHON"); env && *env) return env;
  if (access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return "python3";
}

FiguresOutcome runReportScript(const std::string& script_name, const std::vector<std::string>& script_args,
                               const std::string& log, double timeout_s) {
  std::error_code ec;
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  const std::optional<std::string> tools = findReportTools(exe);
  if (!tools)
    return {false, std::string("figures not drawn: the report scripts (tools/report/") + kReportScript +
                       ") were not found; set GVINS_REPORT_TOOLS to that folder"};
  const std::string python = reportPython();
  const std::string script = *tools + "/" + script_name;
  if (!std::filesystem::is_regular_file(script, ec)) return {false, "figures not drawn: no script " + script};

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<std::string> args = {python, script};
  args.insert(args.end(), script_args.begin(), script_args.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0)
    return {false,
            "figures not drawn: cannot run " + python + " (" + std::strerror(err) +
                "; Debian: apt-get install python3 python3-matplotlib python3-markdown, or tools/setup_debian.sh)"};

  // Wait with a deadline: a hung interpreter must not hang the command.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  for (;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) return {false, "figures not drawn: lost the report script's process"};
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return {false, "figures not drawn: " + script + " took longer than " + std::to_string(int(timeout_s)) +
                         " s and was stopped (log: " + log + ")"};
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {true, "ran " + script};
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    return {false, "figures not drawn: " + python +
                       " not found (Debian: apt-get install python3 python3-matplotlib python3-markdown, or "
                       "tools/setup_debian.sh)"};
  const std::string why = lastLine(log);
  return {false, "figures not drawn: " + (why.empty() ? script + " failed" : why) + " (log: " + log + ")"};
}

FiguresOutcome drawReportFigures(const std::string& dir, double timeout_s) {
  FiguresOutcome out = runReportScript(kReportScript, {dir}, dir + "/figures.log", timeout_s);
  if (out.ok) out.message = "report: " + dir + "/report.html";
  return out;
}

}  // namespace gvins::tools
