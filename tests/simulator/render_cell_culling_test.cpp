// The renderer skips static cells whose image holds no pixel centre (cell_visibility.h) and cells wholly hidden
// behind large triangles (occlusion_buffer.h): neither can change a pixel, so the frames must be bit for bit those
// of the renderer without these tests — radiance, depth and instance ids. The scenes make the test bite: a long
// ground grid far from the world origin (float rounding of the clip transform at large coordinates) seen at grazing
// angles out to the far plane, thin far poles (less than a pixel wide) and thin far rails (less than a pixel high)
// whose cells straddle pixel centres, rows of tall blocks with gaps and a low wall across (ground and poles just
// visible through the gaps and over the wall), and the shipped campus. A cull that dropped a cell covering even one
// pixel centre changes that pixel (the ground is textured, the sky darker than any lit texel), so an error in a
// rule, a margin or the pixel-centre convention fails here. Each culling is checked alone and both together.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <utility>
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
  // Four materials, so ground, small things, plates and blocks are batched into cells of their own as in a real world.
  auto model = std::make_shared<Model>();
  for (int m = 0; m < 4; ++m) {
    auto texture = std::make_shared<TextureImage>();
    texture->width = texture->height = 64;
    texture->pixels.resize(64 * 64);
    for (int y = 0; y < 64; ++y) {
      for (int x = 0; x < 64; ++x) {
        texture->pixels[static_cast<size_t>(y) * 64 + x] = ((x / (8 >> (m % 3)) + y / 8) % 2) ? 230 : 90 + 30 * m;
      }
    }
    model->materials.push_back({texture, 0.8f});
  }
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
  things.material = 1;
  model->meshes.push_back(std::move(things));
  MeshGeometry plates;  // 2 m plates 2 cm thick, 0.3 m in front of the east blocks' faces
  MeshGeometry blocks;  // 24 m long, 8-20 m tall, 10 m gaps, 6 m deep, from 12 m beside the line; a 3 m wall at 700 m
  for (float x = 20.0f; x < 900.0f; x += 34.0f) {
    const float h = 8.0f + std::fmod(x * 0.37f, 12.0f);
    addBox({x, 12.0f, -h}, {x + 24.0f, 18.0f, 0.0f}, &blocks);
    addBox({x + 9.0f, -20.0f, -h}, {x + 33.0f, -14.0f, 0.0f}, &blocks);
    addBox({x + 5.0f, 11.68f, -4.0f}, {x + 7.0f, 11.7f, -2.0f}, &plates);
  }
  plates.material = 3;
  model->meshes.push_back(std::move(plates));
  blocks.material = 2;
  addBox({700.0f, -60.0f, -3.0f}, {701.0f, 60.0f, 0.0f}, &blocks);
  model->meshes.push_back(std::move(blocks));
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

struct Removed {
  size_t no_pixel_centre = 0;  // cells
  size_t hidden = 0;
};

// Renders each pose with the given culling and with none; returns the cells the culling removed over all poses.
Removed expectIdenticalFrames(const std::shared_ptr<Scene>& scene, const Pose* poses, size_t n, int width, double f,
                              bool pixel_centre, bool occlusion) {
  SCOPED_TRACE(std::string("pixel centre culling ") + (pixel_centre ? "on" : "off") + ", occlusion culling " +
               (occlusion ? "on" : "off") + ", width " + std::to_string(width));
  SceneRendererOptions options, plain_options;
  options.pixel_centre_culling = pixel_centre;
  options.occlusion_culling = occlusion;
  plain_options.pixel_centre_culling = false;
  plain_options.occlusion_culling = false;
  SceneRenderer culled(scene, options);
  SceneRenderer plain(scene, plain_options);
  Eigen::Matrix3d R_w_c0;
  R_w_c0 << 0, 0, 1, 1, 0, 0, 0, 1, 0;  // camera z north, x east, y down
  Removed removed;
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
    removed.hidden += with.cells_hidden;
    removed.no_pixel_centre += with.cells_in_frustum - with.cells_hidden - with.cells_drawn;
    size_t differing = 0;
    for (size_t k = 0; k < a.radiance.size(); ++k) {
      differing += a.radiance[k] != b.radiance[k] || a.depth[k] != b.depth[k] || a.instance[k] != b.instance[k];
    }
    EXPECT_EQ(differing, 0u) << "of " << a.radiance.size() << " pixels; cells drawn " << with.cells_drawn << " vs "
                             << without.cells_drawn;
  }
  return removed;
}

TEST(RenderCellCulling, FarGroundPolesRailsAndBlocksRenderBitIdenticalWithoutTheCulledCells) {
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
  for (const auto& [width, f] : {std::pair{640, 393.5}, std::pair{1280, 787.0}}) {
    const Removed pixel = expectIdenticalFrames(scene, poses, std::size(poses), width, f, true, false);
    const Removed occlusion = expectIdenticalFrames(scene, poses, std::size(poses), width, f, false, true);
    const Removed both = expectIdenticalFrames(scene, poses, std::size(poses), width, f, true, true);
    // The test is not empty: each culling removes hundreds of cells over the poses.
    EXPECT_GT(pixel.no_pixel_centre, 1000u);
    EXPECT_EQ(pixel.hidden, 0u);
    EXPECT_GT(occlusion.hidden, 200u);
    EXPECT_EQ(occlusion.no_pixel_centre, 0u);
    EXPECT_GT(both.no_pixel_centre, 500u);
    EXPECT_GT(both.hidden, 100u);
  }
}

TEST(RenderCellCulling, ShippedCampusRendersBitIdentical) {
  GVINS_REQUIRE_GL();
  auto scene = std::make_shared<Scene>(loadScene(std::string(GVINS_SOURCE_DIR) + "/scenes/campus/scene.yaml"));
  const Pose poses[] = {{{-120.0, 3.5, -1.5}, 0.0, 0.0, 0.0},
                        {{-60.0, -2.0, -1.5}, 0.02, 0.0, 0.6},
                        {{30.0, 5.0, -3.0}, 0.0, -0.05, -1.2},
                        {{0.0, 9.0, -1.6}, 0.0, 0.0, 2.8}};
  // A small image (few pixel centres per cell far away) culls more than the benchmark's: both sizes.
  const Removed small = expectIdenticalFrames(scene, poses, std::size(poses), 200, 120.0, true, true);
  EXPECT_GT(small.no_pixel_centre, 0u);
  EXPECT_GT(small.hidden, 0u);
  expectIdenticalFrames(scene, poses, std::size(poses), 640, 393.5, true, true);
}

}  // namespace
}  // namespace gvins::sim::render
