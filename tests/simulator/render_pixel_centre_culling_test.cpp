// The renderer skips static cells whose image holds no pixel centre (cell_visibility.h): they cannot produce a
// fragment, so the frames must be bit for bit those of the renderer without that test — radiance, depth and
// instance ids. The scenes make the test bite: a long ground grid far from the world origin (float rounding of the
// clip transform at large coordinates) seen at grazing angles out to the far plane, thin far poles (less than a
// pixel wide) and thin far rails (less than a pixel high) whose cells straddle pixel centres, and the shipped
// campus. A cull that dropped a cell covering even one pixel centre changes that pixel (the ground is textured and
// brighter than the sky nowhere equal to it), so any error in the rule, the margin or the pixel-centre convention
// fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "gvins/common/rotation.h"
#include "gvins/simulator/render/scene_renderer.h"
#include "../scenario/require_gl.h"

namespace gvins::sim::render {
namespace {

constexpr double kOriginNorth = 1500.0;  // m: the grid starts here, far from the world origin
constexpr double kOriginEast = -1200.0;

// A box (thin pole or rail) appended to `mesh`, axis-aligned, from lo to hi (NED, m).
void addBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, MeshGeometry* mesh) {
  const int faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  const Eigen::Vector3f normals[6] = {-Eigen::Vector3f::UnitZ(), Eigen::Vector3f::UnitZ(), -Eigen::Vector3f::UnitY(),
                                      Eigen::Vector3f::UnitY(),  -Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitX()};
  for (int f = 0; f < 6; ++f) {
    const auto base = static_cast<uint32_t>(mesh->positions.size());
    for (int k = 0; k < 4; ++k) {
      const int c = faces[f][k];
      mesh->positions.emplace_back((c & 4) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(), (c & 1) ? hi.z() : lo.z());
      mesh->normals.push_back(normals[f]);
      mesh->uvs.emplace_back(0.25f * static_cast<float>(k & 1), 0.25f * static_cast<float>(k >> 1));
      mesh->shade.push_back(1.0f);
    }
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh->indices.push_back(base + i);
  }
}

// Ground grid of 4 m cells 2 km north x 600 m east with a gentle swell (a few cm, so the cells are not planes),
// a textured checker; poles 8 cm wide and 5 m tall every 40 m to 1.9 km along two lines, and rails 4 cm high at
// 1.2 m every 60 m across the view.
std::shared_ptr<Scene> farGroundScene() {
  auto texture = std::make_shared<TextureImage>();
  texture->width = texture->height = 64;
  texture->pixels.resize(64 * 64);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) texture->pixels[static_cast<size_t>(y) * 64 + x] = ((x / 8 + y / 8) % 2) ? 230 : 90;
  }
  auto model = std::make_shared<Model>();
  model->materials.push_back({texture, 0.8f});
  MeshGeometry ground;
  const int nx = 500, ny = 150;
  const float cell = 4.0f;
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j <= ny; ++j) {
      const float x = cell * static_cast<float>(i), y = cell * static_cast<float>(j - ny / 2);
      ground.positions.emplace_back(x, y, 0.03f * std::sin(0.05f * x) * std::cos(0.07f * y));
      ground.normals.push_back(-Eigen::Vector3f::UnitZ());
      ground.uvs.emplace_back(x / 8.0f, y / 8.0f);
      ground.shade.push_back(1.0f);
    }
  }
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const auto a = static_cast<uint32_t>(i * (ny + 1) + j);
      const auto b = a + static_cast<uint32_t>(ny + 1);
      for (uint32_t k : {a, b, a + 1, a + 1, b, b + 1}) ground.indices.push_back(k);
    }
  }
  model->meshes.push_back(std::move(ground));
  MeshGeometry things;
  for (float x = 40.0f; x < 1900.0f; x += 40.0f) {
    for (float y : {-7.0f, 9.0f}) addBox({x, y - 0.04f, -5.0f}, {x + 0.08f, y + 0.04f, 0.0f}, &things);
  }
  for (float x = 30.0f; x < 1900.0f; x += 60.0f) addBox({x, -40.0f, -1.24f}, {x + 0.1f, 40.0f, -1.2f}, &things);
  model->meshes.push_back(std::move(things));
  auto scene = std::make_shared<Scene>();
  scene->name = "far_ground";
  scene->sky_radiance = 0.35;  // darker than any lit ground texel: a dropped sliver shows
  StaticInstance instance;
  instance.model = model;
  instance.T_w_m.translation() = Eigen::Vector3d(kOriginNorth, kOriginEast, 0.0);
  scene->statics.push_back(instance);
  return scene;
}

struct Pose {
  Eigen::Vector3d p_w;
  double roll, pitch, yaw;  // rad
};

// Renders each pose with and without the pixel-centre test; returns the cells the test removed over all poses.
size_t expectIdenticalFrames(const std::shared_ptr<Scene>& scene, const Pose* poses, size_t n, int width,
                             double f) {
  SceneRendererOptions plain_options;
  plain_options.pixel_centre_culling = false;
  SceneRenderer culled(scene, {});
  SceneRenderer plain(scene, plain_options);
  Eigen::Matrix3d R_w_c0;
  R_w_c0 << 0, 0, 1, 1, 0, 0, 0, 1, 0;  // camera z north, x east, y down
  size_t removed = 0;
  for (size_t i = 0; i < n; ++i) {
    SCOPED_TRACE("pose " + std::to_string(i));
    PinholeView view;
    view.width = width;
    view.height = width * 4 / 5;
    view.fx = view.fy = f;
    view.cx = 0.5 * (view.width - 1) + 1.3;
    view.cy = 0.5 * (view.height - 1) - 0.7;
    view.depth = true;
    view.instance_mask = true;
    view.T_w_c.linear() = rotationFromEuler(Eigen::Vector3d(poses[i].roll, poses[i].pitch, poses[i].yaw)) * R_w_c0;
    view.T_w_c.translation() = poses[i].p_w;
    RawFrame a, b;
    culled.render(view, &a);
    const SceneRenderer::DrawStats with = culled.lastDrawStats();
    plain.render(view, &b);
    const SceneRenderer::DrawStats without = plain.lastDrawStats();
    EXPECT_EQ(with.cells_in_frustum, without.cells_in_frustum);
    EXPECT_EQ(without.cells_drawn, without.cells_in_frustum);
    removed += without.cells_drawn - with.cells_drawn;
    size_t differing = 0;
    for (size_t k = 0; k < a.radiance.size(); ++k) {
      differing += a.radiance[k] != b.radiance[k] || a.depth[k] != b.depth[k] || a.instance[k] != b.instance[k];
    }
    EXPECT_EQ(differing, 0u) << "of " << a.radiance.size() << " pixels; cells drawn " << with.cells_drawn << " vs "
                             << without.cells_drawn;
  }
  return removed;
}

TEST(RenderPixelCentreCulling, FarGroundPolesAndRailsRenderBitIdenticalWithoutTheCulledCells) {
  GVINS_REQUIRE_GL();
  const std::shared_ptr<Scene> scene = farGroundScene();
  const Eigen::Vector3d start(kOriginNorth + 2.0, kOriginEast + 1.0, -1.5);
  // Level, pitched, rolled (image rows no longer parallel to the horizon), turned across the grid, higher up.
  const Pose poses[] = {{start, 0.0, 0.0, 0.0},
                        {start + Eigen::Vector3d(100.0, 0.0, 0.0), 0.0, 0.02, 0.0},
                        {start + Eigen::Vector3d(30.0, 0.0, 0.0), 0.03, -0.01, 0.05},
                        {start + Eigen::Vector3d(200.0, -3.0, 0.0), -0.05, 0.0, -0.3},
                        {start + Eigen::Vector3d(10.0, 0.0, -8.5), 0.0, 0.08, 0.2}};
  // The benchmark's lens at 640 and at 1280 pixels wide (fx scales with the width): other rows and columns.
  const size_t removed_640 = expectIdenticalFrames(scene, poses, std::size(poses), 640, 393.5);
  const size_t removed_1280 = expectIdenticalFrames(scene, poses, std::size(poses), 1280, 787.0);
  // The test is not empty: the far ground's cells are mostly removed (thousands over the poses).
  EXPECT_GT(removed_640, 1000u);
  EXPECT_GT(removed_1280, 1000u);
}

TEST(RenderPixelCentreCulling, ShippedCampusRendersBitIdentical) {
  GVINS_REQUIRE_GL();
  auto scene = std::make_shared<Scene>(loadScene(std::string(GVINS_SOURCE_DIR) + "/scenes/campus/scene.yaml"));
  const Pose poses[] = {{{-120.0, 3.5, -1.5}, 0.0, 0.0, 0.0},
                        {{-60.0, -2.0, -1.5}, 0.02, 0.0, 0.6},
                        {{30.0, 5.0, -3.0}, 0.0, -0.05, -1.2},
                        {{0.0, 9.0, -1.6}, 0.0, 0.0, 2.8}};
  // A small image (few pixel centres per cell far away) culls more than the benchmark's: both sizes.
  EXPECT_GT(expectIdenticalFrames(scene, poses, std::size(poses), 200, 120.0), 0u);
  expectIdenticalFrames(scene, poses, std::size(poses), 640, 393.5);
}

}  // namespace
}  // namespace gvins::sim::render
