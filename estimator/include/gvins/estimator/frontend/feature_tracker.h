#pragma once
/// Pyramidal Lucas-Kanade tracking with a given initial flow, a backward (current -> previous) check and
/// fundamental-matrix RANSAC (IC-GVINS paper §III.C.1). The tracker works on pixels only: the INS-based
/// prediction of the initial flow is made by the caller (VisualFrontend), so it can be tested in isolation.

#include <cstdint>
#include <memory>
#include <unordered_set>
#include <vector>

#include <opencv2/core.hpp>

#include "gvins/estimator/frontend/frontend_config.h"

namespace gvins {

/// Storage of one image pyramid: the gray levels, each with a border of window_px (cv::buildOpticalFlowPyramid
/// layout, BORDER_REFLECT_101), and their Scharr derivatives (CV_16SC2, dx dy interleaved, same border, zero
/// outside the image: the values OpenCV's own derivative pyramid holds). The derivatives are filled lazily, only
/// where a Lucas-Kanade window reads them (FeatureTracker::track): with ~200 features that is under a tenth of
/// the base level, whose derivatives were most of the pyramid time. Coarse levels are filled whole.
struct PyramidBuffers {
  std::vector<cv::Mat> levels;       ///< gray levels (ROI views into bordered images)
  std::vector<cv::Mat> derivatives;  ///< Scharr derivatives per level (ROI views into bordered images)
  std::vector<uint8_t> level_done;   ///< per level: 1 = derivatives filled everywhere
  /// Per level, the windows already filled (key: window origin x << 32 | y in the bordered image). A frame's
  /// backward pass fills the windows around its tracked pixels, which are exactly the next forward pass's.
  std::vector<std::unordered_set<uint64_t>> windows_done;
  int border = 0;                    ///< border width of every level (px) = LK window side
};

/// Image pyramid built once per frame and used both as "previous" and as "current". Copies share the storage
/// (the derivatives filled through one copy serve all); the tracker recycles the storage of pyramids
/// nobody holds any more, so building one per frame allocates nothing in the steady state.
struct ImagePyramid {
  std::shared_ptr<PyramidBuffers> buffers;
  cv::Size size;                ///< base image size (px)
  bool empty() const { return !buffers || buffers->levels.empty(); }
};

/// Why a track survived or died.
enum class TrackStatus : uint8_t {
  kOk = 0,         ///< tracked and passed every check
  kLost = 1,       ///< LK did not converge (forward or backward)
  kBackward = 2,   ///< backward track does not come back within backward_check_px
  kBorder = 3,     ///< ended outside the image minus the border
  kRansac = 4,     ///< fundamental-matrix RANSAC outlier
};

class FeatureTracker {
 public:
  explicit FeatureTracker(const TrackerConfig& config);

  /// Pyramid of an 8-bit gray image for LK with the configured window and levels (derivatives are filled
  /// later, on demand). Not thread-safe: one tracker per thread.
  ImagePyramid buildPyramid(const cv::Mat& image) const;

  /// Tracks `prev_px` (px in the previous image) into the current image starting from `guess_px` (the
  /// predicted positions, same size). `cur_px` receives the tracked positions; returns one status per point.
  /// Fills the derivatives of `prev` and `cur` that the forward and backward passes read.
  std::vector<TrackStatus> track(const ImagePyramid& prev, const ImagePyramid& cur,
                                 const std::vector<cv::Point2f>& prev_px, const std::vector<cv::Point2f>& guess_px,
                                 std::vector<cv::Point2f>& cur_px) const;

  /// Fundamental-matrix RANSAC between corresponding undistorted points (in undistorted pixel units, i.e.
  /// normalized coordinates scaled by the focal length, so the threshold is in pixels). Returns true for
  /// inliers; all true when there are fewer than ransac_min_points pairs (too few to judge). Deterministic:
  /// OpenCV's RANSAC seeds its generator with a fixed value.
  std::vector<bool> ransacInliers(const std::vector<cv::Point2f>& prev_undistorted,
                                  const std::vector<cv::Point2f>& cur_undistorted) const;

  const TrackerConfig& config() const { return config_; }
  /// Whether `p` lies in an image of `size` minus config().border_px on every side (false for NaN): where a track
  /// may continue, whoever moved it (LK, the refinement, the perfect-tracking ablation).
  bool insideBorder(const cv::Point2f& p, cv::Size size) const {
    const float b = static_cast<float>(config_.border_px);
    return p.x >= b && p.y >= b && p.x <= static_cast<float>(size.width - 1) - b &&
           p.y <= static_cast<float>(size.height - 1) - b;
  }

 private:
  /// Fills the derivatives of `pyramid` that LK windows centred on `px` (base-level px) read on levels
  /// 0..max_level.
  void ensureDerivatives(const ImagePyramid& pyramid, const std::vector<cv::Point2f>& px, int max_level) const;

  TrackerConfig config_;
  /// Storage of recent pyramids; an entry is reused once no ImagePyramid refers to it (use_count() == 1).
  mutable std::vector<std::shared_ptr<PyramidBuffers>> pool_;
};

}  // namespace gvins
