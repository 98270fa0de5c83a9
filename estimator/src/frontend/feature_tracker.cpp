#include "gvins/estimator/frontend/feature_tracker.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <opencv2/calib3d.hpp>
#include <opencv2/video/tracking.hpp>

#include "gvins/common/error.h"

namespace gvins {

FeatureTracker::FeatureTracker(const TrackerConfig& config) : config_(config) { config_.validate(); }

namespace {

constexpr size_t kMaxPooled = 4;

/// The bordered image a ROI view `roi` lies in.
cv::Mat wholeOf(const cv::Mat& roi, int border) {
  cv::Mat whole = roi;
  whole.adjustROI(border, border, border, border);
  return whole;
}

/// Scharr derivatives (dx = [-3 0 3; -10 0 10; -3 0 3] applied to the image, dy its transpose, unscaled, as
/// cv::buildOpticalFlowPyramid computes them) of the bordered image `img` into `deriv` for the bordered-image
/// rectangle [x0, x1) x [y0, y1); pixels outside the image proper (the border) get 0 like OpenCV's.
void scharrRect(const cv::Mat& img, cv::Mat& deriv, int border, int x0, int x1, int y0, int y1) {
  const int in_x0 = border, in_x1 = img.cols - border, in_y0 = border, in_y1 = img.rows - border;
  const int a = std::clamp(in_x0, x0, x1), b = std::clamp(in_x1, a, x1);  // [a, b): columns inside the image
  for (int y = y0; y < y1; ++y) {
    int16_t* d = deriv.ptr<int16_t>(y);
    if (y < in_y0 || y >= in_y1) {
      std::fill(d + 2 * x0, d + 2 * x1, int16_t{0});
      continue;
    }
    std::fill(d + 2 * x0, d + 2 * a, int16_t{0});
    std::fill(d + 2 * b, d + 2 * x1, int16_t{0});
    const uint8_t* r0 = img.ptr<uint8_t>(y - 1);
    const uint8_t* r1 = img.ptr<uint8_t>(y);
    const uint8_t* r2 = img.ptr<uint8_t>(y + 1);
    for (int x = a; x < b; ++x) {
      const int dx = 3 * (r0[x + 1] - r0[x - 1] + r2[x + 1] - r2[x - 1]) + 10 * (r1[x + 1] - r1[x - 1]);
      const int dy = 3 * (r2[x - 1] - r0[x - 1] + r2[x + 1] - r0[x + 1]) + 10 * (r2[x] - r0[x]);
      d[2 * x] = static_cast<int16_t>(dx);
      d[2 * x + 1] = static_cast<int16_t>(dy);
    }
  }
}

}  // namespace

ImagePyramid FeatureTracker::buildPyramid(const cv::Mat& image) const {
  GVINS_ASSERT(image.type() == CV_8UC1, "tracker needs an 8-bit gray image");
  std::shared_ptr<PyramidBuffers> buffers;
  for (const std::shared_ptr<PyramidBuffers>& b : pool_)
    if (b.use_count() == 1) {
      buffers = b;
      break;
    }
  if (!buffers) {
    buffers = std::make_shared<PyramidBuffers>();
    if (pool_.size() < kMaxPooled) pool_.push_back(buffers);
  }
  const int win = config_.window_px;
  buffers->border = win;
  // Gray levels only: OpenCV reuses the level images already in the vector when their size matches.
  const int top = cv::buildOpticalFlowPyramid(image, buffers->levels, cv::Size(win, win), config_.max_pyramid_level,
                                              false);
  const size_t n = static_cast<size_t>(top + 1);
  buffers->levels.resize(n);
  buffers->derivatives.resize(n);
  buffers->level_done.assign(n, 0);
  buffers->windows_done.resize(n);
  for (std::unordered_set<uint64_t>& w : buffers->windows_done) w.clear();
  for (size_t l = 0; l < n; ++l) {
    const cv::Size s = buffers->levels[l].size();
    cv::Mat whole = buffers->derivatives[l].empty() ? cv::Mat() : wholeOf(buffers->derivatives[l], win);
    whole.create(s.height + 2 * win, s.width + 2 * win, CV_16SC2);
    buffers->derivatives[l] = whole(cv::Rect(win, win, s.width, s.height));
  }
  ImagePyramid p;
  p.buffers = std::move(buffers);
  p.size = image.size();
  return p;
}

void FeatureTracker::ensureDerivatives(const ImagePyramid& pyramid, const std::vector<cv::Point2f>& px,
                                       int max_level) const {
  PyramidBuffers& buf = *pyramid.buffers;
  const int win = config_.window_px, border = buf.border;
  const float half = 0.5f * static_cast<float>(win - 1);
  const int top = std::min(max_level, static_cast<int>(buf.levels.size()) - 1);
  for (int l = 0; l <= top; ++l) {
    const size_t li = static_cast<size_t>(l);
    if (buf.level_done[li]) continue;
    const cv::Mat img = wholeOf(buf.levels[li], border);
    cv::Mat deriv = wholeOf(buf.derivatives[li], border);
    // Where the windows would cover the level several times over (the coarse levels), fill it all once: that
    // also serves the next pass on this pyramid.
    const double windows_area = static_cast<double>(px.size()) * (win + 3) * (win + 3);
    if (windows_area > 0.5 * static_cast<double>(img.total())) {
      scharrRect(img, deriv, border, 0, deriv.cols, 0, deriv.rows);
      buf.level_done[li] = 1;
      continue;
    }
    const float scale = static_cast<float>(1.0 / (1 << l));  // as OpenCV scales the points per level
    const float lim = static_cast<float>(std::max(deriv.cols, deriv.rows));
    for (const cv::Point2f& p : px) {
      const float qx = p.x * scale - half, qy = p.y * scale - half;
      if (!(std::abs(qx) <= lim && std::abs(qy) <= lim)) continue;  // also NaN: LK rejects those points itself
      // LK reads the (win + 1)^2 pixels from floor(q - half); one pixel of margin on each side.
      const int fx = static_cast<int>(std::floor(qx)) + border, fy = static_cast<int>(std::floor(qy)) + border;
      const uint64_t key = (static_cast<uint64_t>(static_cast<uint32_t>(fx)) << 32) | static_cast<uint32_t>(fy);
      if (!buf.windows_done[li].insert(key).second) continue;
      const int x0 = std::max(0, fx - 1), x1 = std::min(deriv.cols, fx + win + 2);
      const int y0 = std::max(0, fy - 1), y1 = std::min(deriv.rows, fy + win + 2);
      if (x0 < x1 && y0 < y1) scharrRect(img, deriv, border, x0, x1, y0, y1);
    }
  }
}

std::vector<TrackStatus> FeatureTracker::track(const ImagePyramid& prev, const ImagePyramid& cur,
                                               const std::vector<cv::Point2f>& prev_px,
                                               const std::vector<cv::Point2f>& guess_px,
                                               std::vector<cv::Point2f>& cur_px) const {
  GVINS_ASSERT(prev_px.size() == guess_px.size(), "one guess per point");
  std::vector<TrackStatus> status(prev_px.size(), TrackStatus::kLost);
  cur_px = guess_px;
  if (prev_px.empty() || prev.empty() || cur.empty()) return status;
  GVINS_ASSERT(prev.buffers->border == config_.window_px && cur.buffers->border == config_.window_px,
               "pyramids built by a tracker with the same window");

  // OpenCV's layout of a pyramid with derivatives: image, derivative, image, derivative, ...
  auto interleaved = [](const PyramidBuffers& b) {
    std::vector<cv::Mat> v;
    v.reserve(2 * b.levels.size());
    for (size_t l = 0; l < b.levels.size(); ++l) {
      v.push_back(b.levels[l]);
      v.push_back(b.derivatives[l]);
    }
    return v;
  };
  const std::vector<cv::Mat> prev_levels = interleaved(*prev.buffers), cur_levels = interleaved(*cur.buffers);

  const cv::Size window(config_.window_px, config_.window_px);
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, config_.max_iterations,
                                  config_.epsilon_px);
  std::vector<uchar> forward_ok, backward_ok;
  // No error output: OpenCV would spend a scalar pass over every window computing it, and it is not used.
  ensureDerivatives(prev, prev_px, config_.max_pyramid_level);
  cv::calcOpticalFlowPyrLK(prev_levels, cur_levels, prev_px, cur_px, forward_ok, cv::noArray(), window,
                           config_.max_pyramid_level, criteria, cv::OPTFLOW_USE_INITIAL_FLOW);

  // Tracks that failed or left the image (minus the border) are lost whatever the backward pass says: it runs
  // on the others only.
  std::vector<size_t> checked;
  std::vector<cv::Point2f> from_px, back_px;
  checked.reserve(prev_px.size());
  from_px.reserve(prev_px.size());
  back_px.reserve(prev_px.size());
  for (size_t i = 0; i < prev_px.size(); ++i) {
    if (!forward_ok[i]) continue;
    const cv::Point2f& p = cur_px[i];
    if (!insideBorder(p, cur.size)) {
      status[i] = TrackStatus::kBorder;
      continue;
    }
    checked.push_back(i);
    from_px.push_back(p);
    back_px.push_back(prev_px[i]);  // the backward pass starts at the original point
  }
  if (checked.empty()) return status;

  // Backward: from the tracked position to the previous image.
  ensureDerivatives(cur, from_px, config_.backward_max_pyramid_level);
  cv::calcOpticalFlowPyrLK(cur_levels, prev_levels, from_px, back_px, backward_ok, cv::noArray(), window,
                           config_.backward_max_pyramid_level, criteria, cv::OPTFLOW_USE_INITIAL_FLOW);
  const double max_back2 = config_.backward_check_px * config_.backward_check_px;
  for (size_t k = 0; k < checked.size(); ++k) {
    const size_t i = checked[k];
    if (!backward_ok[k]) continue;  // stays kLost
    const double dx = back_px[k].x - prev_px[i].x, dy = back_px[k].y - prev_px[i].y;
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
