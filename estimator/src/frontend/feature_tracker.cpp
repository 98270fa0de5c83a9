#include "gvins/estimator/frontend/feature_tracker.h"

#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/video/tracking.hpp>

#include "gvins/common/error.h"

namespace gvins {

FeatureTracker::FeatureTracker(const TrackerConfig& config) : config_(config) { config_.validate(); }

ImagePyramid FeatureTracker::buildPyramid(const cv::Mat& image) const {
  GVINS_ASSERT(image.type() == CV_8UC1, "tracker needs an 8-bit gray image");
  ImagePyramid p;
  p.size = image.size();
  cv::buildOpticalFlowPyramid(image, p.levels, cv::Size(config_.window_px, config_.window_px),
                              config_.max_pyramid_level, true);
  return p;
}

std::vector<TrackStatus> FeatureTracker::track(const ImagePyramid& prev, const ImagePyramid& cur,
                                               const std::vector<cv::Point2f>& prev_px,
                                               const std::vector<cv::Point2f>& guess_px,
                                               std::vector<cv::Point2f>& cur_px) const {
  GVINS_ASSERT(prev_px.size() == guess_px.size(), "one guess per point");
  std::vector<TrackStatus> status(prev_px.size(), TrackStatus::kLost);
  cur_px = guess_px;
  if (prev_px.empty() || prev.empty() || cur.empty()) return status;

  const cv::Size window(config_.window_px, config_.window_px);
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, config_.max_iterations,
                                  config_.epsilon_px);
  std::vector<uchar> forward_ok, backward_ok;
  std::vector<float> error;
  cv::calcOpticalFlowPyrLK(prev.levels, cur.levels, prev_px, cur_px, forward_ok, error, window,
                           config_.max_pyramid_level, criteria, cv::OPTFLOW_USE_INITIAL_FLOW);

  // Backward: from the tracked position to the previous image, starting at the original point.
  std::vector<cv::Point2f> back_px = prev_px;
  cv::calcOpticalFlowPyrLK(cur.levels, prev.levels, cur_px, back_px, backward_ok, error, window,
                           config_.backward_max_pyramid_level, criteria, cv::OPTFLOW_USE_INITIAL_FLOW);

  const float b = static_cast<float>(config_.border_px);
  const float max_x = static_cast<float>(cur.size.width - 1) - b;
  const float max_y = static_cast<float>(cur.size.height - 1) - b;
  const double max_back2 = config_.backward_check_px * config_.backward_check_px;
  for (size_t i = 0; i < prev_px.size(); ++i) {
    if (!forward_ok[i] || !backward_ok[i]) continue;
    const cv::Point2f& p = cur_px[i];
    if (!(p.x >= b && p.y >= b && p.x <= max_x && p.y <= max_y)) {  // also rejects NaN
      status[i] = TrackStatus::kBorder;
      continue;
    }
    const double dx = back_px[i].x - prev_px[i].x, dy = back_px[i].y - prev_px[i].y;
    status[i] = (dx * dx + dy * dy <= max_back2) ? TrackStatus::kOk : TrackStatus::kBackward;
  }
  return status;
}

std::vector<bool> FeatureTracker::ransacInliers(const std::vector<cv::Point2f>& prev_undistorted,
                                                const std::vector<cv::Point2f>& cur_undistorted) const {
  GVINS_ASSERT(prev_undistorted.size() == cur_undistorted.size(), "one current point per previous point");
  std::vector<bool> inlier(prev_undistorted.size(), true);
  if (static_cast<int>(prev_undistorted.size()) < config_.ransac_min_points) return inlier;
  std::vector<uchar> mask;
  const cv::Mat F = cv::findFundamentalMat(prev_undistorted, cur_undistorted, cv::FM_RANSAC,
                                           config_.ransac_threshold_px, config_.ransac_confidence, mask);
  // No model (degenerate configuration, e.g. no motion): keep all, the backward check has already run.
  if (F.empty() || mask.size() != prev_undistorted.size()) return inlier;
  for (size_t i = 0; i < mask.size(); ++i) inlier[i] = mask[i] != 0;
  return inlier;
}

}  // namespace gvins
