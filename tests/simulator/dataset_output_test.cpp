// The dataset folder written by the simulator reads back through the common/io DatasetReader and equals the
// in-process stream (to the file precision), and `truth.txt`/`truth.nav` agree with the truth.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "gvins/common/io/dataset_reader.h"
#include "gvins/common/io/tum_trajectory.h"
#include "gvins/simulator/simulator.h"

namespace gvins::sim {
namespace {

TEST(DatasetOutput, WrittenFolderReadsBackAsTheStream) {
  const Scenario sc = loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_degraded.yaml");
  const Simulator sim(sc);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gvins_sim_dataset_output_test";
  std::filesystem::remove_all(dir);
  writeDataset(sim, dir.string());
  for (const char* f : {"imu.txt", "gnss.pos", "sensors.yaml", "truth.nav", "truth.txt", "truth_imu_err.txt",
                        "gnss_truth.txt", "manifest.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  const DatasetReader reader(dir.string());
  ASSERT_EQ(reader.imu().size(), sim.data().imu.size());
  for (size_t k = 0; k < reader.imu().size(); k += 53) {
    const ImuSample &a = reader.imu()[k], &b = sim.data().imu[k];
    EXPECT_EQ(a.t, b.t);
    EXPECT_LT((a.dtheta - b.dtheta).norm(), 1e-15);
    EXPECT_LT((a.dvel - b.dvel).norm(), 1e-13);
    ASSERT_TRUE(a.odometer_speed.has_value());  // ci_degraded has the odometer in column 8
    EXPECT_NEAR(*a.odometer_speed, *b.odometer_speed, 1e-9);
  }
  ASSERT_EQ(reader.gnss().size(), sim.data().gnss.size());
  for (size_t k = 0; k < reader.gnss().size(); ++k) {
    EXPECT_EQ(reader.gnss()[k].t, sim.data().gnss[k].t);
    EXPECT_NEAR(reader.gnss()[k].position.lat, sim.data().gnss[k].position.lat, 1e-12);
    EXPECT_NEAR(reader.gnss()[k].position.h, sim.data().gnss[k].position.h, 1e-4);
  }
  EXPECT_EQ(reader.sensors().imu.rate_hz, 200.0);
  ASSERT_TRUE(reader.sensors().gnss.has_value());
  EXPECT_LT((reader.sensors().gnss->lever_arm_b - sc.vehicle.antenna_lever_b).norm(), 1e-12);
  const std::vector<StampedPose> tum = readTumTrajectory((dir / "truth.txt").string(), sc.start_week);
  ASSERT_EQ(tum.size(), sim.data().imu.size() + 1);
  for (size_t k = 0; k < tum.size(); k += 211) {
    const TruthState s = sim.truth().atTime(tum[k].t);
    EXPECT_LT((tum[k].p - s.p_w).norm(), 1e-6);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gvins::sim
