#include "gvins/simulator/render/scene_renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "render_test_scene.h"

namespace gvins::sim::render {
namespace {

// Camera looking north (camera z = NED x), camera x = east, camera y = down.
using testing::lookNorth;

// Weighted centroid of bright pixels in a window around a predicted pixel.
Eigen::Vector2d brightCentroid(const std::vector<uint16_t>& image, int width, int height, const Eigen::Vector2d& guess,
                               int radius, double threshold) {
  double sw = 0, su = 0, sv = 0;
  for (int v = std::max(0, static_cast<int>(guess.y()) - radius); v <= std::min(height - 1, static_cast<int>(guess.y()) + radius); ++v) {
    for (int u = std::max(0, static_cast<int>(guess.x()) - radius); u <= std::min(width - 1, static_cast<int>(guess.x()) + radius); ++u) {
      const double w = std::max(0.0, image[static_cast<size_t>(v) * width + u] - threshold);
      sw += w;
      su += w * u;
      sv += w * v;
    }
  }
  return sw > 0 ? Eigen::Vector2d(su / sw, sv / sw) : Eigen::Vector2d(-1e9, -1e9);
}

TEST(RenderSceneRenderer, MarkersLandWherePinholeProjectionSays) {
  const auto dir = testing::freshDir("pinhole_markers");
  auto scene = std::make_shared<Scene>(loadScene(testing::writeMarkerScene(dir).string()));
  SceneRenderer renderer(scene, {});
  RawFrame frame;
  const Eigen::Isometry3d poses[] = {lookNorth({0, 0, 0}), lookNorth({1.3, -0.7, 0.4}, {0.05, -0.08, 0.1}),
                                     lookNorth({-3.0, 2.0, -1.0}, {-0.1, 0.06, -0.05})};
  for (const Eigen::Isometry3d& T_w_c : poses) {
    PinholeView view;
    view.T_w_c = T_w_c;
    view.width = 320;
    view.height = 256;
    view.fx = 150.3;
    view.fy = 149.1;
    view.cx = 161.2;
    view.cy = 126.7;
    view.depth = true;
    renderer.render(view, &frame);
    int checked = 0;
    for (const Eigen::Vector3d& c : testing::markerCentres()) {
      const Eigen::Vector3d p_c = T_w_c.inverse() * c;
      const Eigen::Vector2d uv(view.fx * p_c.x() / p_c.z() + view.cx, view.fy * p_c.y() / p_c.z() + view.cy);
      if (uv.x() < 5 || uv.y() < 5 || uv.x() > view.width - 6 || uv.y() > view.height - 6) continue;
      // Background: the wall's radiance (0.1 / 4 of 65535) plus a margin.
      const Eigen::Vector2d measured = brightCentroid(frame.radiance, view.width, view.height, uv, 7, 2500.0);
      EXPECT_LT((measured - uv).norm(), 0.1) << "marker " << c.transpose() << " predicted " << uv.transpose();
      ++checked;
    }
    EXPECT_GE(checked, 10);
  }
}

TEST(RenderSceneRenderer, DepthMatchesPlaneGeometry) {
  const auto dir = testing::freshDir("pinhole_depth");
  auto scene = std::make_shared<Scene>(loadScene(testing::writeMarkerScene(dir, 0.6, false).string()));
  SceneRenderer renderer(scene, {});
  PinholeView view;
  view.T_w_c = lookNorth({2.0, 1.0, -0.5}, {0.0, 0.3, 0.2});  // oblique to the wall
  view.width = 160;
  view.height = 128;
  view.fx = view.fy = 100.0;
  view.cx = 79.5;
  view.cy = 63.5;
  view.depth = true;
  RawFrame frame;
  renderer.render(view, &frame);
  // Ray of pixel (u, v) in the camera: (x, y, 1) z; it meets the wall x_w = 20.
  const Eigen::Matrix3d R = view.T_w_c.linear();
  const Eigen::Vector3d t = view.T_w_c.translation();
  int compared = 0;
  for (int v = 0; v < view.height; v += 7) {
    for (int u = 0; u < view.width; u += 7) {
      const Eigen::Vector3d ray((u - view.cx) / view.fx, (v - view.cy) / view.fy, 1.0);
      const double z = (20.0 - t.x()) / (R.row(0).dot(ray));
      const float rendered = frame.depth[static_cast<size_t>(v) * view.width + u];
      EXPECT_NEAR(rendered, z, 1e-3 * z);
      ++compared;
    }
  }
  EXPECT_GT(compared, 300);
}

TEST(RenderSceneRenderer, ImpossibleContextIsAClearError) {
  const auto dir = testing::freshDir("bad_context");
  auto scene = std::make_shared<Scene>(loadScene(testing::writeMarkerScene(dir).string()));
  SceneRendererOptions options;
  options.context.major_version = 9;
  options.context.minor_version = 9;
  for (GlBackend backend : {GlBackend::kOsMesa, GlBackend::kEglSurfaceless}) {
    options.context.backend = backend;
    try {
      SceneRenderer renderer(scene, options);
      FAIL() << "a GL 9.9 context was created";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(glBackendName(backend)), std::string::npos) << message;
      EXPECT_NE(message.find("9.9"), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace gvins::sim::render
