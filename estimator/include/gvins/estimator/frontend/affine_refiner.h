#pragma once
/// Drift-free feature tracks: every frame, a track found by frame-to-frame LK is re-aligned at full resolution
/// against the reference patch taken where the feature was first detected, with an affine warp and a
/// photometric gain/bias, and its appearance is monitored (the residual after alignment):
///  - Shi & Tomasi, "Good Features to Track", CVPR 1994: affine model against the first frame, dissimilarity
///    (residual after affine alignment) to reject features whose appearance no longer matches (occlusion,
///    T-junctions of surfaces at different depths, sliding tracks).
///  - Baker & Matthews, "Lucas-Kanade 20 Years On: A Unifying Framework", IJCV 2004: inverse-compositional
///    Gauss-Newton (template gradients, steepest-descent images and Hessian computed once per feature), and the
///    "project out" treatment of linear appearance variation (Hager & Belhumeur 1998; Baker & Matthews part 3):
///    the gain/bias subspace span{T, 1} is projected out of the steepest-descent images, so the geometric update
///    needs no per-iteration Hessian and the gain/bias follow in closed form.
///
/// Warp: a template pixel at offset x (px, relative to the sub-pixel detection point x0) maps to y = A x + t in
/// the current image; t is therefore where the 3-D point seen at x0 is now (the drift-free track position).

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "gvins/estimator/frontend/frontend_config.h"

namespace gvins {

/// Affine warp from template offsets (px, relative to the detection point) to current-image pixels (px).
struct AffineWarp {
  Eigen::Matrix2d A = Eigen::Matrix2d::Identity();  ///< linear part (scale, rotation, shear)
  Eigen::Vector2d t = Eigen::Vector2d::Zero();      ///< image of the detection point (px)
};

/// The reference appearance of one feature with everything inverse-compositional Gauss-Newton precomputes.
/// Immutable once made (shared by the copies of a track).
struct AffineTemplate {
  int half = 0;                       ///< window half side (px): window = 2 half + 1
  Eigen::Vector2f origin;             ///< template offset of the window's first pixel (px, relative to x0)
  std::vector<float> centred;         ///< T - mean(T), row-major, (2 half + 1)^2 values
  double centred_norm2 = 0.0;         ///< sum of centred^2
  double mean = 0.0;                  ///< mean(T) (gray levels)
  /// Per-pixel variances (gray levels^2) of the image noise where the template was taken and of the texture
  /// under it (the window's variance minus the noise): a perfect match correlates with the template only as far
  /// as both patches' noise allows (AffineRefiner::refine).
  double noise_var = 0.0;
  double signal_var = 0.0;
  /// Row k = H'^-1 SD'^T: the Gauss-Newton update is sum_x G(x) r(x). 6 values per pixel, row-major pixels:
  /// d(a11-1), d(a12), d(a21), d(a22-1), d(tx), d(ty) (SD' = steepest descent with span{T, 1} projected out).
  std::vector<float> update;
};

/// Why a refinement succeeded or failed.
enum class RefineStatus : uint8_t {
  kOk = 0,           ///< aligned, appearance and warp within limits
  kOutside = 1,      ///< the warped window does not fit in the image at the start: not refined (kept as is)
  kDiverged = 2,     ///< left the image, or no convergence (reject)
  kDissimilar = 3,   ///< residual after alignment too large, or gain out of range (reject)
  kDegenerate = 4,   ///< scale / anisotropy of A out of range (reject)
  kShifted = 5,      ///< moved farther than max_shift_px from the initial translation (reject)
};

/// Outcome of one refinement.
struct RefineResult {
  RefineStatus status = RefineStatus::kDiverged;
  AffineWarp warp;             ///< final warp (the initial one when kOutside)
  /// sqrt(1 - rho^2), rho = correlation of template and aligned patch (0 = equal); with account_for_noise, rho
  /// divided by the correlation of a perfect match under the two patches' noise (capped at 1).
  double dissimilarity = 1.0;
  double gain = 1.0;           ///< I ~ gain T + bias over the window
  double bias = 0.0;           ///< (gray levels)
  int iterations = 0;
  bool rejected() const { return status != RefineStatus::kOk && status != RefineStatus::kOutside; }
};

class AffineRefiner {
 public:
  explicit AffineRefiner(const RefineConfig& config);

  /// The template of the 8-bit gray `image` around the sub-pixel point x0 (px). Null when the window (plus one
  /// pixel for the gradients) does not fit in the image or the patch has too little texture for the affine
  /// model (ill-conditioned Hessian). `noise_sigma` (gray levels; estimateImageNoiseSigma of the image) is the
  /// image's pixel noise: with RefineConfig::account_for_noise the texture tests count only what exceeds it
  /// (a window whose texture is below min_snr times the noise variance gets no template either).
  std::shared_ptr<const AffineTemplate> makeTemplate(const cv::Mat& image, const Eigen::Vector2d& x0,
                                                     double noise_sigma = 0.0) const;

  /// Aligns `tmpl` to the 8-bit gray `image` starting from `initial` (its translation from frame-to-frame LK,
  /// its linear part from the previous frame's refinement), and checks appearance and warp. `noise_sigma` is the
  /// current image's pixel noise (gray levels): with RefineConfig::account_for_noise the appearance test judges
  /// the correlation against the best one the two patches' noise allows, not against 1.
  RefineResult refine(const AffineTemplate& tmpl, const cv::Mat& image, const AffineWarp& initial,
                      double noise_sigma = 0.0) const;

  const RefineConfig& config() const { return config_; }

 private:
  RefineConfig config_;
};

}  // namespace gvins
