#include "occlusion_buffer.h"

#include "cell_visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gvins::sim::render {

OcclusionBuffer::OcclusionBuffer(const PinholeView& view, const Eigen::Matrix3d& R_c_w, const Eigen::Vector3d& t_c_w,
                                 double float_margin)
    : view_(view), R_(R_c_w), t_(t_c_w), float_margin_(float_margin) {
  // About 64 tiles across whatever the size: fine enough to follow building outlines, coarse enough that a frame's
  // occluders cost well under a millisecond.
  tile_ = std::max(4, (view.width + 63) / 64);
  tiles_x_ = (view.width + tile_ - 1) / tile_;
  tiles_y_ = (view.height + tile_ - 1) / tile_;
  depth_.assign(static_cast<size_t>(tiles_x_) * tiles_y_, std::numeric_limits<float>::infinity());
}

double OcclusionBuffer::depthMargin(double z) const {
  // One step of the 24-bit depth buffer at camera depth z is 2^-24 (f - n) z² / (f n) (window depth is affine in
  // 1/z); 8 steps, plus 1e-4 relative for float interpolation and this file's own arithmetic, plus 1 mm.
  const double n = view_.near, f = view_.far;
  return 8.0 * std::ldexp(1.0, -24) * (f - n) * z * z / (f * n) + 1e-4 * z + 1e-3;
}

void OcclusionBuffer::addOccluder(const Eigen::Vector3f& a_w, const Eigen::Vector3f& b_w, const Eigen::Vector3f& c_w) {
  const Eigen::Vector3d P[3] = {R_ * a_w.cast<double>() + t_, R_ * b_w.cast<double>() + t_,
                                R_ * c_w.cast<double>() + t_};
  double zmin = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : P) {
    // Only triangles GL draws whole: no near or far clipping to reason about.
    if (p.z() < view_.near || p.z() > 0.999 * view_.far) return;
    zmin = std::min(zmin, p.z());
  }
  Eigen::Vector2d q[3];
  for (int i = 0; i < 3; ++i) {
    q[i] = {view_.fx * P[i].x() / P[i].z() + view_.cx, view_.fy * P[i].y() / P[i].z() + view_.cy};
  }
  const double area2 = (q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[1] - q[0]).y() * (q[2] - q[0]).x();
  if (std::abs(area2) < 2.0) return;  // under a pixel in the image, or seen edge-on
  const double sign = area2 > 0.0 ? 1.0 : -1.0;
  // Edge lines as a·u + b·v + c = signed distance in pixels, positive inside.
  double edge[3][3];
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d& s = q[i];
    const Eigen::Vector2d d = q[(i + 1) % 3] - s;
    const double len = d.norm();
    edge[i][0] = -sign * d.y() / len;
    edge[i][1] = sign * d.x() / len;
    edge[i][2] = -(edge[i][0] * s.x() + edge[i][1] * s.y());
  }
  // A pixel centre counts as covered only this far inside every edge: GL's projection of the vertices may differ
  // from this one by that much (cell_visibility.h).
  const double inset = float_margin_ / zmin + 1.0 / 64.0;
  // Depth along the ray of pixel (u, v): the triangle's plane n·X = d with X = z ((u - cx) / fx, (v - cy) / fy, 1).
  const Eigen::Vector3d normal = (P[1] - P[0]).cross(P[2] - P[0]);
  const double d = normal.dot(P[0]);
  const double umin = std::min({q[0].x(), q[1].x(), q[2].x()}), umax = std::max({q[0].x(), q[1].x(), q[2].x()});
  const double vmin = std::min({q[0].y(), q[1].y(), q[2].y()}), vmax = std::max({q[0].y(), q[1].y(), q[2].y()});
  const int tx0 = std::max(0, static_cast<int>(std::floor(umin / tile_)));
  const int tx1 = std::min(tiles_x_ - 1, static_cast<int>(std::floor(umax / tile_)));
  const int ty0 = std::max(0, static_cast<int>(std::floor(vmin / tile_)));
  const int ty1 = std::min(tiles_y_ - 1, static_cast<int>(std::floor(vmax / tile_)));
  for (int ty = ty0; ty <= ty1; ++ty) {
    const double v0 = ty * tile_, v1 = std::min(ty * tile_ + tile_ - 1, view_.height - 1);
    for (int tx = tx0; tx <= tx1; ++tx) {
      const double u0 = tx * tile_, u1 = std::min(tx * tile_ + tile_ - 1, view_.width - 1);
      // The tile's pixel centres lie in the rectangle of its four corner centres: covered if those are (convexity).
      const double corners[4][2] = {{u0, v0}, {u1, v0}, {u0, v1}, {u1, v1}};
      bool covered = true;
      double zmax = 0.0;
      for (const auto& c : corners) {
        for (const auto& e : edge) covered = covered && e[0] * c[0] + e[1] * c[1] + e[2] >= inset;
        if (!covered) break;
        const double denom = normal.dot(Eigen::Vector3d((c[0] - view_.cx) / view_.fx, (c[1] - view_.cy) / view_.fy, 1.0));
        const double z = d / denom;
        // 1/z is affine over the image on a plane: the farthest point over the tile is one of its corners.
        if (!(z > 0.0)) covered = false;
        zmax = std::max(zmax, z);
      }
      if (!covered) continue;
      float& slot = depth_[static_cast<size_t>(ty) * tiles_x_ + tx];
      slot = std::min(slot, static_cast<float>(zmax * (1.0 + 1e-6)));  // rounded up: never nearer than it is
    }
  }
}

bool OcclusionBuffer::hidden(const Eigen::Vector3f& min_w, const Eigen::Vector3f& max_w) const {
  // The pixel centres the box's image may cover (its corners' rectangle, widened by GL's rounding).
  const std::optional<BoxImage> image = boxImage(view_, R_, t_, float_margin_, min_w, max_w);
  if (!image) return false;
  const double zmin = image->zmin;
  const double u_lo = std::ceil(std::max(image->umin, 0.0)), u_hi = std::floor(std::min(image->umax, view_.width - 1.0));
  const double v_lo = std::ceil(std::max(image->vmin, 0.0)), v_hi = std::floor(std::min(image->vmax, view_.height - 1.0));
  if (u_lo > u_hi || v_lo > v_hi) return false;  // no pixel centre: the pixel-centre test's business
  const int tx0 = static_cast<int>(u_lo) / tile_, tx1 = static_cast<int>(u_hi) / tile_;
  const int ty0 = static_cast<int>(v_lo) / tile_, ty1 = static_cast<int>(v_hi) / tile_;
  for (int ty = ty0; ty <= ty1; ++ty) {
    for (int tx = tx0; tx <= tx1; ++tx) {
      const double occluder = depth_[static_cast<size_t>(ty) * tiles_x_ + tx];
      if (!(occluder + depthMargin(occluder) < zmin)) return false;  // +inf (nothing there) never hides
    }
  }
  return true;
}

}  // namespace gvins::sim::render
