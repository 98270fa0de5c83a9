// Light zones (the scene's dark tunnels, a per-fragment factor in the shader): a zone darkens exactly what lies
// inside it, by its factor, and leaves everything outside it bit for bit as a scene without the zone renders it
// (also geometry in ground cells the zone does not reach: the markers west of it).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "gvins/common/error.h"
#include "gvins/simulator/render/scene_renderer.h"
#include "../scenario/require_gl.h"
#include "render_test_scene.h"

namespace gvins::sim::render {
namespace {

/// The marker scene (wall at x = 20 m) rendered looking north from the origin, once plain and once with
/// `zones_yaml` (a light_zones: list) appended to its scene file.
struct ZonedRender {
  std::shared_ptr<Scene> zoned_scene;
  PinholeView view;
  RawFrame zoned, plain;
};

ZonedRender renderWithAndWithoutZones(const std::string& name, const std::string& zones_yaml) {
  const auto dir = testing::freshDir(name);
  const std::filesystem::path plain = testing::writeMarkerScene(dir, 0.6, true, 0.5);
  std::string yaml;
  {
    std::ifstream in(plain);
    yaml.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::filesystem::path zoned = dir / "zoned.yaml";
  testing::writeText(zoned, yaml + zones_yaml);
  ZonedRender r;
  r.zoned_scene = std::make_shared<Scene>(loadScene(zoned.string()));
  r.view.width = 320;
  r.view.height = 256;
  r.view.fx = r.view.fy = 160.0;
  r.view.cx = 159.5;
  r.view.cy = 127.5;
  r.view.T_w_c = testing::lookNorth({0.0, 0.0, 0.0});
  SceneRenderer(r.zoned_scene, {}).render(r.view, &r.zoned);
  SceneRenderer(std::make_shared<Scene>(loadScene(plain.string())), {}).render(r.view, &r.plain);
  return r;
}

TEST(RenderLightZone, DarkensInsideByItsFactorAndNothingOutside) {
  GVINS_REQUIRE_GL();
  // A zone over the wall east of y = 2 m (factor 0.25, 0.5 m soft edge).
  const ZonedRender r = renderWithAndWithoutZones(
      "light_zone", "light_zones:\n  - {min: [15, 2, -50], max: [25, 30, 50], factor: 0.25, soft_edge: 0.5}\n");
  ASSERT_EQ(r.zoned_scene->light_zones.size(), 1u);
  const PinholeView& view = r.view;
  const RawFrame &a = r.zoned, &b = r.plain;
  ASSERT_EQ(a.radiance.size(), b.radiance.size());

  // Column u sees the wall (x = 20 m; markers 0.1 m in front) at east y = (u - cx) / fx * 20.
  size_t outside = 0, inside = 0, lit = 0;
  for (int v = 40; v < 216; ++v) {
    for (int u = 0; u < view.width; ++u) {
      const size_t i = static_cast<size_t>(v) * view.width + u;
      const double y_east = (u - view.cx) / view.fx * 20.0;
      if (y_east < 1.8) {  // west of the zone: untouched
        EXPECT_EQ(a.radiance[i], b.radiance[i]) << "u " << u << " v " << v;
        ++outside;
      } else if (y_east > 2.8) {  // inside, past the soft edge: factor 0.25 (one R16 step of rounding)
        EXPECT_NEAR(a.radiance[i], 0.25 * b.radiance[i], 1.0) << "u " << u << " v " << v;
        ++inside;
      }
      lit += b.radiance[i] > 1000;
    }
  }
  EXPECT_GT(outside, 20000u);
  EXPECT_GT(inside, 10000u);
  EXPECT_GT(lit, 40000u);  // the wall is lit: the comparison is not of black against black
}

// Segment zones (a generated tunnel's chain, scene.h): the shader darkens each wall pixel by segmentZonesFactor at the
// point it sees, and two overlapping zones give the darkest one's factor, not its square (a chain's joints).
TEST(RenderLightZone, SegmentZonesDarkenAsTheirReferenceAndDoNotCompound) {
  GVINS_REQUIRE_GL();
  // Along the wall (x = 20) from y = -30 to 5, and one crossing it obliquely at y = 5 (covering y = 2.8..7.2):
  // the two overlap over y = 2.8..5.
  const ZonedRender r = renderWithAndWithoutZones(
      "segment_zone",
      "light_zones:\n"
      "  - {from: [20, -30], to: [20, 5], half_width: 3, z: [-50, 50], factor: 0.25, soft_edge: 0.5}\n"
      "  - {from: [10, 0], to: [30, 10], half_width: 2, z: [-50, 50], factor: 0.25, soft_edge: 0.5}\n");
  ASSERT_EQ(r.zoned_scene->segment_zones.size(), 2u);
  ASSERT_TRUE(r.zoned_scene->light_zones.empty());
  const PinholeView& view = r.view;
  const RawFrame &a = r.zoned, &b = r.plain;
  ASSERT_EQ(a.radiance.size(), b.radiance.size());
  const std::vector<SegmentZone>& zones = r.zoned_scene->segment_zones;
  size_t lit = 0, dark = 0, overlap = 0;
  for (int v = 40; v < 216; ++v) {
    for (int u = 0; u < view.width; ++u) {
      const size_t i = static_cast<size_t>(v) * view.width + u;
      // The wall point column u, row v sees (x = 20 m, markers 0.1 m in front); only where the factor is the same
      // 0.3 m around it (off the soft edges: a pixel spans 0.125 m there).
      const Eigen::Vector3d p(19.95, (u - view.cx) / view.fx * 20.0, (v - view.cy) / view.fy * 20.0);
      const double f = segmentZonesFactor(zones, p);
      if (segmentZonesFactor(zones, p + Eigen::Vector3d(0, 0.3, 0)) != f ||
          segmentZonesFactor(zones, p - Eigen::Vector3d(0, 0.3, 0)) != f) {
        continue;
      }
      if (f == 1.0) {
        EXPECT_EQ(a.radiance[i], b.radiance[i]) << "u " << u << " v " << v;
        ++lit;
      } else {
        ASSERT_DOUBLE_EQ(f, 0.25);
        EXPECT_NEAR(a.radiance[i], 0.25 * b.radiance[i], 1.0) << "u " << u << " v " << v;
        ++dark;
        overlap += p.y() > 3.1 && p.y() < 4.6;
      }
    }
  }
  EXPECT_GT(lit, 10000u);
  EXPECT_GT(dark, 20000u);
  EXPECT_GT(overlap, 1000u);  // in both zones: 0.25, not 0.0625
}

TEST(RenderLightZone, SegmentZoneErrorsNameFileLineAndKey) {
  const auto dir = testing::freshDir("segment_zone_errors");
  const std::filesystem::path plain = testing::writeMarkerScene(dir, 0.6, true, 0.5);
  std::string yaml;
  {
    std::ifstream in(plain);
    yaml.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::filesystem::path bad = dir / "bad.yaml";
  testing::writeText(bad, yaml + "light_zones:\n  - {from: [20, 0], to: [20, 0], half_width: 3, z: [-5, 5], factor: 0.25}\n");
  try {
    loadScene(bad.string());
    FAIL() << "a zero-length segment zone was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("light_zones[0]"), std::string::npos) << m;
    EXPECT_NE(m.find("from and to must differ"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace gvins::sim::render
