#pragma once
// Which static cells of the world a view can show (scene_renderer.cpp draws only those). Two exact tests on a cell's
// world bounding box, neither of which changes a frame:
//  - outside the frustum: the box lies wholly behind the near plane or wholly outside one side plane;
//  - between pixel centres: the box is in front of the camera but its image covers no pixel centre, so none of its
//    triangles can produce a fragment (GL rasterizes a triangle at the pixel centres it covers, no multisampling
//    here). A 25 m ground cell seen at grazing angle beyond ~200 m spans a fraction of a pixel row: on the
//    generated worlds most of what lies ahead within the 2 km far plane is such cells.

#include <optional>

#include <Eigen/Core>

#include "gvins/simulator/render/scene_renderer.h"

namespace gvins::sim::render {

/// Where a world box's image can reach, for the exact culls: the bounding rectangle of its corners' images (px)
/// widened by GL's rounding (`float_margin` / the nearest depth + 1/64 px of vertex snapping), and that depth.
struct BoxImage {
  double zmin = 0.0;                        ///< nearest corner depth (m)
  double umin = 0.0, umax = 0.0, vmin = 0.0, vmax = 0.0;  ///< widened rectangle (px)
};

/// The box's image when all 8 corners lie in front of the near plane (the image is then the convex hull of the
/// corners' images, no clipping involved, so it lies in their rectangle); nullopt otherwise.
std::optional<BoxImage> boxImage(const PinholeView& view, const Eigen::Matrix3d& R_c_w, const Eigen::Vector3d& t_c_w,
                                 double float_margin, const Eigen::Vector3f& min_w, const Eigen::Vector3f& max_w);

enum class CellVisibility {
  kOutsideFrustum,   ///< behind the near plane or outside a side plane
  kNoPixelCentre,    ///< in front of the camera, but its image box holds no pixel centre
  kMaybeVisible,     ///< may produce fragments: draw it
};

/// The view's camera and image, as the cell tests need them (built once per draw).
class CellVisibilityTest {
 public:
  /// `cam_from_world`: T_c_w as a 4x4 matrix; `world_radius`: the largest |coordinate| (m) of any vertex of the
  /// scene, which bounds GL's float rounding of the clip transform (the pixel margin below).
  CellVisibilityTest(const PinholeView& view, const Eigen::Matrix4d& cam_from_world, double world_radius,
                     bool pixel_centre_test);

  CellVisibility classify(const Eigen::Vector3f& min_w, const Eigen::Vector3f& max_w) const;

  /// Camera centre in the world frame.
  const Eigen::Vector3d& centre() const { return centre_w_; }
  const Eigen::Matrix3d& R_c_w() const { return R_; }
  const Eigen::Vector3d& t_c_w() const { return t_; }
  /// GL's projection error bound (pixels) times the depth (m): divide by a point's depth.
  double floatMargin() const { return float_margin_; }

 private:
  PinholeView view_;
  Eigen::Matrix3d R_;
  Eigen::Vector3d t_;
  Eigen::Vector3d centre_w_;
  Eigen::Vector3d planes_[4];
  double float_margin_ = 0.0;  // pixel margin per metre of depth (divided by the box's nearest depth)
  bool pixel_centre_test_ = true;
};

}  // namespace gvins::sim::render
