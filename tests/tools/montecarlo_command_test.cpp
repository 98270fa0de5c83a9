// `gvins montecarlo` refuses bad usage with exit code 2 and a message naming the problem, before any seed runs.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cli_capture.h"
#include "gvins/common/error.h"
#include "gvins/tools/montecarlo/seed_result.h"
#include "gvins/tools/montecarlo/seed_worker.h"
#include "gvins/tools/montecarlo/study.h"
#include "../common/scratch_dir.h"

namespace gvins::tools {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml";

std::string freshDir(const std::string& name) { return test::clearedScratchPath("mc_cmd_" + name); }

/// The settings `gvins montecarlo ci_gins.yaml --runs 3` records (mode gins, seeds 1..3, the default time limit).
montecarlo::StudySettings ciGinsThreeSeeds() {
  montecarlo::StudySettings s;
  s.scenario = fs::weakly_canonical(kScenario).string();
  s.scenario_hash = montecarlo::fileContentHash(kScenario);
  s.mode = "gins";
  s.first_seed = 1;
  s.last_seed = 3;
  s.timeout_s = 100;
  return s;
}

void expectUsageError(const Args& args, const std::string& message) {
  const test::CliResult r = test::runSubcommand("montecarlo", args);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(MontecarloCommand, BadUsageIsExitTwoWithAClearMessage) {
  const std::string out = freshDir("usage");
  expectUsageError({kScenario, "--runs", "3", "--out", out, "--frobnicate"}, "unknown option '--frobnicate'");
  expectUsageError({kScenario, "--runs", "0", "--out", out}, "--runs: expected a positive integer, got '0'");
  expectUsageError({kScenario, "--runs", "-4", "--out", out}, "--runs: expected a positive integer");
  expectUsageError({kScenario, "--seeds", "5:3", "--out", out}, "--seeds 5:3: the last seed is below the first");
  expectUsageError({kScenario, "--seeds", "5", "--out", out}, "--seeds: expected A:B");
  expectUsageError({kScenario, "--runs", "4", "--seeds", "1:3", "--out", out}, "--runs 4 disagrees with --seeds 1:3");
  expectUsageError({kScenario, "--runs", "3"}, "--out DIR is required");
  expectUsageError({kScenario, "--out", out}, "give the seeds: --runs N or --seeds A:B");
  expectUsageError({"--runs", "3", "--out", out}, "no scenario file given");
  expectUsageError({kScenario, "--runs", "3", "--out", out, "--jobs", "0"}, "--jobs: expected an integer in 1..1024");
  expectUsageError({kScenario, "--runs", "3", "--out", out, "--engine", "pbs"}, "--engine: expected local or slurm");
  expectUsageError({kScenario, "--runs", "3", "--out", out, "--partition", "debug"}, "need --engine slurm");
  expectUsageError({kScenario, "--runs", "3", "--out", out, "--odometer", "maybe"}, "--odometer: expected on or off");
  expectUsageError({kScenario, "--runs", "3", "--out", out, "--outages", "10:0:0"}, "--outages: expected none or");
  expectUsageError({kScenario, "--runs", "3", "--out", out, "--mode", "fast"}, "fast");
  expectUsageError({"/nonexistent/scenario.yaml", "--runs", "3", "--out", out},
                   "/nonexistent/scenario.yaml: cannot read the scenario file");
  expectUsageError({kScenario, "--runs", "3", "--out", out, "--config", "/nonexistent/c.yaml"},
                   "/nonexistent/c.yaml: cannot read the configuration file");
  expectUsageError({"--aggregate", out}, "study.json: cannot read the study file");
  EXPECT_FALSE(fs::exists(out + "/study.json"));  // nothing was started
}

TEST(MontecarloCommand, ResumeWithOtherSettingsIsRefused) {
  const std::string out = freshDir("resume");
  fs::create_directories(out);
  // A study started with 3 seeds of ci_gins in mode gins (the settings the command below would also record).
  const montecarlo::StudySettings s = ciGinsThreeSeeds();
  montecarlo::writeStudy(out, s);
  expectUsageError({kScenario, "--runs", "4", "--out", out},
                   "this study was started with other settings (seeds: the study has 1:3, the command 1:4)");
  expectUsageError({kScenario, "--runs", "3", "--out", out, "--divergence-m", "5"},
                   "(--divergence-m: the study has 10, the command 5)");
  expectUsageError({kScenario, "--runs", "3", "--out", out, "--earth-rotation", "off"},
                   "(ablation: the study has none, the command Earth rotation off)");
  const std::string other = freshDir("other_scenario");
  fs::create_directories(other);
  fs::copy_file(kScenario, other + "/edited.yaml");
  std::ofstream(other + "/edited.yaml", std::ios::app) << "# an edit\n";
  expectUsageError({other + "/edited.yaml", "--runs", "3", "--out", out}, "scenario content");
  // The refusals left the study as it was.
  EXPECT_EQ(montecarlo::studyDifference(montecarlo::readStudy(out), s), "");
  EXPECT_TRUE(montecarlo::readSeedResults(out).empty());
}

TEST(MontecarloCommand, AStudyRunningElsewhereIsNotRunTwice) {
  const std::string out = freshDir("locked");
  fs::create_directories(out);
  montecarlo::writeStudy(out, ciGinsThreeSeeds());
  const montecarlo::StudyLock engine(out);  // as an engine running this study holds it
  expectUsageError({kScenario, "--runs", "3", "--out", out}, "another gvins montecarlo is running this study");
  EXPECT_THROW(montecarlo::StudyLock second(out), InputError);
}

TEST(MontecarloCommand, AFolderThatIsNotAStudyIsNotUsed) {
  const std::string out = freshDir("not_a_study");
  fs::create_directories(out);
  std::ofstream(out + "/thesis.tex") << "precious\n";
  expectUsageError({kScenario, "--runs", "3", "--out", out}, "is not a Monte Carlo study folder (no study.json)");
  EXPECT_FALSE(fs::exists(out + "/study.json"));
}

TEST(MontecarloCommand, WorkerRefusesAnEditedScenarioAndRecordsIt) {
  const std::string out = freshDir("edited");
  fs::create_directories(out);
  montecarlo::StudySettings s;
  s.scenario = fs::weakly_canonical(kScenario).string();
  s.scenario_hash = "fnv1a64:0123456789abcdef";  // what the file held when the study started
  s.mode = "gins";
  s.first_seed = 1;
  s.last_seed = 3;
  montecarlo::writeStudy(out, s);
  testing::internal::CaptureStderr();
  EXPECT_EQ(montecarlo::runWorker(out, 2), 2);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("the scenario changed since the study started (fnv1a64:0123456789abcdef, now fnv1a64:"),
            std::string::npos)
      << err;
  const std::optional<montecarlo::SeedResult> r = montecarlo::readSeedResult(out, 2);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->status, montecarlo::SeedStatus::kError);
  EXPECT_NE(r->reason.find("changed since the study started"), std::string::npos) << r->reason;
  // A seed outside the study is refused too.
  testing::internal::CaptureStderr();
  EXPECT_EQ(montecarlo::runWorker(out, 4), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("seed 4 is not one of the study's seeds 1:3"),
            std::string::npos);
}

TEST(MontecarloCommand, WorkerNeedsASeed) {
  expectUsageError({"--worker", freshDir("worker")}, "--worker DIR needs --seed S");
}

}  // namespace
}  // namespace gvins::tools
