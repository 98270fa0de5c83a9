// The scenario's camera keys: scene path resolution against the repo root, vehicle.imu_height_m, and
// scenarios/ci_camera.yaml's camera section loading with the camera simulator's strict loader.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "gvins/common/error.h"
#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/scenario.h"

namespace gvins::sim {
namespace {

const std::string kBase = R"(
name: t
origin: {lat_deg: 30.0, lon_deg: 114.0, h_m: 10.0}
start_time: {gps_week: 2200, sow_s: 1000}
route:
  type: segments
  segments:
    - {type: straight, length_m: 20, speed_mps: 1.5}
sensors:
  imu: {truth: {profile: adis16465}}
)";

TEST(ScenarioCamera, ScenePathResolvesAgainstTheRepoRoot) {
  EXPECT_EQ(parseScenario(kBase + "scene: scenes/campus/scene.yaml\n", "t.yaml", "/repo").scene,
            "/repo/scenes/campus/scene.yaml");
  EXPECT_EQ(parseScenario(kBase + "scene: /abs/scene.yaml\n", "t.yaml", "/repo").scene, "/abs/scene.yaml");
  EXPECT_EQ(parseScenario(kBase, "t.yaml", "/repo").scene, "");
}

TEST(ScenarioCamera, ImuHeightIsOptionalAndRangeChecked) {
  EXPECT_EQ(parseScenario(kBase, "t.yaml").vehicle.imu_height, 0.0);
  EXPECT_EQ(parseScenario(kBase + "vehicle: {imu_height_m: 0.3}\n", "t.yaml").vehicle.imu_height, 0.3);
  try {
    parseScenario(kBase + "vehicle: {imu_height_m: -1}\n", "bad.yaml");
    ADD_FAILURE() << "negative height accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle.imu_height_m"), std::string::npos) << e.what();
  }
}

TEST(ScenarioCamera, CiCameraLoadsAForwardCameraInTheCampus) {
  const Scenario sc = loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_camera.yaml");
  EXPECT_EQ(sc.scene, (std::filesystem::path(GVINS_SOURCE_DIR) / "scenes/campus/scene.yaml").lexically_normal().string());
  const render::CameraSimConfig cam = render::loadCameraSimConfig(sc.camera, sc.file, "sensors.camera");
  EXPECT_EQ(cam.intrinsics.width, 640);
  EXPECT_EQ(cam.intrinsics.height, 512);
  EXPECT_EQ(cam.rate_hz, 10.0);
  // Optical axis = body forward, image right = body right; the camera 1.5 m above the ground.
  EXPECT_NEAR((cam.T_b_c.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((cam.T_b_c.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(sc.vehicle.imu_height - cam.T_b_c.translation().z(), 1.5, 1e-12);
}

}  // namespace
}  // namespace gvins::sim
