#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "frontend_test_images.h"
#include "gvins/common/error.h"
#include "gvins/estimator/frontend/feature_detector.h"

namespace gvins {
namespace {

TEST(FeatureDetector, GridMatchesIcGvinsConstantsAt1278x1022) {
  FeatureDetector detector(DetectorConfig{});
  const DetectorGrid g = detector.grid(1278, 1022);
  EXPECT_EQ(g.cols, 6);
  EXPECT_EQ(g.rows, 5);
  EXPECT_EQ(g.quota, 7);
  EXPECT_DOUBLE_EQ(g.min_distance, 62.0);
}

TEST(FeatureDetector, FillsCellsUniformlyWithSeparation) {
  const cv::Mat image = test::randomTexture(1280, 1024, 1);
  FeatureDetector detector(DetectorConfig{});
  const DetectorGrid g = detector.grid(image.cols, image.rows);
  const std::vector<cv::Point2f> corners = detector.detect(image, {});
  ASSERT_GT(corners.size(), 150u);
  EXPECT_LE(static_cast<int>(corners.size()), g.quota * g.cols * g.rows);
  std::vector<int> per_cell(static_cast<size_t>(g.cols * g.rows), 0);
  for (const cv::Point2f& p : corners) {
    EXPECT_GE(p.x, 5.0f);
    EXPECT_GE(p.y, 5.0f);
    EXPECT_LE(p.x, image.cols - 6.0f);
    EXPECT_LE(p.y, image.rows - 6.0f);
    ++per_cell[static_cast<size_t>(static_cast<int>(p.y * g.rows / image.rows) * g.cols +
                                   static_cast<int>(p.x * g.cols / image.cols))];
  }
  for (int n : per_cell) {
    EXPECT_LE(n, g.quota);
    EXPECT_GE(n, g.quota - 2);  // a rich texture fills every cell
  }
  // Within one cell corners keep the minimum separation; it is enforced on integer corners before the sub-pixel
  // refinement, which moves each by at most its half window (2 px), hence the 2 x 2 px allowance.
  for (size_t i = 0; i < corners.size(); ++i)
    for (size_t j = i + 1; j < corners.size(); ++j) {
      const bool same_cell = static_cast<int>(corners[i].x * g.cols / image.cols) ==
                                 static_cast<int>(corners[j].x * g.cols / image.cols) &&
                             static_cast<int>(corners[i].y * g.rows / image.rows) ==
                                 static_cast<int>(corners[j].y * g.rows / image.rows);
      if (same_cell) {
        EXPECT_GE(cv::norm(corners[i] - corners[j]), g.min_distance - 4.0);
      }
    }
}

TEST(FeatureDetector, OnlyCellsShortOfFeaturesAndAwayFromExisting) {
  const cv::Mat image = test::randomTexture(800, 600, 2);
  DetectorConfig config;
  config.max_features = 100;
  FeatureDetector detector(config);
  const DetectorGrid g = detector.grid(image.cols, image.rows);
  // Fill the top-left cell with its full quota of existing features.
  const cv::Rect cell0 = g.cell(0, 0, image.cols, image.rows);
  std::vector<cv::Point2f> existing;
  for (int i = 0; i < g.quota; ++i)
    existing.emplace_back(cell0.x + 20.0f + 25.0f * static_cast<float>(i % 5), cell0.y + 30.0f + 60.0f * (i / 5));
  const std::vector<cv::Point2f> corners = detector.detect(image, existing);
  ASSERT_FALSE(corners.empty());
  for (const cv::Point2f& p : corners) {
    EXPECT_FALSE(cell0.contains(cv::Point(static_cast<int>(p.x), static_cast<int>(p.y))));
    for (const cv::Point2f& e : existing) EXPECT_GE(cv::norm(p - e), g.min_distance - 1.0);
  }
}

TEST(FeatureDetector, SubPixelRefinementLocatesCheckerCorners) {
  // A blurred checkerboard with corners at known sub-pixel positions (offset 0.3, 0.6 px).
  cv::Mat big(600 * 4, 800 * 4, CV_8UC1);
  const double ox = 0.3, oy = 0.6, square = 50.0;
  for (int r = 0; r < big.rows; ++r)
    for (int c = 0; c < big.cols; ++c) {
      const double x = (c + 0.5) / 4.0 - 0.5 - ox, y = (r + 0.5) / 4.0 - 0.5 - oy;
      const int ix = static_cast<int>(std::floor(x / square)), iy = static_cast<int>(std::floor(y / square));
      big.at<uint8_t>(r, c) = ((ix + iy) & 1) ? 200 : 50;
    }
  cv::Mat image;
  cv::resize(big, image, cv::Size(800, 600), 0, 0, cv::INTER_AREA);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 1.0);
  DetectorConfig config;
  config.max_features = 60;
  config.min_distance_px = 20.0;
  FeatureDetector detector(config);
  const std::vector<cv::Point2f> corners = detector.detect(image, {});
  ASSERT_GT(corners.size(), 20u);
  double sum2 = 0.0;
  for (const cv::Point2f& p : corners) {
    const double ex = p.x - ox - square * std::round((p.x - ox) / square);
    const double ey = p.y - oy - square * std::round((p.y - oy) / square);
    sum2 += ex * ex + ey * ey;
  }
  EXPECT_LT(std::sqrt(sum2 / static_cast<double>(corners.size())), 0.1);
}

TEST(FeatureDetector, ResultIndependentOfThreadCount) {
  const cv::Mat image = test::randomTexture(1280, 1024, 3);
  DetectorConfig config;
  const std::vector<cv::Point2f> existing = {{100, 100}, {700, 500}, {1200, 900}};
  config.num_threads = 1;
  const std::vector<cv::Point2f> a = FeatureDetector(config).detect(image, existing);
  config.num_threads = 4;
  const std::vector<cv::Point2f> b = FeatureDetector(config).detect(image, existing);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
  }
}

TEST(FeatureDetector, ShiTomasiCornersEqualOpenCvGoodFeaturesToTrack) {
  const cv::Mat image = test::randomTexture(640, 480, 3);
  cv::Mat mask(image.size(), CV_8UC1, cv::Scalar(255));
  cv::circle(mask, cv::Point(300, 200), 80, cv::Scalar(0), -1);
  mask(cv::Rect(0, 0, 640, 7)).setTo(0);
  // Right half: only a few small open windows (the response is then computed around them only).
  mask(cv::Rect(420, 0, 220, 480)).setTo(0);
  mask(cv::Rect(500, 300, 30, 25)).setTo(255);
  mask(cv::Rect(430, 100, 12, 40)).setTo(255);
  mask(cv::Rect(637, 460, 3, 20)).setTo(255);
  int compared = 0;
  for (const cv::Rect& rect : {cv::Rect(0, 0, 213, 204), cv::Rect(200, 120, 213, 204), cv::Rect(427, 276, 213, 204),
                               cv::Rect(420, 0, 220, 480), cv::Rect(480, 280, 80, 80), cv::Rect(0, 0, 640, 480)})
    for (const int wanted : {1, 7, 40})
      for (const double quality : {0.01, 0.2})
        for (const double min_distance : {0.0, 10.0, 62.0}) {
          std::vector<cv::Point2f> expected;
          cv::goodFeaturesToTrack(image(rect), expected, wanted, quality, min_distance, mask(rect));
          const std::vector<cv::Point2f> got = shiTomasiCorners(image(rect), mask(rect), wanted, quality, min_distance);
          EXPECT_EQ(got, expected) << rect << " wanted " << wanted << " quality " << quality << " distance "
                                   << min_distance;
          compared += !expected.empty();
        }
  EXPECT_GT(compared, 60);
  // A flat image has no corners (and the all-zero response must not produce any).
  const cv::Mat flat(100, 100, CV_8UC1, cv::Scalar(77));
  EXPECT_TRUE(shiTomasiCorners(flat, cv::Mat(flat.size(), CV_8UC1, cv::Scalar(255)), 5, 0.01, 10).empty());
}

TEST(FeatureDetector, BlackImageGivesNoCorners) {
  const cv::Mat black(480, 640, CV_8UC1, cv::Scalar(0));
  EXPECT_TRUE(FeatureDetector(DetectorConfig{}).detect(black, {}).empty());
}

TEST(FeatureDetector, SkipsWhenEnoughFeatures) {
  const cv::Mat image = test::randomTexture(640, 480, 4);
  DetectorConfig config;
  config.max_features = 10;
  std::vector<cv::Point2f> existing(5, cv::Point2f(100, 100));
  EXPECT_TRUE(FeatureDetector(config).detect(image, existing).empty());
}

TEST(FeatureDetector, ConfigValidationNamesField) {
  DetectorConfig config;
  config.max_features = 0;
  try {
    config.validate("cfg.yaml: frontend.detector");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_features"), std::string::npos);
  }
}

}  // namespace
}  // namespace gvins
