#include "gvins/estimator/frontend/feature_detector.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "gvins/common/error.h"

namespace gvins {

std::vector<cv::Point2f> shiTomasiCorners(const cv::Mat& image, const cv::Mat& mask, int max_corners,
                                          double quality_level, double min_distance) {
  GVINS_ASSERT(image.type() == CV_8UC1 && mask.type() == CV_8UC1 && mask.size() == image.size(),
               "8-bit gray image and a mask of its size");
  std::vector<cv::Point2f> corners;
  if (max_corners <= 0 || image.rows < 3 || image.cols < 3) return corners;
  // The response is needed only where the mask is open, plus 3 px: the 3 x 3 block sums of the gradient
  // products reflect at the edge of the computed region (1 px) and the 3 x 3 maximum reads 1 px further (the
  // gradients themselves read the real neighbouring pixels, ROI or not). Every value used is then the one a
  // computation over the whole image gives; in a cell short of one or two features most of it is masked.
  const cv::Rect open = cv::boundingRect(mask);
  if (open.empty()) return corners;
  const int margin = 3;
  const cv::Rect region =
      cv::Rect(open.x - margin, open.y - margin, open.width + 2 * margin, open.height + 2 * margin) &
      cv::Rect(0, 0, image.cols, image.rows);
  cv::Mat eig, dilated;
  cv::cornerMinEigenVal(image(region), eig, 3, 3);  // Shi & Tomasi (1994): the smaller eigenvalue, 3 x 3 blocks
  const cv::Mat region_mask = mask(region);
  double max_value = 0.0;
  cv::minMaxLoc(eig, nullptr, &max_value, nullptr, nullptr, region_mask);
  cv::threshold(eig, eig, max_value * quality_level, 0, cv::THRESH_TOZERO);
  cv::dilate(eig, dilated, cv::Mat());  // 3 x 3 maximum: a candidate is a local maximum

  struct Candidate {
    float value;
    int index;  // y * cols + x
  };
  // Scratch kept per thread: a fresh cell-sized buffer per call costs more in page faults than the scan.
  static thread_local std::vector<Candidate> scratch;
  const size_t pixels = static_cast<size_t>(image.rows) * static_cast<size_t>(image.cols);
  if (scratch.size() < pixels) scratch.resize(pixels);
  size_t n = 0;
  Candidate* out = scratch.data();
  const int cols = image.cols;
  // The image's outermost pixels are never candidates (as in cv::goodFeaturesToTrack).
  const int y_begin = std::max(1, region.y), y_end = std::min(image.rows - 1, region.br().y);
  const int x_begin = std::max(1, region.x), x_end = std::min(cols - 1, region.br().x);
  std::vector<uint8_t> hit(static_cast<size_t>(std::max(0, x_end - x_begin)) + 8, 0);
  for (int y = y_begin; y < y_end; ++y) {
    // Rows from x_begin on: e, d in region coordinates, m in image coordinates.
    const float* e = eig.ptr<float>(y - region.y) + (x_begin - region.x);
    const float* d = dilated.ptr<float>(y - region.y) + (x_begin - region.x);
    const uint8_t* m = mask.ptr<uint8_t>(y) + x_begin;
    const int w = x_end - x_begin;
    // Flags first (a loop the compiler vectorizes), then the rare hits, 8 flags at a time.
    for (int i = 0; i < w; ++i)
      hit[static_cast<size_t>(i)] = static_cast<uint8_t>((e[i] != 0.0f) & (e[i] == d[i]) & (m[i] != 0));
    for (int i0 = 0; i0 < w; i0 += 8) {
      uint64_t word;
      std::memcpy(&word, &hit[static_cast<size_t>(i0)], sizeof(word));
      if (word == 0) continue;
      for (int i = i0; i < std::min(i0 + 8, w); ++i)
        if (hit[static_cast<size_t>(i)]) out[n++] = {e[i], y * cols + x_begin + i};
    }
  }
  const auto begin = scratch.begin();
  // Strongest first, ties broken towards the later pixel (cv::goodFeaturesToTrack's order). Only a few corners
  // are wanted from thousands of candidates, so they come off a heap instead of a full sort.
  const auto weaker = [](const Candidate& a, const Candidate& b) {
    return a.value < b.value || (a.value == b.value && a.index < b.index);
  };
  auto end = begin + static_cast<long>(n);
  std::make_heap(begin, end, weaker);
  const double min_distance2 = min_distance * min_distance;
  while (end != begin && static_cast<int>(corners.size()) < max_corners) {
    std::pop_heap(begin, end, weaker);
    --end;
    const float x = static_cast<float>(end->index % image.cols), y = static_cast<float>(end->index / image.cols);
    bool far = true;
    for (const cv::Point2f& c : corners) {
      const float dx = x - c.x, dy = y - c.y;
      if (dx * dx + dy * dy < min_distance2) {
        far = false;
        break;
      }
    }
    if (far) corners.emplace_back(x, y);
  }
  return corners;
}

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

  std::vector<int> count(static_cast<size_t>(g.cols * g.rows), 0);
  for (const cv::Point2f& p : existing) {
    const int c = std::clamp(static_cast<int>(p.x * g.cols / width), 0, g.cols - 1);
    const int r = std::clamp(static_cast<int>(p.y * g.rows / height), 0, g.rows - 1);
    ++count[static_cast<size_t>(r * g.cols + c)];
  }
  const int b = config_.border_px;
  const cv::Rect inner(b, b, std::max(0, width - 2 * b), std::max(0, height - 2 * b));
  const int radius = static_cast<int>(g.min_distance);

  const int num_cells = g.cols * g.rows;
  std::vector<std::vector<cv::Point2f>> found(static_cast<size_t>(num_cells));
  const cv::TermCriteria subpix_criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, config_.subpix_max_iterations,
                                         config_.subpix_epsilon_px);
  const cv::Size subpix_window(config_.subpix_half_window_px, config_.subpix_half_window_px);
  auto detect_cell = [&](int index) {
    const int wanted = g.quota - count[static_cast<size_t>(index)];
    if (wanted <= 0) return;
    const cv::Rect rect = g.cell(index % g.cols, index / g.cols, width, height);
    // The cell's mask: the image minus the border minus a disc around every existing feature (drawn in cell
    // coordinates, only the discs that reach the cell; a filled cv::circle is shift-invariant, so this is the
    // cell's part of a whole-image mask).
    cv::Mat cell_mask(rect.size(), CV_8UC1, cv::Scalar(0));
    const cv::Rect open = inner & rect;
    if (open.area() == 0) return;
    cell_mask(open - rect.tl()).setTo(255);
    for (const cv::Point2f& p : existing) {
      const cv::Point c(cvRound(p.x), cvRound(p.y));
      if (c.x + radius < rect.x || c.y + radius < rect.y || c.x - radius >= rect.br().x || c.y - radius >= rect.br().y)
        continue;
      cv::circle(cell_mask, c - rect.tl(), radius, cv::Scalar(0), -1);
    }
    if (cv::countNonZero(cell_mask) == 0) return;
    std::vector<cv::Point2f> corners =
        shiTomasiCorners(image(rect), cell_mask, wanted, config_.quality_level, g.min_distance);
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
