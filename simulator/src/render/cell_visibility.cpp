#include "cell_visibility.h"

#include <algorithm>
#include <cmath>

namespace gvins::sim::render {

namespace {

// Is there an integer (a pixel centre: pixel u covers [u - 0.5, u + 0.5], rows likewise) in [lo, hi] ∩ [0, n - 1]?
bool holdsPixelCentre(double lo, double hi, int n) {
  return std::ceil(std::max(lo, 0.0)) <= std::floor(std::min(hi, static_cast<double>(n - 1)));
}

}  // namespace

std::optional<BoxImage> boxImage(const PinholeView& view, const Eigen::Matrix3d& R_c_w, const Eigen::Vector3d& t_c_w,
                                 double float_margin, const Eigen::Vector3f& min_w, const Eigen::Vector3f& max_w) {
  BoxImage b;
  b.zmin = 1e300;
  b.umin = b.vmin = 1e300;
  b.umax = b.vmax = -1e300;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p((k & 1) ? max_w.x() : min_w.x(), (k & 2) ? max_w.y() : min_w.y(),
                            (k & 4) ? max_w.z() : min_w.z());
    const Eigen::Vector3d c = R_c_w * p + t_c_w;
    if (c.z() < view.near) return std::nullopt;
    b.zmin = std::min(b.zmin, c.z());
    const double u = view.fx * c.x() / c.z() + view.cx;
    const double v = view.fy * c.y() / c.z() + view.cy;
    b.umin = std::min(b.umin, u);
    b.umax = std::max(b.umax, u);
    b.vmin = std::min(b.vmin, v);
    b.vmax = std::max(b.vmax, v);
  }
  const double margin = float_margin / b.zmin + 1.0 / 64.0;
  b.umin -= margin;
  b.umax += margin;
  b.vmin -= margin;
  b.vmax += margin;
  return b;
}

CellVisibilityTest::CellVisibilityTest(const PinholeView& view, const Eigen::Matrix4d& cam_from_world,
                                       double world_radius, bool pixel_centre_test)
    : view_(view), pixel_centre_test_(pixel_centre_test) {
  R_ = cam_from_world.topLeftCorner<3, 3>();
  t_ = cam_from_world.topRightCorner<3, 1>();
  centre_w_ = -R_.transpose() * t_;
  // Side planes through the camera centre at the outer pixel edges, as n·p_c >= 0 inside.
  const double W = view.width, H = view.height;
  planes_[0] = {view.fx, 0.0, view.cx + 0.5};
  planes_[1] = {-view.fx, 0.0, W - 0.5 - view.cx};
  planes_[2] = {0.0, view.fy, view.cy + 0.5};
  planes_[3] = {0.0, -view.fy, H - 0.5 - view.cy};
  // GL projects a vertex with a float clip-from-world matrix (scene_renderer.cpp), in world coordinates: the rounding
  // of its entries and of the four-term sums is a few float ulps (2^-24 relative) of |m_row| (|p| + |c|), with |p|
  // the vertex's and |c| the camera's distance from the world origin; divided by the clip w (the depth z) and
  // scaled by the viewport, that is (with |m_row| <= 2 f / W + 1 and |NDC| <= 1 in the image)
  //   |du| <= k 2^-24 (|p| + |c|) (f + W) / z  pixels, k ~ 16.
  // k = 64 here (4x that), plus 1/64 px for the rasterizer's 1/256-pixel vertex snapping and the viewport's own
  // rounding: a box is culled only if its image, widened by this, holds no pixel centre.
  const double f = std::max(view.fx, view.fy);
  float_margin_ = 64.0 * std::ldexp(1.0, -24) * (world_radius + centre_w_.norm()) * (f + std::max(W, H));
}

CellVisibility CellVisibilityTest::classify(const Eigen::Vector3f& min_w, const Eigen::Vector3f& max_w) const {
  Eigen::Vector3d corners[8];
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p((k & 1) ? max_w.x() : min_w.x(), (k & 2) ? max_w.y() : min_w.y(),
                            (k & 4) ? max_w.z() : min_w.z());
    corners[k] = R_ * p + t_;
  }
  bool behind = true;
  for (const Eigen::Vector3d& c : corners) behind = behind && c.z() < view_.near;
  if (behind) return CellVisibility::kOutsideFrustum;
  for (const Eigen::Vector3d& n : planes_) {
    bool all_out = true;
    for (const Eigen::Vector3d& c : corners) all_out = all_out && n.dot(c) < 0.0;
    if (all_out) return CellVisibility::kOutsideFrustum;
  }
  if (!pixel_centre_test_) return CellVisibility::kMaybeVisible;
  const std::optional<BoxImage> image = boxImage(view_, R_, t_, float_margin_, min_w, max_w);
  if (!image) return CellVisibility::kMaybeVisible;  // reaches behind the near plane: clipped, draw it
  if (!holdsPixelCentre(image->umin, image->umax, view_.width) ||
      !holdsPixelCentre(image->vmin, image->vmax, view_.height)) {
    return CellVisibility::kNoPixelCentre;
  }
  return CellVisibility::kMaybeVisible;
}

}  // namespace gvins::sim::render
