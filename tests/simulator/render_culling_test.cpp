// The renderer draws only the static cells inside the view, nearest first (scene_renderer.cpp). Culling must never
// drop a visible surface: a view and a wider view around it (the same camera with a larger sensor) draw different
// sets of cells, yet must agree on the pixels they share. Scene: the shipped campus (11k triangles, ~100 cells).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "gvins/common/rotation.h"
#include "gvins/simulator/render/scene_renderer.h"
#include "../scenario/require_gl.h"

namespace gvins::sim::render {
namespace {

TEST(RenderCulling, AViewAgreesWithTheSameViewCutFromAWiderOne) {
  GVINS_REQUIRE_GL();
  auto scene = std::make_shared<Scene>(loadScene(std::string(GVINS_SOURCE_DIR) + "/scenes/campus/scene.yaml"));
  SceneRenderer renderer(scene, {});
  Eigen::Matrix3d R_w_c0;
  R_w_c0 << 0, 0, 1, 1, 0, 0, 0, 1, 0;  // camera z north, x east, y down
  const struct {
    Eigen::Vector3d p;
    double yaw;
  } poses[] = {{{-120.0, 3.5, -1.5}, 0.0}, {{-60.0, -2.0, -1.5}, 0.6}, {{30.0, 5.0, -3.0}, -1.2}, {{0.0, 9.0, -1.6}, 2.8}};
  for (const auto& pose : poses) {
    SCOPED_TRACE(pose.p.transpose());
    PinholeView narrow;
    narrow.width = 200;
    narrow.height = 160;
    narrow.fx = narrow.fy = 120.0;
    narrow.cx = 99.5;
    narrow.cy = 79.5;
    narrow.T_w_c.linear() = rotationFromEuler(Eigen::Vector3d(0.0, 0.0, pose.yaw)) * R_w_c0;
    narrow.T_w_c.translation() = pose.p;
    PinholeView wide = narrow;  // 3x the sensor: the narrow image is its centre
    wide.width = 600;
    wide.height = 480;
    wide.cx = narrow.cx + 200;
    wide.cy = narrow.cy + 160;
    RawFrame a, b;
    renderer.render(narrow, &a);
    renderer.render(wide, &b);
    size_t differing = 0;
    double sum = 0.0;
    for (int v = 0; v < narrow.height; ++v) {
      for (int u = 0; u < narrow.width; ++u) {
        const int x = a.radiance[static_cast<size_t>(v) * narrow.width + u];
        const int y = b.radiance[static_cast<size_t>(v + 160) * wide.width + u + 200];
        const double d = std::abs(x - y) / 65535.0 * RawFrame::kRadianceRange * 255.0;  // in 8-bit levels at radiance 1
        differing += d > 2.0;
        sum += d;
      }
    }
    const double n = static_cast<double>(narrow.width * narrow.height);
    // Rasterization of the two clip transforms rounds differently at a few edge pixels; a culled visible cell would
    // change whole regions.
    EXPECT_LT(static_cast<double>(differing) / n, 0.01);
    EXPECT_LT(sum / n, 0.2);
  }
}

}  // namespace
}  // namespace gvins::sim::render
