#pragma once
/// Grid-based Shi-Tomasi corner detection (IC-GVINS paper §III.C.1): the image is split into cells of about
/// `grid_cell_px`, each cell short of its quota gets new corners at least `min_distance` away from every
/// existing feature and from each other, refined to sub-pixel accuracy. Cells are independent, so they run
/// on worker threads and the result (concatenated in cell order) never depends on the thread count.

#include <vector>

#include <opencv2/core.hpp>

#include "gvins/estimator/frontend/frontend_config.h"

namespace gvins {

/// Grid layout derived from the image size and the configuration.
struct DetectorGrid {
  int cols = 1;              ///< cells across
  int rows = 1;              ///< cells down
  int quota = 1;             ///< corners wanted per cell
  double min_distance = 0;   ///< corner separation used (px)
  /// Cell rectangle (px) of cell (col, row) in an image of the given size.
  cv::Rect cell(int col, int row, int width, int height) const;
};

/// Shi-Tomasi corners (px, integer positions in `image`) where `mask` is non-zero, strongest first, at most
/// `max_corners`, each at least `min_distance` px from the stronger ones: the algorithm and results of
/// cv::goodFeaturesToTrack (3 x 3 blocks, quality relative to the best masked response, 3 x 3 non-maximum
/// suppression, the image's outermost pixels excluded), with the candidates drawn from a heap rather than fully
/// sorted, since a cell wants a handful of corners out of thousands of candidates.
std::vector<cv::Point2f> shiTomasiCorners(const cv::Mat& image, const cv::Mat& mask, int max_corners,
                                          double quality_level, double min_distance);

class FeatureDetector {
 public:
  explicit FeatureDetector(const DetectorConfig& config);

  /// The grid used for an image of width x height px.
  DetectorGrid grid(int width, int height) const;

  /// New corners (px, distorted image) in `image` (8-bit gray), given the pixels of the features already
  /// tracked. Returns nothing when the existing features already reach max_features - 5 (as IC-GVINS).
  std::vector<cv::Point2f> detect(const cv::Mat& image, const std::vector<cv::Point2f>& existing) const;

  const DetectorConfig& config() const { return config_; }

 private:
  DetectorConfig config_;
};

}  // namespace gvins
