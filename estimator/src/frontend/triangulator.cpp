#include "gvins/estimator/frontend/triangulator.h"

#include <cmath>
#include <limits>

#include <Eigen/SVD>

#include "gvins/common/error.h"

namespace gvins {

double rotationCompensatedParallaxPx(const Eigen::Matrix3d& R_cur_ref, const Eigen::Vector3d& bearing_ref,
                                     const Eigen::Vector3d& bearing_cur, double focal_px) {
  const Eigen::Vector3d rotated = R_cur_ref * bearing_ref;
  if (rotated.z() <= 1e-9 || bearing_cur.z() <= 1e-9) return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d a = rotated.head<2>() / rotated.z();
  const Eigen::Vector2d b = bearing_cur.head<2>() / bearing_cur.z();
  return focal_px * (a - b).norm();
}

Triangulator::Triangulator(const KeyframeConfig& config, double focal_px) : config_(config), focal_px_(focal_px) {
  config_.validate();
  GVINS_ASSERT(focal_px > 0.0, "focal length must be positive");
}

Triangulation Triangulator::triangulate(const std::vector<TriangulationView>& views) const {
  GVINS_ASSERT(views.size() >= 2, "triangulation needs two views");
  Triangulation out;
  const TriangulationView& anchor = views.front();
  const TriangulationView& latest = views.back();
  const Eigen::Matrix3d R_latest_anchor = latest.T_w_c.linear().transpose() * anchor.T_w_c.linear();
  out.parallax_px = rotationCompensatedParallaxPx(R_latest_anchor, anchor.bearing, latest.bearing, focal_px_);
  if (!(out.parallax_px >= config_.triangulation_parallax_px)) {
    out.status = std::isinf(out.parallax_px) ? TriangulationStatus::kDepthOutOfRange : TriangulationStatus::kLowParallax;
    return out;
  }

  // [b]x (R_c_w X + t_c_w) = 0 for every view; the 3 rows per view have rank 2. Homogeneous X, SVD.
  Eigen::Matrix<double, Eigen::Dynamic, 4> A(3 * static_cast<Eigen::Index>(views.size()), 4);
  for (size_t i = 0; i < views.size(); ++i) {
    const Eigen::Isometry3d T_c_w = views[i].T_w_c.inverse();
    Eigen::Matrix<double, 3, 4> P;
    P.leftCols<3>() = T_c_w.linear();
    P.col(3) = T_c_w.translation();
    const Eigen::Vector3d& b = views[i].bearing;
    Eigen::Matrix3d bx;
    bx << 0, -b.z(), b.y(), b.z(), 0, -b.x(), -b.y(), b.x(), 0;
    A.middleRows<3>(3 * static_cast<Eigen::Index>(i)) = bx * P;
  }
  const Eigen::JacobiSVD<Eigen::Matrix<double, Eigen::Dynamic, 4>> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector4d X = svd.matrixV().col(3);
  if (std::abs(X(3)) < 1e-12 * X.head<3>().norm() || !X.allFinite()) {
    out.status = TriangulationStatus::kDegenerate;
    return out;
  }
  out.p_w = X.head<3>() / X(3);

  out.anchor_depth = (anchor.T_w_c.inverse() * out.p_w).z();
  if (!(out.anchor_depth >= config_.min_depth_m && out.anchor_depth <= config_.max_depth_m)) {
    out.status = TriangulationStatus::kDepthOutOfRange;
    return out;
  }
  for (const TriangulationView& v : views) {
    const Eigen::Vector3d p_c = v.T_w_c.inverse() * out.p_w;
    if (p_c.z() <= 1e-9 || v.bearing.z() <= 1e-9) {
      out.status = TriangulationStatus::kDepthOutOfRange;
      return out;
    }
    const Eigen::Vector2d e = p_c.head<2>() / p_c.z() - v.bearing.head<2>() / v.bearing.z();
    out.max_reprojection_px = std::max(out.max_reprojection_px, focal_px_ * e.norm());
  }
  out.status = out.max_reprojection_px <= config_.max_reprojection_px ? TriangulationStatus::kOk
                                                                        : TriangulationStatus::kReprojection;
  return out;
}

}  // namespace gvins
