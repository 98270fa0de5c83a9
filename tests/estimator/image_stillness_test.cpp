// The camera's half of the zero-velocity test (estimator/image_stillness.h): a quantile of the features' pixel
// displacements between two frames.
#include <gtest/gtest.h>

#include <vector>

#include "gvins/estimator/image_stillness.h"

namespace gvins {
namespace {

/// `n` features; the first `near` move by `near_px` to the right between the frames, the others by `far_px`.
void addTwoFrames(ImageStillness* s, int n, int near, double near_px, double far_px) {
  std::vector<FeatureObservation> a(n), b(n);
  for (int i = 0; i < n; ++i) {
    a[i].id = b[i].id = static_cast<uint64_t>(i);
    a[i].pixel = Eigen::Vector2d(10.0 * i, 100.0);
    b[i].pixel = a[i].pixel + Eigen::Vector2d(i < near ? near_px : far_px, 0.0);
  }
  s->addFrame(0, a);
  s->addFrame(kNsPerSecond, b);
}

// Driving towards distant features (an avenue) most of them hardly move: the median said "still" at 1 m/s. The
// near ones at the image's edge move most, and the 90 % quantile sees them.
TEST(ImageStillness, AQuantileSeesTheNearFeaturesMoveWhereTheMedianDoesNot) {
  ImageStillness s;
  addTwoFrames(&s, 100, 30, 4.0, 0.2);  // 30 near features moved 4 px, 70 distant ones 0.2 px
  const std::optional<double> median = s.displacementQuantilePx(0, kNsPerSecond, 0.5, 0.3, 20);
  const std::optional<double> q90 = s.displacementQuantilePx(0, kNsPerSecond, 0.9, 0.3, 20);
  ASSERT_TRUE(median && q90);
  EXPECT_NEAR(*median, 0.2, 1e-9);
  EXPECT_NEAR(*q90, 4.0, 1e-9);
}

TEST(ImageStillness, AStillViewIsStillAtEveryQuantile) {
  ImageStillness s;
  addTwoFrames(&s, 50, 0, 0.0, 0.1);
  for (double q : {0.0, 0.5, 0.9, 1.0}) {
    const std::optional<double> d = s.displacementQuantilePx(0, kNsPerSecond, q, 0.3, 20);
    ASSERT_TRUE(d);
    EXPECT_NEAR(*d, 0.1, 1e-9) << "quantile " << q;
  }
}

TEST(ImageStillness, TooFewCommonFeaturesOrAStaleFrameSayNothing) {
  ImageStillness s;
  addTwoFrames(&s, 10, 0, 0.0, 0.1);
  EXPECT_FALSE(s.displacementQuantilePx(0, kNsPerSecond, 0.9, 0.3, 20));  // 10 < 20 features
  EXPECT_TRUE(s.displacementQuantilePx(0, kNsPerSecond, 0.9, 0.3, 5));
  EXPECT_FALSE(s.displacementQuantilePx(0, 2 * kNsPerSecond, 0.9, 0.3, 5));  // newest frame 1 s before t1
}

}  // namespace
}  // namespace gvins
