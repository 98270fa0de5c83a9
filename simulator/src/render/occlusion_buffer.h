#pragma once
// Conservative occlusion culling of the static cells (scene_renderer.cpp), exact: a cell is skipped only if every
// pixel centre its image could cover already holds a fragment of a drawn surface nearer than the whole cell, so
// the frames do not change. The large triangles of the world (building and wall faces, `kMinOccluderArea`) are
// rasterized per view into a coarse grid of tiles of the image: a tile takes the farthest depth (camera z) of a
// triangle that covers all its pixel centres, the nearest such over the triangles. A cell whose image rectangle
// lies only on tiles nearer than its nearest corner (with the depth buffer's resolution as margin) is hidden.
//
// Why that is exact: a culled cell's fragment at a pixel centre p lies in some tile whose value comes from a
// triangle T covering p nearer than the cell. T's own cell is not culled — its rectangle contains that tile and
// its nearest corner is no farther than T — so T is drawn and wins the depth test at p (GL_LESS, any draw order).

#include <vector>

#include <Eigen/Core>

#include "gvins/simulator/render/scene_renderer.h"

namespace gvins::sim::render {

/// Triangles of at least this area (m²) in batches with height are occluders: building faces, walls, a tunnel's
/// sides. The shipped scenes' and the generated worlds' small things (posts, fences, cars, trees) are not.
constexpr double kMinOccluderArea = 4.0;

class OcclusionBuffer {
 public:
  /// `float_margin`: pixel error of GL's projection per metre of depth (cell_visibility.h), divided by the depth.
  OcclusionBuffer(const PinholeView& view, const Eigen::Matrix3d& R_c_w, const Eigen::Vector3d& t_c_w,
                  double float_margin);

  /// Adds the triangle (world frame) if it lies wholly between the near and far planes.
  void addOccluder(const Eigen::Vector3f& a_w, const Eigen::Vector3f& b_w, const Eigen::Vector3f& c_w);

  /// Is the box (world frame) hidden behind the occluders added so far? False whenever unsure (a corner in front
  /// of the near plane, the image reaching outside the tiles' cover).
  bool hidden(const Eigen::Vector3f& min_w, const Eigen::Vector3f& max_w) const;

 private:
  double depthMargin(double z) const;

  PinholeView view_;
  Eigen::Matrix3d R_;
  Eigen::Vector3d t_;
  double float_margin_;
  int tile_ = 8;      // pixels per tile edge
  int tiles_x_ = 0, tiles_y_ = 0;
  std::vector<float> depth_;  // per tile: camera z (m) behind which everything is hidden; +inf: nothing known
};

}  // namespace gvins::sim::render
