// Pixel-noise estimation (image_noise.h) on textured images with known added noise, and the refiner's
// noise-aware tests: in a dark, gained-up frame the patches whose texture the noise drowns are left to LK, and
// those that keep a template are accepted on the correct view and refused on a wrong one.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "frontend_test_images.h"
#include "gvins/estimator/frontend/affine_refiner.h"
#include "gvins/estimator/frontend/feature_detector.h"
#include "gvins/estimator/frontend/frontend_config.h"
#include "gvins/estimator/frontend/image_noise.h"

namespace gvins {
namespace {

/// Contrast of the test images at column u: from `low` at the left edge to 1 at the right, so that one image
/// holds patches from drowned in noise to clear.
double contrastAt(double u, int width, double low) { return low + (1.0 - low) * u / (width - 1); }

/// `image` with its contrast scaled about 128 by contrastAt(column), plus white Gaussian noise of `sigma` gray
/// levels (seeded), rounded and clipped to 8 bits as a sensor's output is. `low` = 1: the contrast unchanged.
cv::Mat withNoise(const cv::Mat& image, double sigma, uint32_t seed, double low = 1.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  cv::Mat out(image.size(), CV_8UC1);
  for (int r = 0; r < image.rows; ++r)
    for (int c = 0; c < image.cols; ++c)
      out.at<uint8_t>(r, c) = cv::saturate_cast<uint8_t>(
          128.0 + contrastAt(c, image.cols, low) * (image.at<uint8_t>(r, c) - 128.0) + noise(rng));
  return out;
}

TEST(ImageNoise, EstimatesAddedWhiteNoiseOnTexturedImages) {
  const cv::Mat texture = test::randomTexture(640, 512, 31);
  // Noise-free texture: the mask cancels smooth content, so what is left is the 8-bit rounding (1/sqrt(12) =
  // 0.29 gray levels at most) and the corners.
  const double clean = estimateImageNoiseSigma(texture);
  std::printf("[noise] noise-free texture: %.3f\n", clean);
  EXPECT_LT(clean, 0.4);
  for (const double sigma : {1.0, 2.0, 5.0, 10.0}) {
    const double estimate = estimateImageNoiseSigma(withNoise(texture, sigma, 5));
    std::printf("[noise] added %.1f: estimated %.3f\n", sigma, estimate);
    // Rounding adds variance 1/12; the texture's residual response adds a little more.
    EXPECT_NEAR(estimate, std::sqrt(sigma * sigma + 1.0 / 12.0), 0.1 * sigma);
  }
  EXPECT_EQ(estimateImageNoiseSigma(cv::Mat(2, 2, CV_8UC1, cv::Scalar(7))), 0.0);
}

/// Variance of the noise-free `texture` over the refiner's window around the pixel nearest `p`, times contrast^2.
double windowSignalVariance(const cv::Mat& texture, const cv::Point2f& p, int half, double contrast) {
  const int u = static_cast<int>(std::lround(p.x)), v = static_cast<int>(std::lround(p.y));
  if (u - half < 0 || v - half < 0 || u + half >= texture.cols || v + half >= texture.rows) return -1.0;
  cv::Scalar mean, stddev;
  cv::meanStdDev(texture(cv::Rect(u - half, v - half, 2 * half + 1, 2 * half + 1)), mean, stddev);
  return contrast * contrast * stddev[0] * stddev[0];
}

TEST(ImageNoise, RefinerKeepsNoisyMatchesAndLeavesDrownedPatchesToLk) {
  // A dark frame at high gain: noise of 4.5 gray levels (ci_darkness's tunnel frames have 5.5-6.2, its open
  // ground 1.7) over a texture whose contrast rises from a quarter at the left edge to full at the right. Template
  // and current image carry independent noise; the current image is the same view, so every patch matches.
  const cv::Mat texture = test::randomTexture(640, 512, 32);
  const cv::Mat other = test::randomTexture(640, 512, 33);
  const double low = 0.25, sigma = 4.5;
  const cv::Mat reference = withNoise(texture, sigma, 1, low);
  const cv::Mat current = withNoise(texture, sigma, 2, low);
  const cv::Mat wrong = withNoise(other, sigma, 3, low);
  const double reference_sigma = estimateImageNoiseSigma(reference);
  const double current_sigma = estimateImageNoiseSigma(current);
  const std::vector<cv::Point2f> corners = FeatureDetector(DetectorConfig{}).detect(texture, {});

  const RefineConfig defaults;
  ASSERT_TRUE(defaults.account_for_noise);
  RefineConfig blind_config;
  blind_config.account_for_noise = false;
  RefineConfig gated_config;  // a user leaving every patch under SNR 10 to LK
  gated_config.min_snr = 10.0;
  const AffineRefiner aware(defaults), blind(blind_config), gated(gated_config);
  const int half = defaults.window_px / 2;
  const double low_snr = 5.0;  // patches whose texture variance is under 5x the noise variance
  int templated = 0, accepted = 0, wrong_rejected = 0;
  int low_aware = 0, low_aware_accepted = 0, low_blind = 0, low_blind_accepted = 0;
  int low_gated = 0, low_gated_without = 0, clear_gated = 0, clear_gated_with = 0;
  for (const cv::Point2f& p : corners) {
    const Eigen::Vector2d x0(p.x, p.y);
    const double snr = windowSignalVariance(texture, p, half, contrastAt(p.x, texture.cols, low)) / (sigma * sigma);
    if (snr < 0.0) continue;
    AffineWarp init;
    init.t = x0 + Eigen::Vector2d(0.4, -0.3);  // an LK result half a pixel off
    if (const auto tmpl = aware.makeTemplate(reference, x0, reference_sigma)) {
      ++templated;
      const bool ok = aware.refine(*tmpl, current, init, current_sigma).status == RefineStatus::kOk;
      accepted += ok;
      wrong_rejected += aware.refine(*tmpl, wrong, init, current_sigma).rejected();
      if (snr < low_snr) {
        ++low_aware;
        low_aware_accepted += ok;
      }
    }
    if (const auto tmpl = blind.makeTemplate(reference, x0, reference_sigma); tmpl && snr < low_snr) {
      ++low_blind;
      low_blind_accepted += blind.refine(*tmpl, current, init, current_sigma).status == RefineStatus::kOk;
    }
    const auto tmpl_gated = gated.makeTemplate(reference, x0, reference_sigma);
    if (snr < 0.5 * gated_config.min_snr) {
      ++low_gated;
      low_gated_without += !tmpl_gated;
    } else if (snr > 2.0 * gated_config.min_snr) {
      ++clear_gated;
      clear_gated_with += tmpl_gated != nullptr;
    }
  }
  std::printf("[noise] sigma %.2f / %.2f, %zu corners; defaults: templated %d, accepted %d, wrong rejected %d; "
              "SNR < %.0f: accepted %d of %d, noise-blind %d of %d; min_snr %.0f: SNR < %.0f %d of %d without "
              "template, SNR > %.0f %d of %d with\n",
              reference_sigma, current_sigma, corners.size(), templated, accepted, wrong_rejected, low_snr,
              low_aware_accepted, low_aware, low_blind_accepted, low_blind, gated_config.min_snr,
              0.5 * gated_config.min_snr, low_gated_without, low_gated, 2.0 * gated_config.min_snr,
              clear_gated_with, clear_gated);
  ASSERT_GT(templated, 100);
  ASSERT_GT(low_blind, 20);
  ASSERT_GT(clear_gated, 20);
  // Correct views accepted, wrong ones refused, under the noise.
  EXPECT_GE(accepted, 0.95 * templated);
  EXPECT_GE(wrong_rejected, 0.99 * templated);
  // The low-texture patches: the noise-blind test failed most of them on noise alone, which dropped their tracks.
  EXPECT_GE(low_aware_accepted, 0.9 * low_aware);
  EXPECT_LT(low_blind_accepted, 0.5 * low_blind);
  // The estimated noise sorts the patches as their true texture does (RefineConfig::min_snr).
  EXPECT_GE(low_gated_without, 0.95 * low_gated);
  EXPECT_GE(clear_gated_with, 0.95 * clear_gated);
}

}  // namespace
}  // namespace gvins
