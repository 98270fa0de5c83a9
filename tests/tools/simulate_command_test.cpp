// `gvins simulate`: writes the dataset folder; bad input and usage give exit code 2 with a message.
#include <filesystem>

#include <gtest/gtest.h>

#include "gvins/tools/subcommands.h"

namespace gvins::tools {
namespace {

TEST(SimulateCommand, WritesTheDatasetFolder) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "gvins_simulate_command_test";
  std::filesystem::remove_all(out);
  const int rc = runGvins({"simulate", std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_outage.yaml", "--seed", "7",
                           "--out", out.string(), "--quiet"});
  EXPECT_EQ(rc, kExitOk);
  for (const char* f : {"imu.txt", "gnss.pos", "odometer.txt", "sensors.yaml", "truth.nav", "truth.txt",
                        "truth_imu_err.txt", "gnss_truth.txt", "manifest.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  std::filesystem::remove_all(out);
}

TEST(SimulateCommand, BadInputAndUsageExitWith2) {
  EXPECT_EQ(runGvins({"simulate"}), kExitUsage);
  EXPECT_EQ(runGvins({"simulate", "/nonexistent.yaml", "--out", "/tmp/x"}), kExitUsage);
  EXPECT_EQ(runGvins({"simulate", std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml", "--seed", "-3", "--out",
                      "/tmp/x"}),
            kExitUsage);
  EXPECT_EQ(runGvins({"simulate", std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml", "--bogus"}), kExitUsage);
  EXPECT_EQ(runGvins({"simulate", "--help"}), kExitOk);
}

}  // namespace
}  // namespace gvins::tools
