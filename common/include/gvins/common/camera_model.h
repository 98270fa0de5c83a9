#pragma once
/// Pinhole camera with radial-tangential ("radtan", Brown-Conrady; the OpenCV / Kalibr `radtan` model) lens
/// distortion, shared by the simulator (which renders images that obey it) and the estimator's front-end (which
/// undistorts with it). One model, one implementation, so the two sides can never disagree.
///
/// Conventions (DESIGN §3): camera frame x right, y down, z forward; pixel (0, 0) is the centre of the top-left
/// pixel, u to the right, v down. A camera-frame point p_c = (X, Y, Z) projects as
///   x = X / Z, y = Y / Z, r² = x² + y²,
///   radial = 1 + k1 r² + k2 r⁴ + k3 r⁶,
///   x_d = x radial + 2 p1 x y + p2 (r² + 2 x²),
///   y_d = y radial + p1 (r² + 2 y²) + 2 p2 x y,
///   u = fx x_d + cx, v = fy y_d + cy.
/// (Brown, "Decentering distortion of lenses", 1966; the coefficient order k1 k2 p1 p2 [k3] is OpenCV's.)

#include <Eigen/Core>

namespace gvins {

/// Intrinsics and distortion of one camera. Pixels for fx, fy, cx, cy; distortion coefficients dimensionless.
struct CameraIntrinsics {
  int width = 640;    ///< image width (pixels)
  int height = 480;   ///< image height (pixels)
  double fx = 400.0;  ///< focal length along u (pixels)
  double fy = 400.0;  ///< focal length along v (pixels)
  double cx = 319.5;  ///< principal point u (pixels, pixel-centre convention)
  double cy = 239.5;  ///< principal point v (pixels)
  double k1 = 0.0;    ///< radial r²
  double k2 = 0.0;    ///< radial r⁴
  double p1 = 0.0;    ///< tangential
  double p2 = 0.0;    ///< tangential
  double k3 = 0.0;    ///< radial r⁶ (optional; 0 for the four-coefficient model)

  /// True when all five distortion coefficients are zero.
  bool isPinhole() const { return k1 == 0.0 && k2 == 0.0 && p1 == 0.0 && p2 == 0.0 && k3 == 0.0; }
  /// Throws InputError (naming `where`, e.g. "sensors.yaml: cam0") for a non-positive size or focal length,
  /// or non-finite values.
  void validate(const char* where) const;
};

/// The pinhole + radtan camera model. Immutable value type; cheap to copy.
class CameraModel {
 public:
  CameraModel() = default;
  /// Validates the intrinsics (throws InputError).
  explicit CameraModel(const CameraIntrinsics& intrinsics);

  const CameraIntrinsics& intrinsics() const { return k_; }
  int width() const { return k_.width; }
  int height() const { return k_.height; }

  /// Projects a camera-frame point p_c (m) to pixel uv. Returns false (uv untouched) if p_c.z() <= 1e-9 m.
  /// The optional Jacobian d_uv_d_p (2x3) is analytic, with respect to p_c.
  /// Does not check that uv lies inside the image: see inImage().
  bool project(const Eigen::Vector3d& p_c, Eigen::Vector2d* uv,
               Eigen::Matrix<double, 2, 3>* d_uv_d_p = nullptr) const;

  /// Unprojects pixel uv to the unit bearing in the camera frame (undistorting iteratively).
  Eigen::Vector3d unproject(const Eigen::Vector2d& uv) const;

  /// Applies the distortion to normalized image coordinates (x, y) = (X/Z, Y/Z); optional 2x2 Jacobian.
  Eigen::Vector2d distortNormalized(const Eigen::Vector2d& xy, Eigen::Matrix2d* d_xyd_d_xy = nullptr) const;
  /// Inverts distortNormalized by Gauss-Newton (converged to 1e-12 in normalized units or 30 iterations).
  /// `converged` (optional) reports whether the tolerance was met.
  Eigen::Vector2d undistortNormalized(const Eigen::Vector2d& xy_distorted, bool* converged = nullptr) const;

  /// Distorted pixel -> the pixel of the same ray in the ideal (distortion-free) pinhole image with the same
  /// fx, fy, cx, cy.
  Eigen::Vector2d undistortPixel(const Eigen::Vector2d& uv, bool* converged = nullptr) const;
  /// Ideal pinhole pixel -> distorted pixel (inverse of undistortPixel).
  Eigen::Vector2d distortPixel(const Eigen::Vector2d& uv_ideal) const;

  /// True if uv lies inside the image area [-0.5, width-0.5] x [-0.5, height-0.5] shrunk by `border` pixels.
  bool inImage(const Eigen::Vector2d& uv, double border = 0.0) const;

 private:
  CameraIntrinsics k_;
};

}  // namespace gvins
