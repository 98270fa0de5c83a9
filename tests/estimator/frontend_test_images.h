#pragma once
// Synthetic test images for the front-end: seeded random multi-scale texture, and exact warps of it.

#include <cstdint>
#include <random>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace gvins::test {

/// Band-limited random texture (sum of blurred noise at several scales), 8-bit, full contrast range.
inline cv::Mat randomTexture(int width, int height, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  cv::Mat acc(height, width, CV_32FC1, cv::Scalar(0));
  for (double sigma : {2.0, 5.0, 12.0}) {
    cv::Mat noise(height, width, CV_32FC1);
    for (int r = 0; r < height; ++r)
      for (int c = 0; c < width; ++c) noise.at<float>(r, c) = uni(rng);
    cv::GaussianBlur(noise, noise, cv::Size(0, 0), sigma);
    cv::normalize(noise, noise, 0.0, 1.0, cv::NORM_MINMAX);
    acc += noise;
  }
  cv::Mat out;
  cv::normalize(acc, acc, 0.0, 255.0, cv::NORM_MINMAX);
  acc.convertTo(out, CV_8UC1);
  return out;
}

/// `image` warped by the homography H (maps source pixels to destination pixels), bicubic.
inline cv::Mat warpByHomography(const cv::Mat& image, const cv::Matx33d& H) {
  cv::Mat out;
  cv::warpPerspective(image, out, cv::Mat(H), image.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  return out;
}

inline cv::Point2f applyHomography(const cv::Matx33d& H, const cv::Point2f& p) {
  const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
  return {static_cast<float>(q[0] / q[2]), static_cast<float>(q[1] / q[2])};
}

}  // namespace gvins::test
