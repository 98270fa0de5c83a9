#include "gvins/estimator/frontend/feature_detector.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "gvins/common/error.h"

namespace gvins {

cv::Rect DetectorGrid::cell(int col, int row, int width, int height) const {
  // Integer boundaries by proportional split, so the cells tile the image exactly.
  const int x0 = col * width / cols, x1 = (col + 1) * width / cols;
  const int y0 = row * height / rows, y1 = (row + 1) * height / rows;
  return {x0, y0, x1 - x0, y1 - y0};
}

FeatureDetector::FeatureDetector(const DetectorConfig& config) : config_(config) { config_.validate(); }

DetectorGrid FeatureDetector::grid(int width, int height) const {
  DetectorGrid g;
  g.cols = std::max(1, static_cast<int>(std::lround(static_cast<double>(width) / config_.grid_cell_px)));
  g.rows = std::max(1, static_cast<int>(std::lround(static_cast<double>(height) / config_.grid_cell_px)));
  g.quota = std::max(1, static_cast<int>(std::lround(static_cast<double>(config_.max_features) / (g.cols * g.rows))));
  // IC-GVINS: separation such that the quota, with 1.5x slack, fits in a cell.
  g.min_distance = config_.min_distance_px > 0.0
                       ? config_.min_distance_px
                       : std::round(config_.grid_cell_px / std::sqrt(g.quota * 1.5));
  return g;
}

std::vector<cv::Point2f> FeatureDetector::detect(const cv::Mat& image, const std::vector<cv::Point2f>& existing) const {
  GVINS_ASSERT(image.type() == CV_8UC1, "detector needs an 8-bit gray image");
  if (static_cast<int>(existing.size()) >= config_.max_features - 5) return {};
  const int width = image.cols, height = image.rows;
  const DetectorGrid g = grid(width, height);

  // Mask: the image minus the border minus a disc around every existing feature.
  cv::Mat mask(image.size(), CV_8UC1, cv::Scalar(0));
  const int b = config_.border_px;
  if (width > 2 * b && height > 2 * b) mask(cv::Rect(b, b, width - 2 * b, height - 2 * b)).setTo(255);
  std::vector<int> count(static_cast<size_t>(g.cols * g.rows), 0);
  for (const cv::Point2f& p : existing) {
    cv::circle(mask, cv::Point(cvRound(p.x), cvRound(p.y)), static_cast<int>(g.min_distance), cv::Scalar(0), -1);
    const int c = std::clamp(static_cast<int>(p.x * g.cols / width), 0, g.cols - 1);
    const int r = std::clamp(static_cast<int>(p.y * g.rows / height), 0, g.rows - 1);
    ++count[static_cast<size_t>(r * g.cols + c)];
  }

  const int num_cells = g.cols * g.rows;
  std::vector<std::vector<cv::Point2f>> found(static_cast<size_t>(num_cells));
  const cv::TermCriteria subpix_criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, config_.subpix_max_iterations,
                                         config_.subpix_epsilon_px);
  const cv::Size subpix_window(config_.subpix_half_window_px, config_.subpix_half_window_px);
  auto detect_cell = [&](int index) {
    const int wanted = g.quota - count[static_cast<size_t>(index)];
    if (wanted <= 0) return;
    const cv::Rect rect = g.cell(index % g.cols, index / g.cols, width, height);
    const cv::Mat cell_mask = mask(rect);
    if (cv::countNonZero(cell_mask) == 0) return;
    std::vector<cv::Point2f> corners;
    cv::goodFeaturesToTrack(image(rect), corners, wanted, config_.quality_level, g.min_distance, cell_mask);
    if (corners.empty()) return;
    for (cv::Point2f& p : corners) {
      p.x += static_cast<float>(rect.x);
      p.y += static_cast<float>(rect.y);
    }
    // Refined on the whole image so windows near a cell edge see their true neighbourhood.
    cv::cornerSubPix(image, corners, subpix_window, cv::Size(-1, -1), subpix_criteria);
    found[static_cast<size_t>(index)] = std::move(corners);
  };

  const int threads = std::min(config_.num_threads, num_cells);
  if (threads <= 1) {
    for (int i = 0; i < num_cells; ++i) detect_cell(i);
  } else {
    // Each cell writes only its own slot, so the scheduling order cannot change the result.
    std::atomic<int> next{0};
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t)
      workers.emplace_back([&] {
        for (int i = next++; i < num_cells; i = next++) detect_cell(i);
      });
    for (std::thread& w : workers) w.join();
  }

  std::vector<cv::Point2f> all;
  for (const auto& cell : found) all.insert(all.end(), cell.begin(), cell.end());
  return all;
}

}  // namespace gvins
