// `gvins montecarlo` driven as a user drives it, through the real program: a 20-seed study of ci_gins survives
// a kill -9 of its whole process group halfway and resumes to the same summary, byte for byte, as an
// uninterrupted run, with no seed lost or run twice; a worker that aborts or hangs is recorded as crashed or
// timed out with its log, kept on resume, and rerun with --retry-failed.
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "gvins/tools/montecarlo/seed_result.h"
#include "../common/scratch_dir.h"
#include "../common/file_contents.h"

namespace gvins {
namespace {

namespace fs = std::filesystem;
namespace mc = tools::montecarlo;

const std::string kScenario = std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml";

std::string freshDir(const std::string& name) { return test::clearedScratchPath("mc_study_" + name); }

/// Runs gvins montecarlo ARGS with `env` ("NAME=value" or empty) and waits; returns the exit code (-signal).
int runGvins(const std::vector<std::string>& args, const std::string& log, const std::string& env = "") {
  const pid_t pid = fork();
  if (pid == 0) {
    if (!env.empty()) putenv(const_cast<char*>(env.c_str()));
    std::vector<const char*> argv = {GVINS_PROGRAM, "montecarlo"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    argv.push_back(nullptr);
    if (!freopen(log.c_str(), "w", stdout) || dup2(fileno(stdout), 2) < 0) _exit(126);
    execv(GVINS_PROGRAM, const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

/// The seeds with a result file, and every file name in DIR/seeds.
std::set<uint64_t> finishedSeeds(const std::string& dir) {
  std::set<uint64_t> seeds;
  for (const auto& [seed, r] : mc::readSeedResults(dir)) seeds.insert(seed);
  return seeds;
}

std::vector<std::string> filesIn(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

TEST(MontecarloProgram, KillNineHalfwayThenResumeGivesTheUninterruptedSummary) {
  const std::vector<std::string> common = {kScenario, "--runs", "20", "--no-plots"};
  // A: uninterrupted, one worker at a time (B runs two: the summary must not depend on how the seeds ran).
  const std::string a = freshDir("uninterrupted");
  std::vector<std::string> args_a = common;
  args_a.insert(args_a.end(), {"--jobs", "1", "--out", a});
  ASSERT_EQ(runGvins(args_a, a + ".log"), 0) << test::fileBytes(a + ".log");
  ASSERT_EQ(finishedSeeds(a).size(), 20u);

  // B: started in a process group of its own, killed with SIGKILL (the engine and its workers) halfway.
  const std::string b = freshDir("killed");
  std::vector<std::string> args_b = common;
  args_b.insert(args_b.end(), {"--jobs", "2", "--out", b});
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    std::vector<const char*> argv = {GVINS_PROGRAM, "montecarlo"};
    for (const std::string& s : args_b) argv.push_back(s.c_str());
    argv.push_back(nullptr);
    if (!freopen((b + ".killed.log").c_str(), "w", stdout) || dup2(fileno(stdout), 2) < 0) _exit(126);
    execv(GVINS_PROGRAM, const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  setpgid(pid, pid);  // also here: no race with the child's own call
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    if (fs::is_directory(mc::seedsDir(b), ec) && finishedSeeds(b).size() >= 10) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(kill(-pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  const std::set<uint64_t> before = finishedSeeds(b);
  ASSERT_GE(before.size(), 10u);
  ASSERT_LT(before.size(), 20u) << "the study finished before the kill: nothing was tested";
  // What the finished seeds' files are now: a rerun of a seed would replace its file (a new inode).
  std::map<uint64_t, ino_t> inodes;
  for (uint64_t seed : before) {
    struct stat st {};
    ASSERT_EQ(stat(mc::seedResultPath(b, seed).c_str(), &st), 0);
    inodes[seed] = st.st_ino;
  }

  // The same command resumes the study.
  ASSERT_EQ(runGvins(args_b, b + ".resumed.log"), 0) << test::fileBytes(b + ".resumed.log");
  const std::string resumed_log = test::fileBytes(b + ".resumed.log");
  EXPECT_NE(resumed_log.find(std::to_string(20 - before.size()) + " to run, " + std::to_string(before.size()) +
                             " finished before"),
            std::string::npos)
      << resumed_log;
  for (uint64_t seed : before) {
    struct stat st {};
    ASSERT_EQ(stat(mc::seedResultPath(b, seed).c_str(), &st), 0);
    EXPECT_EQ(st.st_ino, inodes[seed]) << "seed " << seed << " finished before the kill and was run again";
  }
  // Every seed exactly once, each with its log, and no temporary file left behind.
  std::set<uint64_t> all;
  for (uint64_t s = 1; s <= 20; ++s) all.insert(s);
  EXPECT_EQ(finishedSeeds(b), all);
  std::multiset<std::string> expected_files, files;
  for (uint64_t s = 1; s <= 20; ++s) {
    expected_files.insert("seed_" + std::to_string(s) + ".json");
    expected_files.insert("seed_" + std::to_string(s) + ".log");
  }
  for (const std::string& f : filesIn(mc::seedsDir(b))) files.insert(f);
  EXPECT_EQ(files, expected_files);
  // Byte for byte the summary of the uninterrupted study.
  const std::string summary_a = test::fileBytes(a + "/summary.json");
  EXPECT_NE(summary_a.find("\"ok\": 20"), std::string::npos) << summary_a;
  EXPECT_EQ(test::fileBytes(b + "/summary.json"), summary_a);
  EXPECT_EQ(test::fileBytes(b + "/summary.md"), test::fileBytes(a + "/summary.md"));
  // And --aggregate recomputes it from the files alone.
  ASSERT_EQ(runGvins({"--aggregate", b, "--no-plots"}, b + ".aggregate.log"), 0);
  EXPECT_EQ(test::fileBytes(b + "/summary.json"), summary_a);
}

TEST(MontecarloProgram, CrashedAndTimedOutWorkersAreRecordedWithTheirLogs) {
  // Seed 2 aborts (the test hook of the worker); seed 1 runs normally.
  const std::string dir = freshDir("crash");
  const std::vector<std::string> args = {kScenario, "--seeds", "1:2", "--jobs", "2", "--no-plots", "--out", dir};
  EXPECT_EQ(runGvins(args, dir + ".log", "GVINS_MONTECARLO_TEST_FAULT=abort:2"), 1) << test::fileBytes(dir + ".log");
  std::map<uint64_t, mc::SeedResult> r = mc::readSeedResults(dir);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r.at(1).status, mc::SeedStatus::kOk);
  EXPECT_EQ(r.at(2).status, mc::SeedStatus::kCrashed);
  EXPECT_NE(r.at(2).reason.find("signal 6"), std::string::npos) << r.at(2).reason;
  const std::string log2 = test::fileBytes(mc::seedLogPath(dir, 2));
  EXPECT_NE(log2.find("test fault: aborting seed 2"), std::string::npos) << log2;
  EXPECT_NE(log2.find("worker killed by signal 6"), std::string::npos) << log2;
  const std::string summary = test::fileBytes(dir + "/summary.json");
  EXPECT_NE(summary.find("\"crashed\": 1"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"failures\": 1"), std::string::npos) << summary;

  // A resume keeps the recorded crash (the fault is gone, so a rerun would succeed)...
  EXPECT_EQ(runGvins(args, dir + ".resume.log"), 1);
  EXPECT_EQ(mc::readSeedResults(dir).at(2).status, mc::SeedStatus::kCrashed);
  EXPECT_NE(test::fileBytes(dir + ".resume.log").find("0 to run, 2 finished before"), std::string::npos);
  // ...and --retry-failed reruns it.
  std::vector<std::string> retry = args;
  retry.push_back("--retry-failed");
  EXPECT_EQ(runGvins(retry, dir + ".retry.log"), 0) << test::fileBytes(dir + ".retry.log");
  EXPECT_EQ(mc::readSeedResults(dir).at(2).status, mc::SeedStatus::kOk);

  // A worker that hangs is killed at the time limit and recorded as timed out.
  const std::string hang = freshDir("hang");
  EXPECT_EQ(runGvins({kScenario, "--seeds", "3:3", "--timeout", "2", "--no-plots", "--out", hang}, hang + ".log",
                     "GVINS_MONTECARLO_TEST_FAULT=hang:3"),
            1)
      << test::fileBytes(hang + ".log");
  const mc::SeedResult h = mc::readSeedResults(hang).at(3);
  EXPECT_EQ(h.status, mc::SeedStatus::kTimeout);
  EXPECT_NE(h.reason.find("time limit of 2 s"), std::string::npos) << h.reason;
  const std::string log3 = test::fileBytes(mc::seedLogPath(hang, 3));
  EXPECT_NE(log3.find("test fault: seed 3 hangs"), std::string::npos) << log3;
  EXPECT_NE(log3.find("no result after the time limit"), std::string::npos) << log3;
}

TEST(MontecarloProgram, ADivergedSeedIsRecordedAsSuch) {
  // ci_gins' largest position error is a few cm: a 1 cm bound makes the real run a divergence.
  const std::string dir = freshDir("diverged");
  EXPECT_EQ(runGvins({kScenario, "--seeds", "4:4", "--divergence-m", "0.01", "--no-plots", "--out", dir}, dir + ".log"),
            1)
      << test::fileBytes(dir + ".log");
  const mc::SeedResult r = mc::readSeedResults(dir).at(4);
  EXPECT_EQ(r.status, mc::SeedStatus::kDiverged);
  EXPECT_NE(r.reason.find("above the divergence bound 0.01 m"), std::string::npos) << r.reason;
  EXPECT_GT(r.metrics.at("max_position_error_m"), 0.01);
  EXPECT_LT(r.metrics.at("max_position_error_m"), 0.2);  // a real estimate, not garbage
  const std::string summary = test::fileBytes(dir + "/summary.json");
  EXPECT_NE(summary.find("\"diverged\": 1"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"failures\": 0"), std::string::npos) << summary;
  EXPECT_NE(test::fileBytes(mc::seedLogPath(dir, 4)).find("seed 4: diverged"), std::string::npos);
}

}  // namespace
}  // namespace gvins
