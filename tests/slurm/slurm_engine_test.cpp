// `gvins montecarlo --engine slurm` against a real Slurm, not a mock: each test starts a single-node Slurm of its own
// on this machine (tools/slurm_local.sh: its own munge key and socket, its own free ports, everything in a scratch
// folder), submits studies of ci_gins through the real `gvins` program, and stops it again. Skipped, with the
// reason, only where that Slurm cannot start (not root, slurm-wlm or munge not installed).
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "../common/scratch_dir.h"
#include "gvins/tools/montecarlo/seed_result.h"
#include "../common/file_contents.h"

namespace gvins {
namespace {

namespace fs = std::filesystem;
namespace mc = tools::montecarlo;

const std::string kScenario = std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml";
const std::string kSlurmLocal = std::string(GVINS_SOURCE_DIR) + "/tools/slurm_local.sh";

/// Runs `program args...` with stdout and stderr into `log` and `env` ("NAME=value" or empty) added; returns the
/// exit code (-signal when killed).
int run(const std::string& program, const std::vector<std::string>& args, const std::string& log,
        const std::string& env = "") {
  const pid_t pid = fork();
  if (pid == 0) {
    if (!env.empty()) putenv(const_cast<char*>(env.c_str()));
    std::vector<const char*> argv = {program.c_str()};
    for (const std::string& a : args) argv.push_back(a.c_str());
    argv.push_back(nullptr);
    if (!freopen(log.c_str(), "w", stdout) || dup2(fileno(stdout), 2) < 0) _exit(126);
    execv(program.c_str(), const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

std::vector<std::string> montecarlo(const std::vector<std::string>& args) {
  std::vector<std::string> v = {"montecarlo"};
  v.insert(v.end(), args.begin(), args.end());
  return v;
}

ino_t inodeOf(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 ? st.st_ino : 0;
}

/// The last submission's array job id (DIR/slurm/submissions.tsv: number, array job, aggregation job, ...).
std::string lastArrayJob(const std::string& dir) {
  std::stringstream ss(test::fileBytes(dir + "/slurm/submissions.tsv"));
  std::string line, last;
  while (std::getline(ss, line)) {
    if (!line.empty() && line[0] != '#') last = line;
  }
  std::stringstream ls(last);
  std::string number, array_job;
  std::getline(ls, number, '\t');
  std::getline(ls, array_job, '\t');
  return array_job;
}

class SlurmEngine : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::freshScratchDir("slurm_engine");
    slurm_dir_ = root_ + "/local_slurm";
    const std::string log = root_ + "/slurm_local_start.log";
    const int code = run("/bin/bash", {kSlurmLocal, "start", slurm_dir_}, log);
    // 3: this machine cannot run it (not root, packages missing). Anything else that is not 0 is a failure.
    if (code == 3) GTEST_SKIP() << "no local Slurm here: " << test::fileBytes(log);
    started_ = true;  // whatever started is stopped in TearDown
    ASSERT_EQ(code, 0) << "tools/slurm_local.sh start failed:\n" << test::fileBytes(log);
    setenv("SLURM_CONF", (slurm_dir_ + "/slurm.conf").c_str(), 1);  // for the gvins processes this test starts
  }
  void TearDown() override {
    if (!started_ || !fs::exists(slurm_dir_ + "/slurm.conf")) return;
    const std::string log = root_ + "/slurm_local_stop.log";
    EXPECT_EQ(run("/bin/bash", {kSlurmLocal, "stop", slurm_dir_}, log), 0) << test::fileBytes(log);
  }
  std::string study(const std::string& name) const { return root_ + "/" + name; }

  std::string root_, slurm_dir_;
  bool started_ = false;
};

TEST_F(SlurmEngine, FourSeedStudyEqualsTheLocalEngineBitForBitAndResubmitsOnlyMissingSeeds) {
  const std::vector<std::string> common = {kScenario, "--runs", "4", "--no-plots"};
  const std::string local = study("local");
  std::vector<std::string> args = common;
  args.insert(args.end(), {"--jobs", "2", "--out", local});
  ASSERT_EQ(run(GVINS_PROGRAM, montecarlo(args), local + ".log"), 0) << test::fileBytes(local + ".log");
  const std::string summary_local = test::fileBytes(local + "/summary.json");
  ASSERT_NE(summary_local.find("\"ok\": 4"), std::string::npos) << summary_local;

  const std::string dir = study("slurm");
  std::vector<std::string> submit = common;
  submit.insert(submit.end(), {"--engine", "slurm", "--wait", "--wait-timeout", "300", "--out", dir});
  ASSERT_EQ(run(GVINS_PROGRAM, montecarlo(submit), dir + ".log"), 0) << test::fileBytes(dir + ".log");
  const std::string out = test::fileBytes(dir + ".log");
  const std::string array_job = lastArrayJob(dir);
  ASSERT_FALSE(array_job.empty());
  EXPECT_NE(out.find("submitted: array job " + array_job + " (tasks 0-3), aggregation job "), std::string::npos) << out;
  // Bit for bit the local engine's reports, and every seed's files where the local engine puts them.
  EXPECT_EQ(test::fileBytes(dir + "/summary.json"), summary_local);
  EXPECT_EQ(test::fileBytes(dir + "/summary.md"), test::fileBytes(local + "/summary.md"));
  EXPECT_EQ(test::fileBytes(dir + "/metrics.csv"), test::fileBytes(local + "/metrics.csv"));
  for (uint64_t s = 1; s <= 4; ++s) {
    EXPECT_TRUE(fs::exists(mc::seedLogPath(dir, s))) << s;
    EXPECT_TRUE(fs::exists(dir + "/slurm/logs/task_" + array_job + "_" + std::to_string(s - 1) + ".log")) << s;
  }
  const std::string status = test::fileBytes(dir + "/slurm/status.md");
  EXPECT_NE(status.find("## Tasks that did not complete\n\nNone holds a seed that is missing or not ok.\n\n"),
            std::string::npos)
      << status;
  EXPECT_EQ(status.find("more did not complete"), std::string::npos) << status;
  EXPECT_NE(status.find("| 1 | " + array_job + " | 0-3 | 1 | "), std::string::npos) << status;
  EXPECT_NE(status.find(" | COMPLETED 0:0 |"), std::string::npos) << status;  // the aggregation job
  // The aggregation by hand gives the same summary.
  ASSERT_EQ(run(GVINS_PROGRAM, montecarlo({"--aggregate", dir, "--no-plots"}), dir + ".aggregate.log"), 0)
      << test::fileBytes(dir + ".aggregate.log");
  EXPECT_EQ(test::fileBytes(dir + "/summary.json"), summary_local);

  // Two seeds lost: the resubmission (2 seeds per task now) names only the task that holds them, and the seeds
  // that are done keep their files.
  for (uint64_t s : {3, 4}) fs::remove(mc::seedResultPath(dir, s));
  const ino_t inode1 = inodeOf(mc::seedResultPath(dir, 1)), inode2 = inodeOf(mc::seedResultPath(dir, 2));
  std::vector<std::string> resubmit = submit;
  resubmit.insert(resubmit.end(), {"--array-chunk", "2"});
  ASSERT_EQ(run(GVINS_PROGRAM, montecarlo(resubmit), dir + ".resubmit.log"), 0) << test::fileBytes(dir + ".resubmit.log");
  EXPECT_NE(test::fileBytes(dir + ".resubmit.log").find("2 to run, 2 finished before"), std::string::npos)
      << test::fileBytes(dir + ".resubmit.log");
  const std::string script2 = test::fileBytes(dir + "/slurm/array_2.sbatch");
  EXPECT_NE(script2.find("#SBATCH --array=1\n"), std::string::npos) << script2;
  EXPECT_NE(script2.find("--array-chunk 2 "), std::string::npos) << script2;
  EXPECT_EQ(inodeOf(mc::seedResultPath(dir, 1)), inode1);
  EXPECT_EQ(inodeOf(mc::seedResultPath(dir, 2)), inode2);
  EXPECT_EQ(test::fileBytes(dir + "/summary.json"), summary_local);

  // Nothing missing: nothing submitted.
  ASSERT_EQ(run(GVINS_PROGRAM, montecarlo(submit), dir + ".again.log"), 0) << test::fileBytes(dir + ".again.log");
  EXPECT_NE(test::fileBytes(dir + ".again.log").find("every seed has a result: nothing to submit"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/slurm/array_3.sbatch"));
  EXPECT_EQ(test::fileBytes(dir + "/summary.json"), summary_local);
}

TEST_F(SlurmEngine, CancelledTasksAndCrashedSeedsAreListedWithTheirSlurmStateAndLogs) {
  const std::string dir = study("faults");
  const std::vector<std::string> submit = {kScenario, "--runs",         "4",   "--no-plots", "--engine", "slurm",
                                           "--wait",  "--wait-timeout", "300", "--out",      dir};
  // Seed 3 hangs (the worker's test hook, passed to the tasks in sbatch's environment); its task is cancelled.
  const std::string log1 = dir + ".1.log";
  int code1 = -100;
  std::thread submitter(
      [&] { code1 = run(GVINS_PROGRAM, montecarlo(submit), log1, "GVINS_MONTECARLO_TEST_FAULT=hang:3"); });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  const auto seed3Hangs = [&] {
    const std::string log = mc::seedLogPath(dir, 3);  // written once the task has started
    return fs::exists(log) && test::fileBytes(log).find("seed 3 hangs") != std::string::npos;
  };
  while (!seed3Hangs() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const std::string array_job = lastArrayJob(dir);
  ASSERT_FALSE(array_job.empty());
  EXPECT_EQ(run("/usr/bin/scancel", {array_job + "_2"}, dir + ".scancel.log"), 0) << test::fileBytes(dir + ".scancel.log");
  submitter.join();
  EXPECT_EQ(code1, 1) << test::fileBytes(log1);  // the study is incomplete
  const std::string status1 = test::fileBytes(dir + "/slurm/status.md");
  const std::string task_log = "slurm/logs/task_" + array_job + "_2.log";
  EXPECT_NE(status1.find("| " + array_job + "_2 | 3 | CANCELLED | "), std::string::npos) << status1;
  EXPECT_NE(status1.find("| 3 | missing | " + array_job + "_2 | CANCELLED "), std::string::npos) << status1;
  EXPECT_NE(status1.find("| seeds/seed_3.log | " + task_log + " |"), std::string::npos) << status1;
  EXPECT_NE(test::fileBytes(log1).find(array_job + "_2 | 3 | CANCELLED"), std::string::npos) << test::fileBytes(log1);
  EXPECT_NE(test::fileBytes(dir + "/" + task_log).find("stopped by signal 15"), std::string::npos);
  EXPECT_NE(test::fileBytes(dir + "/summary.json").find("\"missing_seeds\": [3]"), std::string::npos);

  // Resubmitted, seed 3 aborts: recorded as crashed (by the task's local engine, as in a local study), listed with
  // its log; its task completed.
  ASSERT_EQ(run(GVINS_PROGRAM, montecarlo(submit), dir + ".2.log", "GVINS_MONTECARLO_TEST_FAULT=abort:3"), 1)
      << test::fileBytes(dir + ".2.log");
  EXPECT_NE(test::fileBytes(dir + "/slurm/array_2.sbatch").find("#SBATCH --array=2\n"), std::string::npos);
  EXPECT_EQ(mc::readSeedResults(dir).at(3).status, mc::SeedStatus::kCrashed);
  const std::string array_job2 = lastArrayJob(dir);
  const std::string status2 = test::fileBytes(dir + "/slurm/status.md");
  EXPECT_NE(status2.find("| 3 | crashed | " + array_job2 + "_2 | COMPLETED 0:0 | seeds/seed_3.log | "),
            std::string::npos)
      << status2;
  EXPECT_NE(test::fileBytes(mc::seedLogPath(dir, 3)).find("worker killed by signal 6"), std::string::npos);

  // --retry-failed reruns it; now every seed is ok.
  std::vector<std::string> retry = submit;
  retry.push_back("--retry-failed");
  ASSERT_EQ(run(GVINS_PROGRAM, montecarlo(retry), dir + ".3.log"), 0) << test::fileBytes(dir + ".3.log");
  EXPECT_NE(test::fileBytes(dir + "/slurm/array_3.sbatch").find("#SBATCH --array=2\n"), std::string::npos);
  EXPECT_NE(test::fileBytes(dir + "/summary.json").find("\"ok\": 4"), std::string::npos);
  // The cancelled task of the first submission is history now: its seed has been run since.
  const std::string status3 = test::fileBytes(dir + "/slurm/status.md");
  EXPECT_NE(status3.find("None holds a seed that is missing or not ok.\n1 more did not complete, but their seeds have "
                         "all been run since"),
            std::string::npos)
      << status3;
  EXPECT_NE(status3.find("## Seeds not ok or missing\n\nNone.\n"), std::string::npos) << status3;
}

TEST_F(SlurmEngine, WaitingTimesOutAndResubmittingWhileTheJobsAreQueuedIsRefused) {
  const std::string dir = study("queued");
  // Held jobs stay queued until released: --wait gives up at its timeout, and a second submission must not run the
  // same seeds.
  const std::vector<std::string> submit = {kScenario, "--runs",       "2",      "--no-plots", "--engine",
                                           "slurm",   "--sbatch-arg", "--hold", "--out",      dir};
  std::vector<std::string> wait = submit;
  wait.insert(wait.end(), {"--wait", "--wait-timeout", "2"});
  ASSERT_EQ(run(GVINS_PROGRAM, montecarlo(wait), dir + ".1.log"), 3) << test::fileBytes(dir + ".1.log");
  EXPECT_NE(test::fileBytes(dir + ".1.log").find("still queued or running after 2 s; they go on"), std::string::npos)
      << test::fileBytes(dir + ".1.log");
  EXPECT_EQ(run(GVINS_PROGRAM, montecarlo(submit), dir + ".2.log"), 2);
  const std::string array_job = lastArrayJob(dir);
  EXPECT_NE(test::fileBytes(dir + ".2.log").find("the study's Slurm jobs " + array_job), std::string::npos)
      << test::fileBytes(dir + ".2.log");
  EXPECT_NE(test::fileBytes(dir + ".2.log").find("are still queued or running"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/slurm/array_2.sbatch"));
  // Other settings are refused as on a local resume, before Slurm is asked anything.
  std::vector<std::string> other = submit;
  other.insert(other.end(), {"--divergence-m", "3"});
  EXPECT_EQ(run(GVINS_PROGRAM, montecarlo(other), dir + ".3.log"), 2);
  EXPECT_NE(test::fileBytes(dir + ".3.log").find("this study was started with other settings (--divergence-m"),
            std::string::npos)
      << test::fileBytes(dir + ".3.log");
}

}  // namespace
}  // namespace gvins
