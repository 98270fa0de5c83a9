// Light zones (the scene's dark tunnels, a per-fragment factor in the shader): a zone darkens exactly what lies
// inside it, by its factor, and leaves everything outside it bit for bit as a scene without the zone renders it
// (also geometry in ground cells the zone does not reach: the markers west of it).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "gvins/simulator/render/scene_renderer.h"
#include "../scenario/require_gl.h"
#include "render_test_scene.h"

namespace gvins::sim::render {
namespace {

TEST(RenderLightZone, DarkensInsideByItsFactorAndNothingOutside) {
  GVINS_REQUIRE_GL();
  const auto dir = testing::freshDir("light_zone");
  const std::filesystem::path plain = testing::writeMarkerScene(dir, 0.6, true, 0.5);
  // The same scene with a zone over the wall east of y = 2 m (factor 0.25, 0.5 m soft edge).
  std::string yaml;
  {
    std::ifstream in(plain);
    yaml.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::filesystem::path zoned = dir / "zoned.yaml";
  testing::writeText(zoned, yaml + "light_zones:\n  - {min: [15, 2, -50], max: [25, 30, 50], factor: 0.25, "
                                   "soft_edge: 0.5}\n");
  const auto scene_plain = std::make_shared<Scene>(loadScene(plain.string()));
  const auto scene_zoned = std::make_shared<Scene>(loadScene(zoned.string()));
  ASSERT_EQ(scene_zoned->light_zones.size(), 1u);

  PinholeView view;
  view.width = 320;
  view.height = 256;
  view.fx = view.fy = 160.0;
  view.cx = 159.5;
  view.cy = 127.5;
  view.T_w_c = testing::lookNorth({0.0, 0.0, 0.0});
  RawFrame a, b;
  SceneRenderer(scene_zoned, {}).render(view, &a);
  SceneRenderer(scene_plain, {}).render(view, &b);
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

}  // namespace
}  // namespace gvins::sim::render
