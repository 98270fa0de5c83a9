// What `gvins run` and `gvins scenario` tell and leave behind: a run that produced no pose exits 2 with the
// reason; the summary names inputs, sensors and settings; outputs are whole or absent, and a reused output
// folder never mixes a previous run's files with the new ones; `--config` naming a folder is an error.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "ci_gins_simulation.h"
#include "cli_capture.h"
#include "gvins/common/error.h"
#include "gvins/common/io/dataset_reader.h"
#include "gvins/common/io/dataset_writer.h"
#include "gvins/common/io/gnss_file.h"
#include "gvins/common/io/tum_trajectory.h"
#include "gvins/tools/output_files.h"
#include "gvins/tools/subcommands.h"
#include "../common/scratch_dir.h"
#include "../common/file_contents.h"

namespace gvins {
namespace {

using test::CliResult;
using test::runSubcommand;

std::string makeDataset(const std::string& name, double seconds, double gnss_shift_s = 0.0) {
  return test::writeCiGinsDataset(name, seconds, gnss_shift_s);
}

const char* const kOutputs[] = {"gvins.nav", "trajectory.txt", "imu_err.txt", "statistics.txt", "config.yaml"};

/// Fills `out` with a previous run's outputs (a whole-looking TUM trajectory among them).
void writeStaleOutputs(const std::string& out) {
  std::filesystem::create_directories(out);
  for (const char* f : kOutputs) std::ofstream(out + "/" + f) << "# stale\n";
  std::ofstream(out + "/trajectory.txt") << "357480.0 1 2 3 0 0 0 1\n357481.0 1 2 3 0 0 0 1\n";
  std::ofstream(out + "/tracking.txt") << "# stale\n";
}

TEST(RunOutputs, NoPoseIsAFailureWithTheReason) {
  // Before: both runs printed "waiting: ...; 0 outputs" and exited 0.
  struct Case {
    const char* name;
    double seconds, shift_s;
    const char* reason;
  };
  for (const Case c : {Case{"static", 15.0, 0.0, "never moved faster than"},
                       Case{"no_overlap", 15.0, 5000.0, "no GNSS fix lies within the IMU data"}}) {
    const std::string dir = makeDataset(c.name, c.seconds, c.shift_s);
    const std::string out = dir + "/out";
    writeStaleOutputs(out);
    const CliResult r = runSubcommand("run", {"--dataset", dir, "--out", out});
    EXPECT_EQ(r.code, 2) << c.name << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.reason), std::string::npos) << c.name << ": " << r.err;
    // Nothing of the earlier run is left looking current; the failure is recorded.
    for (const char* f : {"gvins.nav", "trajectory.txt", "imu_err.txt", "tracking.txt"})
      EXPECT_FALSE(std::filesystem::exists(out + "/" + f)) << c.name << ": stale " << f;
    const std::string stats = test::fileBytes(out + "/statistics.txt");
    EXPECT_NE(stats.find("# result: NO OUTPUT: "), std::string::npos) << stats;
    EXPECT_NE(stats.find(c.reason), std::string::npos) << stats;
    EXPECT_NE(test::fileBytes(out + "/config.yaml").find("gnss:"), std::string::npos);
  }
}

TEST(RunOutputs, SummaryNamesInputsSensorsAndSettings) {
  const std::string dir = makeDataset("summary", 40.0);
  const std::string out = dir + "/out";
  writeStaleOutputs(out);
  const CliResult r = runSubcommand("run", {"--dataset", dir, "--out", out});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/tracking.txt")) << "a stale output survived a successful run";
  const std::vector<StampedPose> est = readTumTrajectory(out + "/trajectory.txt");
  ASSERT_GT(est.size(), 10u);
  EXPECT_NE(est.front().p.x(), 1.0) << "trajectory.txt is the stale one";
  const DatasetReader reader(dir);
  const std::string stats = test::fileBytes(out + "/statistics.txt");
  for (const std::string& text : {r.out, stats}) {
    EXPECT_NE(text.find("inputs: dataset " + dir), std::string::npos) << text;
    EXPECT_NE(text.find("imu.txt: " + std::to_string(reader.imu().size()) + " samples"), std::string::npos) << text;
    EXPECT_NE(text.find("gnss.pos: " + std::to_string(reader.gnss().size()) + " epochs"), std::string::npos);
    EXPECT_NE(text.find("odometer.txt: " + std::to_string(reader.odometer().size()) + " samples"),
              std::string::npos);
    EXPECT_NE(text.find("IMU used (" + std::to_string(reader.imu().size()) + " samples"), std::string::npos);
    EXPECT_NE(text.find("GNSS used"), std::string::npos);
    EXPECT_NE(text.find("built-in defaults plus the dataset's sensors.yaml"), std::string::npos);
    EXPECT_NE(text.find("gnss.min_std_m 0.005"), std::string::npos);
    // The odometer line agrees with the configuration actually used, and an ignored odometer file is flagged.
    const bool odo_enabled = test::fileBytes(out + "/config.yaml").find("odometer:\n    enabled: true") != std::string::npos;
    EXPECT_NE(text.find(odo_enabled ? "  odometer used" : "odometer not used (odometer.enabled: false); WARNING"),
              std::string::npos)
        << text;
  }
}

TEST(RunOutputs, SigmaZeroEpochsDroppedAtReadingAreCounted) {
  // Before: the reader dropped them with a warning nobody printed; statistics.txt said rejected_sigma_zero 0.
  const std::string dir = makeDataset("sigma_zero", 40.0);
  {
    const DatasetReader reader(dir);
    std::vector<GnssFix> g = reader.gnss();
    g[30].std_ned.y() = 0.0;
    g[31].std_ned.z() = 0.0;
    writeGnssFile(dir + "/gnss.pos", g);
  }
  const std::string out = dir + "/out";
  const CliResult r = runSubcommand("run", {"--dataset", dir, "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string stats = test::fileBytes(out + "/statistics.txt");
  EXPECT_NE(stats.find("dropped_at_reading_sigma_zero 2"), std::string::npos) << stats;
  EXPECT_NE(stats.find("dropped at reading: 2 sigma = 0"), std::string::npos) << stats;
  EXPECT_NE(r.out.find("gnss_sigma_zero 2"), std::string::npos) << r.out;
}

TEST(RunOutputs, ConfigNamingAFolderIsAnError) {
  // Before: the folder opened as an empty file and the built-in defaults were used without a word.
  const std::string dir = makeDataset("config_dir", 15.0);
  const CliResult r = runSubcommand("run", {"--dataset", dir, "--out", dir + "/out", "--config", dir});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(dir), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
}

TEST(RunOutputs, ScenarioWithoutEstimateExitsTwo) {
  // A scenario the estimator cannot initialize on (it never reaches the configured speed): no estimate is not
  // "ok" and not a missed bound either.
  const std::string dir = test::scratchPath("outputs_scenario");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/never.yaml") << "estimator:\n  init: {min_speed_m_per_s: 50}\n";
  // A report of an earlier run in the same folder must not stay looking current.
  std::filesystem::create_directories(dir + "/out/report");
  std::ofstream(dir + "/out/report/report.html") << "an earlier run's report";
  const CliResult r = runSubcommand("scenario", {std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml", "--config",
                                              dir + "/never.yaml", "--out", dir + "/out"});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/report/report.html"));
  EXPECT_NE(r.err.find("never initialized"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/estimate/trajectory.txt"));
  EXPECT_NE(test::fileBytes(dir + "/out/estimate/statistics.txt").find("NO OUTPUT"), std::string::npos);
}

TEST(OutputFiles, AKilledWriteNeverLeavesAHalfFileUnderTheFinalName) {
  const std::string dir = test::scratchPath("outputs_atomic");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/trajectory.txt";
  std::ofstream(path) << "whole old file\n";
  // A child killed in the middle of writing (as a user's Ctrl-C or an out-of-memory kill would).
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    tools::writeFileAtomically(path, [](const std::string& p) {
      std::FILE* f = std::fopen(p.c_str(), "w");
      std::fputs("357480.0 1 2", f);  // half a line
      std::fflush(f);
      _exit(9);
    });
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 9);
  EXPECT_EQ(test::fileBytes(path), "whole old file\n") << "the final name holds a half-written file";
  EXPECT_TRUE(std::filesystem::exists(path + tools::kPartialSuffix));
  // A writer that fails leaves neither the file nor its partial one.
  std::filesystem::remove(path);
  const auto failing = [](const std::string& p) {
    std::ofstream(p) << "half";
    throw InputError(p, 0, "", "disk full");
  };
  EXPECT_THROW(tools::writeFileAtomically(path, failing), InputError);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + tools::kPartialSuffix));
  // A finished write replaces the file whole.
  tools::writeFileAtomically(path, [](const std::string& p) { std::ofstream(p) << "new\n"; });
  EXPECT_EQ(test::fileBytes(path), "new\n");
  EXPECT_FALSE(std::filesystem::exists(path + tools::kPartialSuffix));
}

}  // namespace
}  // namespace gvins
