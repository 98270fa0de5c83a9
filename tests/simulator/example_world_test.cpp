// The worked example of "a user's own world" (examples/own_world/): its scenario loads with the scene it names, and
// the hand-made OBJ in Blender's axes (mesh_frame: z_up) lands in the world where the scenario's comments say it is:
// the camera at the route's start sees the middle building's south face 12 m north and the east outer wall 50 m east.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/render/camera_simulator.h"
#include "gvins/simulator/render/scene.h"
#include "gvins/simulator/scenario.h"
#include "../scenario/require_gl.h"

namespace gvins::sim::render {
namespace {

const std::string kScenario = std::string(GVINS_SOURCE_DIR) + "/examples/own_world/scenarios/courtyard_loop.yaml";

// Camera 1.5 m above the scene's ground (z down) at the route's start, optical axis along `forward_w`, image y
// down.
Eigen::Isometry3d cameraLooking(const Eigen::Vector3d& forward_w) {
  const Eigen::Vector3d down(0.0, 0.0, 1.0);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(2) = forward_w;
  T.linear().col(1) = down;
  T.linear().col(0) = down.cross(forward_w);
  T.translation() = Eigen::Vector3d(-20.0, 0.0, -1.5);
  return T;
}

// z-depth at the image centre: a wall square to the optical axis has the same depth at every pixel it fills.
double centreDepth(CameraSimulator& sim, const Eigen::Isometry3d& T_w_c) {
  const std::optional<CameraFrame> frame =
      sim.renderCameraPoses(0, [T_w_c](TimeNs) { return T_w_c; });
  EXPECT_TRUE(frame.has_value());
  if (!frame) return 0.0;
  const int w = sim.config().intrinsics.width, h = sim.config().intrinsics.height;
  return frame->depth[static_cast<size_t>(h / 2) * static_cast<size_t>(w) + static_cast<size_t>(w / 2)];
}

TEST(ExampleWorld, ScenarioLoadsWithItsScene) {
  const Scenario sc = loadScenario(kScenario);
  ASSERT_FALSE(sc.scene.empty());
  EXPECT_TRUE(std::filesystem::exists(sc.scene)) << sc.scene;
  const Scene scene = loadScene(sc.scene);
  EXPECT_EQ(scene.name, "courtyard");
}

TEST(ExampleWorld, TheMeshIsWhereTheScenarioSaysItIs) {
  GVINS_REQUIRE_GL();
  const Scenario sc = loadScenario(kScenario);
  auto scene = std::make_shared<Scene>(loadScene(sc.scene));
  CameraSimConfig config = loadCameraSimConfig(sc.camera, sc.file, "sensors.camera");
  config.output_depth = true;
  CameraSimulator sim(scene, config, 1, 0);
  // The building's south face is at north -8 m, the camera at north -20 m.
  EXPECT_NEAR(centreDepth(sim, cameraLooking(Eigen::Vector3d(1.0, 0.0, 0.0))), 12.0, 0.02);
  // The east outer wall is at east +50 m, the camera at east 0.
  EXPECT_NEAR(centreDepth(sim, cameraLooking(Eigen::Vector3d(0.0, 1.0, 0.0))), 50.0, 0.05);
}

}  // namespace
}  // namespace gvins::sim::render
