#include "gvins/common/camera_model.h"

#include <cmath>
#include <string>

#include <Eigen/LU>

#include "gvins/common/error.h"

namespace gvins {

void CameraIntrinsics::validate(const char* where) const {
  const std::string w = where;
  if (width <= 0 || height <= 0) throw InputError(w, 0, "width/height", "image size must be positive");
  const double values[] = {fx, fy, cx, cy, k1, k2, p1, p2, k3};
  for (double v : values) {
    if (!std::isfinite(v)) throw InputError(w, 0, "intrinsics", "non-finite intrinsic or distortion value");
  }
  if (fx <= 0.0 || fy <= 0.0) throw InputError(w, 0, "fx/fy", "focal lengths must be positive");
}

CameraModel::CameraModel(const CameraIntrinsics& intrinsics) : k_(intrinsics) { k_.validate("camera intrinsics"); }

Eigen::Vector2d CameraModel::distortNormalized(const Eigen::Vector2d& xy, Eigen::Matrix2d* d_xyd_d_xy) const {
  const double x = xy.x();
  const double y = xy.y();
  const double x2 = x * x;
  const double y2 = y * y;
  const double xy_ = x * y;
  const double r2 = x2 + y2;
  const double radial = 1.0 + r2 * (k_.k1 + r2 * (k_.k2 + r2 * k_.k3));
  const Eigen::Vector2d out(x * radial + 2.0 * k_.p1 * xy_ + k_.p2 * (r2 + 2.0 * x2),
                            y * radial + k_.p1 * (r2 + 2.0 * y2) + 2.0 * k_.p2 * xy_);
  if (d_xyd_d_xy != nullptr) {
    // d radial / d r² = k1 + 2 k2 r² + 3 k3 r⁴; d r²/dx = 2x, d r²/dy = 2y.
    const double dradial_dr2 = k_.k1 + r2 * (2.0 * k_.k2 + 3.0 * k_.k3 * r2);
    const double dradial_dx = 2.0 * x * dradial_dr2;
    const double dradial_dy = 2.0 * y * dradial_dr2;
    (*d_xyd_d_xy)(0, 0) = radial + x * dradial_dx + 2.0 * k_.p1 * y + 6.0 * k_.p2 * x;
    (*d_xyd_d_xy)(0, 1) = x * dradial_dy + 2.0 * k_.p1 * x + 2.0 * k_.p2 * y;
    (*d_xyd_d_xy)(1, 0) = y * dradial_dx + 2.0 * k_.p1 * x + 2.0 * k_.p2 * y;
    (*d_xyd_d_xy)(1, 1) = radial + y * dradial_dy + 6.0 * k_.p1 * y + 2.0 * k_.p2 * x;
  }
  return out;
}

Eigen::Vector2d CameraModel::undistortNormalized(const Eigen::Vector2d& xy_distorted, bool* converged) const {
  if (k_.isPinhole()) {
    if (converged != nullptr) *converged = true;
    return xy_distorted;
  }
  // Gauss-Newton on f(xy) = distort(xy) - xy_distorted, started at the distorted point (distortion is a small
  // perturbation of the identity inside the image for real lenses). A step that would increase the residual is
  // halved, which keeps the iteration stable for strong barrel distortion near the image corners.
  Eigen::Vector2d xy = xy_distorted;
  Eigen::Matrix2d J;
  Eigen::Vector2d residual = distortNormalized(xy, &J) - xy_distorted;
  bool ok = false;
  for (int iteration = 0; iteration < 30; ++iteration) {
    if (residual.norm() < 1e-12) {
      ok = true;
      break;
    }
    const Eigen::Vector2d step = J.fullPivLu().solve(residual);
    double scale = 1.0;
    Eigen::Vector2d candidate = xy - step;
    Eigen::Matrix2d J_candidate;
    Eigen::Vector2d r_candidate = distortNormalized(candidate, &J_candidate) - xy_distorted;
    for (int halving = 0; halving < 10 && r_candidate.norm() > residual.norm(); ++halving) {
      scale *= 0.5;
      candidate = xy - scale * step;
      r_candidate = distortNormalized(candidate, &J_candidate) - xy_distorted;
    }
    xy = candidate;
    J = J_candidate;
    residual = r_candidate;
  }
  if (!ok && residual.norm() < 1e-12) ok = true;
  if (converged != nullptr) *converged = ok;
  return xy;
}

bool CameraModel::project(const Eigen::Vector3d& p_c, Eigen::Vector2d* uv, Eigen::Matrix<double, 2, 3>* d_uv_d_p) const {
  if (p_c.z() <= 1e-9) return false;
  const double inv_z = 1.0 / p_c.z();
  const Eigen::Vector2d xy(p_c.x() * inv_z, p_c.y() * inv_z);
  Eigen::Matrix2d d_xyd_d_xy;
  const Eigen::Vector2d xyd = distortNormalized(xy, d_uv_d_p != nullptr ? &d_xyd_d_xy : nullptr);
  *uv = Eigen::Vector2d(k_.fx * xyd.x() + k_.cx, k_.fy * xyd.y() + k_.cy);
  if (d_uv_d_p != nullptr) {
    Eigen::Matrix<double, 2, 3> d_xy_d_p;
    d_xy_d_p << inv_z, 0.0, -xy.x() * inv_z, 0.0, inv_z, -xy.y() * inv_z;
    Eigen::Matrix2d K = Eigen::Matrix2d::Zero();
    K(0, 0) = k_.fx;
    K(1, 1) = k_.fy;
    *d_uv_d_p = K * d_xyd_d_xy * d_xy_d_p;
  }
  return true;
}

Eigen::Vector3d CameraModel::unproject(const Eigen::Vector2d& uv) const {
  const Eigen::Vector2d xyd((uv.x() - k_.cx) / k_.fx, (uv.y() - k_.cy) / k_.fy);
  const Eigen::Vector2d xy = undistortNormalized(xyd);
  return Eigen::Vector3d(xy.x(), xy.y(), 1.0).normalized();
}

Eigen::Vector2d CameraModel::undistortPixel(const Eigen::Vector2d& uv, bool* converged) const {
  const Eigen::Vector2d xyd((uv.x() - k_.cx) / k_.fx, (uv.y() - k_.cy) / k_.fy);
  const Eigen::Vector2d xy = undistortNormalized(xyd, converged);
  return Eigen::Vector2d(k_.fx * xy.x() + k_.cx, k_.fy * xy.y() + k_.cy);
}

Eigen::Vector2d CameraModel::distortPixel(const Eigen::Vector2d& uv_ideal) const {
  const Eigen::Vector2d xy((uv_ideal.x() - k_.cx) / k_.fx, (uv_ideal.y() - k_.cy) / k_.fy);
  const Eigen::Vector2d xyd = distortNormalized(xy);
  return Eigen::Vector2d(k_.fx * xyd.x() + k_.cx, k_.fy * xyd.y() + k_.cy);
}

bool CameraModel::inImage(const Eigen::Vector2d& uv, double border) const {
  // Pixel centres run from 0 to width-1; the image area extends half a pixel beyond them.
  return uv.x() >= -0.5 + border && uv.y() >= -0.5 + border && uv.x() <= k_.width - 0.5 - border &&
         uv.y() <= k_.height - 0.5 - border;
}

}  // namespace gvins
