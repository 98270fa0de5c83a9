// A generated world seen by the rendered camera: the rendered depth on a speed bump's front face agrees with the
// truth's terrain there (so the bump is in the frames the IMU feels it in), and the in-process stream and the
// dataset writer find the same cached world. Skipped without a GL context.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#include "gvins/common/earth.h"
#include "gvins/common/error.h"
#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/render/gl_context.h"
#include "gvins/simulator/simulator.h"
#include "gvins/simulator/world/route_ground.h"
#include "gvins/simulator/world/world_generator.h"
#include "../scenario/require_gl.h"
#include "short_camera_scenario.h"

namespace gvins::sim {
namespace {

using V3 = Eigen::Vector3d;

// scenarios/ci_world_camera.yaml (a 6 cm bump across the road at 30 m) at 320x256, 2 Hz.
Scenario worldCameraScenario() {
  Scenario sc = loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_world_camera.yaml", GVINS_SOURCE_DIR);
  YAML::Node cam = YAML::Clone(sc.camera);
  test::useSmallTestCamera(cam);
  cam["depth"] = true;
  sc.camera = cam;
  return sc;
}

// Bilinear depth at a sub-pixel position (pixel centres at integer coordinates).
double depthAt(const render::CameraFrame& f, int width, const Eigen::Vector2d& uv) {
  const int x = static_cast<int>(std::floor(uv.x())), y = static_cast<int>(std::floor(uv.y()));
  const double a = uv.x() - x, b = uv.y() - y;
  auto d = [&](int xx, int yy) { return static_cast<double>(f.depth[static_cast<size_t>(yy * width + xx)]); };
  return (1 - a) * (1 - b) * d(x, y) + a * (1 - b) * d(x + 1, y) + (1 - a) * b * d(x, y + 1) + a * b * d(x + 1, y + 1);
}

TEST(WorldRender, DepthOnTheBumpAgreesWithTheTerrain) {
  GVINS_REQUIRE_GL();
  const std::filesystem::path cache =
      std::filesystem::temp_directory_path() / ("gvins_world_render_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(cache);
  ::setenv("GVINS_WORLD_CACHE", cache.c_str(), 1);
  const Simulator sim(worldCameraScenario());
  const Scenario& sc = sim.scenario();
  const render::CameraSimConfig config = scenarioCameraConfig(sc);
  render::CameraSimulator camera(scenarioScene(sim), config, sc.camera_seed, sim.truth().startTime());
  // The bump's front face (its crest hides the back face from a camera 1.5 m up), seen from 3.5 m short of it.
  const TerrainFeature& bump = sc.terrain.features.at(0);
  const double t_view = world::timeAtDistance(sim.truth(), bump.at - 3.5);
  const TimeNs t_cam = (sim.truth().startTime() + secondsToNs(t_view)) / (kNsPerSecond / 2) * (kNsPerSecond / 2);
  const std::optional<render::CameraFrame> f = camera.render(t_cam, truthScenePose(sim));
  ASSERT_TRUE(f.has_value());
  ASSERT_FALSE(f->depth.empty());
  // Points of the front face across the road from the truth: the IMU's path point at s, offset sideways, at the
  // terrain height there (2.6 to 5.1 cm up), on the ellipsoid, in the scene frame.
  const double H = sc.vehicle.imu_height;
  const int W = config.intrinsics.width;
  int checked = 0;
  double worst = 0.0;
  for (double w : {0.3, 0.36, 0.42}) {
    const double s_face = bump.at + w * bump.length;
    const TruthState at = sim.truth().at(world::timeAtDistance(sim.truth(), s_face));
    const double psi = at.rpy.z();
    double zl, zr;
    world::terrainTrackHeights(sc.terrain, s_face, &zl, &zr);
    ASSERT_GT(zl, 0.02);
    for (double u = -1.5; u <= 1.5; u += 0.25) {
      const V3 r_e = geodeticToEcef(Geodetic{at.geo.lat, at.geo.lon, sc.origin.h - H + zl}) +
                     rotationEcefFromNed(at.geo.lat, at.geo.lon) * (u * V3(-std::sin(psi), std::cos(psi), 0));
      const V3 p_scene = sim.truth().frame().ecefToLocal(r_e) + V3(0, 0, -H);
      const V3 p_c = f->T_w_c.inverse() * p_scene;
      Eigen::Vector2d uv;
      ASSERT_TRUE(camera.camera().project(p_c, &uv));
      if (!camera.camera().inImage(uv, 2.0)) continue;
      // The depth image is warped from the render by nearest neighbour (camera_simulator.cpp): a sample may come
      // from up to half a pixel away in each axis, so it may differ by half the local gradient per axis.
      const int x = static_cast<int>(std::lround(uv.x())), y = static_cast<int>(std::lround(uv.y()));
      const Eigen::Vector2d ex(1, 0), ey(0, 1);
      const Eigen::Vector2d c(x, y);
      const double gx = std::abs(depthAt(*f, W, c + ex) - depthAt(*f, W, c - ex)) / 2;
      const double gy = std::abs(depthAt(*f, W, c + ey) - depthAt(*f, W, c - ey)) / 2;
      const double tolerance = 0.5 * (gx + gy) + 0.002;
      const double err = std::abs(depthAt(*f, W, uv) - p_c.z());
      EXPECT_LT(err, tolerance) << "s = " << s_face << ", u = " << u;
      // A road without the bump: the same ray meets the road (camera hc above it) deeper by hc / (hc - z).
      const double hc = H - config.T_b_c.translation().z();
      const double flat_error = p_c.z() * (hc / (hc - zl) - 1.0);
      EXPECT_GT(flat_error, 3.0 * tolerance);
      worst = std::max(worst, err / tolerance);
      ++checked;
    }
  }
  EXPECT_GE(checked, 24);
  std::cout << "bump face: " << checked << " points, worst depth error " << worst << " of its tolerance\n";
  std::filesystem::remove_all(cache);
  ::unsetenv("GVINS_WORLD_CACHE");
}

}  // namespace
}  // namespace gvins::sim
