#pragma once
/// Triangulation of a feature from its keyframe observations with the INS camera poses (IC-GVINS paper
/// §III.C.2): linear least squares over every view (the cross-product DLT on unit bearings), then strict
/// checks: depth in the anchor (first) view inside [min_depth_m, max_depth_m], positive depth and a small
/// reprojection error in every view, else the feature is an outlier.

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gvins/estimator/frontend/frontend_config.h"

namespace gvins {

/// One observation used for triangulation.
struct TriangulationView {
  Eigen::Isometry3d T_w_c = Eigen::Isometry3d::Identity();  ///< camera pose (camera -> w), from the INS
  Eigen::Vector3d bearing = Eigen::Vector3d::UnitZ();       ///< unit bearing of the feature, camera frame
};

enum class TriangulationStatus : uint8_t {
  kOk = 0,
  kLowParallax = 1,       ///< not yet: the parallax anchor -> latest is below triangulation_parallax_px
  kDegenerate = 2,        ///< the linear system has no finite solution
  kDepthOutOfRange = 3,   ///< depth in the anchor view outside [min_depth_m, max_depth_m] (or behind a camera)
  kReprojection = 4,      ///< some view's reprojection error exceeds max_reprojection_px
};

struct Triangulation {
  TriangulationStatus status = TriangulationStatus::kDegenerate;
  Eigen::Vector3d p_w = Eigen::Vector3d::Zero();  ///< landmark in w (m)
  double anchor_depth = 0.0;                       ///< z of the landmark in the anchor camera (m)
  double parallax_px = 0.0;                        ///< rotation-compensated parallax anchor -> latest (px)
  double max_reprojection_px = 0.0;                ///< largest reprojection error over the views (px)
};

/// f * |π(R_cur_ref · b_ref) − π(b_cur)|: the parallax (px, on the normalized plane scaled by the focal
/// length `focal_px`) left after the rotation cur <- ref is compensated. π(x) = (x/z, y/z). Returns +inf when
/// either bearing is not in front of its camera.
double rotationCompensatedParallaxPx(const Eigen::Matrix3d& R_cur_ref, const Eigen::Vector3d& bearing_ref,
                                     const Eigen::Vector3d& bearing_cur, double focal_px);

class Triangulator {
 public:
  /// `focal_px`: mean focal length (fx + fy) / 2 that converts normalized-plane errors to pixels.
  Triangulator(const KeyframeConfig& config, double focal_px);

  /// Triangulates from `views` (at least two; views.front() is the anchor keyframe, views.back() the latest).
  Triangulation triangulate(const std::vector<TriangulationView>& views) const;

 private:
  KeyframeConfig config_;
  double focal_px_;
};

}  // namespace gvins
