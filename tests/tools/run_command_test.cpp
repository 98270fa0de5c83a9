// `gvins run --mode gins` end to end on a simulated dataset folder (ci_gins, written with the io dataset
// writer), plus usage errors and robustness to bad GNSS records in the files.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "gvins/common/io/dataset_writer.h"
#include "gvins/common/io/tum_trajectory.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/subcommands.h"
#include "../common/scratch_dir.h"

namespace gvins {
namespace {

int runRun(const tools::Args& args) {
  for (const auto& sc : tools::subcommands())
    if (std::string(sc.name) == "run") return sc.run(args);
  ADD_FAILURE() << "run subcommand not registered";
  return -1;
}

std::string makeDataset(const std::string& name, bool corrupt_gnss) {
  sim::Scenario sc = sim::loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml", GVINS_SOURCE_DIR);
  sc.seed = 5;
  sim::Simulator sim(sc);
  DatasetContents d;
  d.sensors.imu.rate_hz = sc.imu.rate;
  d.sensors.imu.noise = sc.imu.assumed.noise;
  d.sensors.gnss = GnssConfig{sc.vehicle.antenna_lever_b};
  d.imu = sim.data().imu;
  d.gnss = sim.data().gnss;
  if (corrupt_gnss) {
    d.gnss[40].std_ned.x() = 0.0;                        // σ = 0 (the reader may drop it, the estimator would)
    d.gnss[45].std_ned = Eigen::Vector3d::Constant(30);  // above the 20 m threshold
    d.gnss[50].position.h += 3.0;                        // a jump
  }
  const std::string dir = test::scratchPath("run_" + name);
  std::filesystem::remove_all(dir);
  writeDataset(dir, d);
  std::vector<StampedPose> truth;
  for (const ImuSample& s : sim.data().imu) {
    const sim::TruthState t = sim.truth().atTime(s.t);
    truth.push_back({s.t, t.p_w, Eigen::Quaterniond(t.R_w_b)});
  }
  writeTumTrajectory(dir + "/truth.txt", truth);
  std::ofstream cfg(dir + "/estimator.yaml");
  cfg.precision(17);
  cfg << "estimator:\n  origin: {lat_deg: " << sc.origin.lat * 180.0 / 3.14159265358979323846
      << ", lon_deg: " << sc.origin.lon * 180.0 / 3.14159265358979323846 << ", h_m: " << sc.origin.h << "}\n";
  return dir;
}

TEST(RunCommand, WritesAllOutputsAndStaysOnTruth) {
  const std::string dir = makeDataset("clean", false);
  const std::string out = dir + "/out";
  ASSERT_EQ(runRun({"--dataset", dir, "--out", out, "--config", dir + "/estimator.yaml", "--mode", "gins"}), 0);
  for (const char* f : {"gvins.nav", "trajectory.txt", "imu_err.txt", "statistics.txt", "config.yaml"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  const std::vector<StampedPose> est = readTumTrajectory(out + "/trajectory.txt");
  const std::vector<StampedPose> truth = readTumTrajectory(dir + "/truth.txt");
  ASSERT_GT(est.size(), 1000u);
  size_t j = 0;
  double max_h = 0.0;
  for (const StampedPose& e : est) {
    while (j < truth.size() && truth[j].t < e.t) ++j;
    ASSERT_LT(j, truth.size());
    ASSERT_EQ(truth[j].t, e.t);
    max_h = std::max(max_h, (e.p - truth[j].p).head<2>().norm());
  }
  EXPECT_LT(max_h, 0.1);
}

TEST(RunCommand, SurvivesBadGnssRecords) {
  const std::string dir = makeDataset("bad_gnss", true);
  ASSERT_EQ(runRun({"--dataset", dir, "--out", dir + "/out", "--config", dir + "/estimator.yaml"}), 0);
  std::ifstream stats(dir + "/out/statistics.txt");
  const std::string text((std::istreambuf_iterator<char>(stats)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("rejected_std 1"), std::string::npos) << text.substr(text.size() > 600 ? text.size() - 600 : 0);
  EXPECT_NE(text.find("# status: running"), std::string::npos);
}

TEST(RunCommand, UsageErrorsExitWithTwo) {
  EXPECT_EQ(runRun({"--dataset"}), 2);
  EXPECT_EQ(runRun({"--out", "/tmp/x"}), 2);
  EXPECT_EQ(runRun({"--dataset", "/nonexistent_gvins_dir", "--out", "/tmp/gvins_x"}), 2);
  EXPECT_EQ(runRun({"--bogus"}), 2);
}

}  // namespace
}  // namespace gvins
