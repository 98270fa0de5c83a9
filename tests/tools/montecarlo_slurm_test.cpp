// The Slurm engine's parts that need no Slurm: how seeds map to array tasks, the --array lists, the batch scripts,
// the parsing of what sacct and scontrol print, and the command's refusals (no sbatch, sbatch refusing, bad
// options, --dry-run writing nothing). The engine against a real Slurm: tests/slurm/slurm_engine_test.cpp.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "../common/scratch_dir.h"
#include "cli_capture.h"
#include "gvins/common/error.h"
#include "gvins/tools/montecarlo/slurm_client.h"
#include "gvins/tools/montecarlo/slurm_scripts.h"

namespace gvins::tools::montecarlo {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml";

StudySettings seeds(uint64_t first, uint64_t last) {
  StudySettings s;
  s.first_seed = first;
  s.last_seed = last;
  return s;
}

TEST(SlurmScripts, TasksCoverTheSeedsInChunks) {
  const StudySettings st = seeds(5, 14);  // 10 seeds
  EXPECT_EQ(taskCount(st, 1), 10u);
  EXPECT_EQ(taskCount(st, 3), 4u);
  EXPECT_EQ(taskCount(st, 10), 1u);
  EXPECT_EQ(taskCount(st, 50), 1u);
  EXPECT_EQ(taskSeeds(st, 3, 0), std::make_pair(uint64_t{5}, uint64_t{7}));
  EXPECT_EQ(taskSeeds(st, 3, 2), std::make_pair(uint64_t{11}, uint64_t{13}));
  EXPECT_EQ(taskSeeds(st, 3, 3), std::make_pair(uint64_t{14}, uint64_t{14}));  // the short last chunk
  EXPECT_EQ(taskSeeds(st, 1, 9), std::make_pair(uint64_t{14}, uint64_t{14}));
  EXPECT_THROW(taskSeeds(st, 3, 4), InputError);
  // Every seed in exactly one task.
  for (uint64_t chunk : {1u, 2u, 3u, 4u, 7u, 10u, 11u}) {
    uint64_t next = st.first_seed;
    for (uint64_t t = 0; t < taskCount(st, chunk); ++t) {
      const auto [lo, hi] = taskSeeds(st, chunk, t);
      EXPECT_EQ(lo, next) << "chunk " << chunk << " task " << t;
      EXPECT_LE(hi - lo + 1, chunk);
      next = hi + 1;
    }
    EXPECT_EQ(next, st.last_seed + 1) << "chunk " << chunk;
  }
  // No overflow at the top of the seed range.
  const StudySettings top = seeds(UINT64_MAX - 4, UINT64_MAX);
  EXPECT_EQ(taskSeeds(top, 3, 1), std::make_pair(UINT64_MAX - 1, UINT64_MAX));
}

TEST(SlurmScripts, ResubmissionNamesOnlyTheTasksOfMissingSeeds) {
  const StudySettings st = seeds(1, 20);
  EXPECT_EQ(tasksOfSeeds(st, 1, {2, 3, 4, 9, 11, 12}), (std::vector<uint64_t>{1, 2, 3, 8, 10, 11}));
  EXPECT_EQ(tasksOfSeeds(st, 4, {2, 3, 4, 9, 11, 12, 20}), (std::vector<uint64_t>{0, 2, 4}));
  EXPECT_EQ(arraySpec({1, 2, 3, 8, 10, 11}), "1-3,8,10-11");
  EXPECT_EQ(arraySpec({0}), "0");
  EXPECT_EQ(arraySpec({0, 2, 4}), "0,2,4");
  EXPECT_EQ(arraySpec({}), "");
  // Read back (the submissions file), and in the forms Slurm prints (sacct, scontrol).
  for (const std::vector<uint64_t>& v : {std::vector<uint64_t>{1, 2, 3, 8, 10, 11}, {0}, {0, 2, 4}})
    EXPECT_EQ(parseArraySpec(arraySpec(v)), v);
  EXPECT_EQ(parseArraySpec("[2-5]"), (std::vector<uint64_t>{2, 3, 4, 5}));
  EXPECT_EQ(parseArraySpec("2-4%4"), (std::vector<uint64_t>{2, 3, 4}));
  EXPECT_TRUE(parseArraySpec("3-1").empty());
  EXPECT_TRUE(parseArraySpec("x").empty());
  EXPECT_TRUE(parseArraySpec("0-99999999").empty());
}

TEST(SlurmScripts, ScriptsCarryTheOptionsAndCallTheEntryPoints) {
  SlurmOptions o;
  o.program = "/opt/gvins/bin/gvins";
  o.partition = "short";
  o.time = "0:30:00";
  o.array_chunk = 5;
  o.cpus_per_task = 2;
  o.mem = "2G";
  o.sbatch_args = {"--account=nav", "--qos=low"};
  o.render_cache = "/scratch/cache";
  o.retry_failed = true;
  o.validate();
  const std::string a = arrayScript("/shared/mc", 3, seeds(1, 100), {0, 1, 2, 7}, o);
  for (const char* line :
       {"#!/bin/bash\n", "#SBATCH --array=0-2,7\n", "#SBATCH --output=/shared/mc/slurm/logs/task_%A_%a.log\n",
        "#SBATCH --chdir=/shared/mc\n", "#SBATCH --cpus-per-task=2\n", "#SBATCH --partition=short\n",
        "#SBATCH --time=0:30:00\n", "#SBATCH --mem=2G\n", "#SBATCH --account=nav\n", "#SBATCH --qos=low\n",
        "export GVINS_RENDER_CACHE='/scratch/cache'\n",
        "exec '/opt/gvins/bin/gvins' montecarlo --task '/shared/mc' --array-chunk 5 --task-index "
        "\"${SLURM_ARRAY_TASK_ID:?not a Slurm array task: submit this file with sbatch}\" --jobs 2 --retry-failed\n"}) {
    EXPECT_NE(a.find(line), std::string::npos) << "missing: " << line << "in\n" << a;
  }
  const std::string g = aggregateScript("/shared/mc", 3, "4711", o);
  for (const char* line :
       {"#SBATCH --dependency=afterany:4711\n", "#SBATCH --output=/shared/mc/slurm/logs/aggregate_%j.log\n",
        "#SBATCH --partition=short\n", "#SBATCH --account=nav\n",
        "exec '/opt/gvins/bin/gvins' montecarlo --aggregate '/shared/mc'\n"}) {
    EXPECT_NE(g.find(line), std::string::npos) << "missing: " << line << "in\n" << g;
  }
  EXPECT_EQ(g.find("--array"), std::string::npos);
  EXPECT_EQ(arrayScriptPath("/shared/mc", 3), "/shared/mc/slurm/array_3.sbatch");
  EXPECT_EQ(taskLogPath("/shared/mc", "4711", 7), "/shared/mc/slurm/logs/task_4711_7.log");
}

TEST(SlurmScripts, OptionsThatCannotGoIntoAScriptAreRefused) {
  auto refused = [](SlurmOptions o, const std::string& message) {
    try {
      o.validate();
      ADD_FAILURE() << "accepted, expected: " << message;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  SlurmOptions o;
  o.partition = "a b";
  refused(o, "--partition");
  o = {};
  o.time = "1:00\n#SBATCH --x";
  refused(o, "--time");
  o = {};
  o.sbatch_args = {"qos=low"};
  refused(o, "expected one sbatch option");
  o.sbatch_args = {"--array=1-3"};
  refused(o, "--array is set by gvins montecarlo");
  o.sbatch_args = {"--dependency=afterok:1"};
  refused(o, "--dependency is set by gvins montecarlo");
  o.sbatch_args = {"--arrayx"};  // not --array: accepted
  EXPECT_NO_THROW(o.validate());
  o = {};
  o.array_chunk = 0;
  refused(o, "--array-chunk");
}

TEST(SlurmClient, ParsesTheTaskStatesOfScontrolAndSacct) {
  // Shortened `scontrol show job -o 6` lines of a real array (22.05): a pending remainder shows as a range.
  const std::string scontrol =
      "JobId=7 ArrayJobId=6 ArrayTaskId=0 JobName=gvins-mc JobState=COMPLETED Reason=None ExitCode=0:0\n"
      "JobId=10 ArrayJobId=6 ArrayTaskId=2 JobName=gvins-mc JobState=CANCELLED Reason=None ExitCode=143:0\n"
      "JobId=9 ArrayJobId=6 ArrayTaskId=1 JobName=gvins-mc JobState=TIMEOUT Reason=TimeLimit ExitCode=0:15\n"
      "JobId=6 ArrayJobId=6 ArrayTaskId=3-5%2 JobName=gvins-mc JobState=PENDING Reason=JobArrayTaskLimit "
      "ExitCode=0:0\n"
      "JobId=12 ArrayJobId=11 ArrayTaskId=0 JobName=other JobState=FAILED ExitCode=1:0\n";
  const std::map<uint64_t, SlurmJobState> s = parseScontrolTasks(scontrol, "6");
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s.at(0), (SlurmJobState{"COMPLETED", "0:0", "scontrol"}));
  EXPECT_EQ(s.at(1), (SlurmJobState{"TIMEOUT", "0:15", "scontrol"}));
  EXPECT_EQ(s.at(2), (SlurmJobState{"CANCELLED", "143:0", "scontrol"}));
  EXPECT_EQ(s.at(5).state, "PENDING");
  const std::string sacct =
      "6_0|COMPLETED|0:0\n6_1|TIMEOUT|0:15\n6_2|CANCELLED by 0|0:15\n6_[3-4]|PENDING|0:0\n"
      "61_0|FAILED|1:0\n";
  const std::map<uint64_t, SlurmJobState> a = parseSacctTasks(sacct, "6");
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a.at(1), (SlurmJobState{"TIMEOUT", "0:15", "sacct"}));
  EXPECT_EQ(a.at(2).state, "CANCELLED");
  EXPECT_EQ(a.at(4).state, "PENDING");
  EXPECT_TRUE(isEndedState("COMPLETED"));
  EXPECT_TRUE(isEndedState("OUT_OF_MEMORY"));
  EXPECT_FALSE(isEndedState("PENDING"));
  EXPECT_FALSE(isEndedState("COMPLETING"));
  EXPECT_FALSE(isEndedState(""));
}

/// A folder with an executable `sbatch` that prints `message` to stderr and exits 1 (a cluster refusing a job).
std::string refusingSbatch(const std::string& message) {
  const std::string bin = test::freshScratchDir("slurm_refusing_bin");
  const std::string path = bin + "/sbatch";
  std::ofstream(path) << "#!/bin/sh\necho '" << message << "' >&2\nexit 1\n";
  chmod(path.c_str(), 0755);
  return bin;
}

TEST(MontecarloSlurmCommand, MissingOrRefusingSbatchIsExitTwoAndSubmitsNothing) {
  const std::string out = test::scratchPath("mc_slurm_refused");
  fs::remove_all(out);
  const std::string empty_bin = test::freshScratchDir("slurm_empty_bin");
  test::CliResult r = test::runSubcommand(
      "montecarlo", {kScenario, "--runs", "2", "--engine", "slurm", "--slurm-bin", empty_bin, "--out", out});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("sbatch: not found in " + empty_bin), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));

  const std::string bin = refusingSbatch("sbatch: error: invalid partition specified: nosuch");
  r = test::runSubcommand("montecarlo", {kScenario, "--runs", "2", "--engine", "slurm", "--partition", "nosuch",
                                         "--slurm-bin", bin, "--out", out});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("array_1.sbatch: sbatch refused the script: sbatch: error: invalid partition specified: "
                       "nosuch"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out + "/slurm/submissions.tsv"));  // nothing recorded as submitted
}

TEST(MontecarloSlurmCommand, DryRunPrintsTheScriptsAndWritesNothing) {
  const std::string out = test::scratchPath("mc_slurm_dry");
  fs::remove_all(out);
  const test::CliResult r =
      test::runSubcommand("montecarlo", {kScenario, "--runs", "7", "--engine", "slurm", "--array-chunk", "3", "--time",
                                         "20", "--slurm-bin", "/nonexistent", "--dry-run", "--out", out});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("7 seeds to run in 3 array tasks (3 seeds per task, 1 CPU each): --array=0-2"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("==> " + out + "/slurm/array_1.sbatch <=="), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("#SBATCH --array=0-2\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("#SBATCH --time=20\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("#SBATCH --dependency=afterany:ARRAY_JOB_ID\n"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST(MontecarloSlurmCommand, BadSlurmOptionsAreExitTwo) {
  const std::string out = test::scratchPath("mc_slurm_bad");
  auto refused = [&](const Args& extra, const std::string& message) {
    Args args = {kScenario, "--runs", "2", "--engine", "slurm", "--dry-run", "--out", out};
    args.insert(args.end(), extra.begin(), extra.end());
    const test::CliResult r = test::runSubcommand("montecarlo", args);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  };
  refused({"--array-chunk", "0"}, "--array-chunk: expected a positive integer");
  refused({"--cpus-per-task", "2000"}, "--cpus-per-task: expected a positive integer");
  refused({"--wait-timeout", "-1"}, "--wait-timeout: expected a positive number");
  refused({"--sbatch-arg", "--output=/tmp/x"}, "--output is set by gvins montecarlo");
  refused({"--compare", kScenario, kScenario}, "--compare with --engine slurm");
  refused({"--jobs", "4"}, "--jobs is the local engine's");
  const test::CliResult r = test::runSubcommand("montecarlo", {"--task", out, "--task-index", "0"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--task DIR needs --array-chunk K and --task-index I"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace gvins::tools::montecarlo
