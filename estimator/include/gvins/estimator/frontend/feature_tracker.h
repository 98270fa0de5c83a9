#pragma once
/// Pyramidal Lucas-Kanade tracking with a given initial flow, a backward (current -> previous) check and
/// fundamental-matrix RANSAC (IC-GVINS paper §III.C.1). The tracker works on pixels only: the INS-based
/// prediction of the initial flow is made by the caller (VisualFrontend), so it can be tested in isolation.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "gvins/estimator/frontend/frontend_config.h"

namespace gvins {

/// Image pyramid with derivatives, built once per frame and used both as "previous" and as "current".
struct ImagePyramid {
  std::vector<cv::Mat> levels;  ///< cv::buildOpticalFlowPyramid output
  cv::Size size;                ///< base image size (px)
  bool empty() const { return levels.empty(); }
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

  /// Pyramid of an 8-bit gray image for LK with the configured window and levels.
  ImagePyramid buildPyramid(const cv::Mat& image) const;

  /// Tracks `prev_px` (px in the previous image) into the current image starting from `guess_px` (the
  /// predicted positions, same size). `cur_px` receives the tracked positions; returns one status per point.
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

 private:
  TrackerConfig config_;
};

}  // namespace gvins
