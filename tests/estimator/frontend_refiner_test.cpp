// AffineRefiner: recovery of known affine + photometric warps, rejection of occluded / swapped patches, and no
// drift over a long sequence of a slowly scaling textured plane (against frame-to-frame LK alone).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

#include "frontend_test_images.h"
#include "gvins/common/error.h"
#include "gvins/estimator/frontend/affine_refiner.h"
#include "gvins/estimator/frontend/feature_detector.h"
#include "gvins/estimator/frontend/feature_tracker.h"
#include "gvins/estimator/frontend/frontend_config.h"

namespace gvins {
namespace {

Eigen::Vector2d apply(const cv::Matx23d& M, const Eigen::Vector2d& x) {
  return {M(0, 0) * x.x() + M(0, 1) * x.y() + M(0, 2), M(1, 0) * x.x() + M(1, 1) * x.y() + M(1, 2)};
}

/// Scale s and rotation a about the image centre c, then shear and shift.
cv::Matx23d affineAbout(const Eigen::Vector2d& c, double s, double a, double shear, const Eigen::Vector2d& shift) {
  Eigen::Matrix2d L;
  L << s * std::cos(a), -s * std::sin(a) + shear, s * std::sin(a), s * std::cos(a);
  const Eigen::Vector2d t = c + shift - L * c;
  return {L(0, 0), L(0, 1), t.x(), L(1, 0), L(1, 1), t.y()};
}

/// An exactly known image: 128 + a sum of seeded random plane waves (|omega| in [0.1, 0.7] rad/px: natural-image
/// content; bilinear sampling smooths it a little, which limits the accuracy to ~0.02 px at 0.8 rad/px), seen
/// through y = A x + t (x: reference pixels, y: this image's pixels) with gain and bias: value(y) = gain f(A^-1 (y - t)) + bias. (cv::warpAffine quantizes coordinates to 1/32 px,
/// which is too coarse for this test.)
cv::Mat waveImage(int width, int height, const Eigen::Matrix2d& A, const Eigen::Vector2d& t, double gain,
                  double bias) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  struct Wave {
    Eigen::Vector2d omega;
    double phase, amplitude;
  };
  std::vector<Wave> waves;
  for (int k = 0; k < 40; ++k) {
    const double w = 0.1 + 0.6 * uni(rng), a = 2.0 * M_PI * uni(rng);
    waves.push_back({Eigen::Vector2d(w * std::cos(a), w * std::sin(a)), 2.0 * M_PI * uni(rng), 4.0 + 6.0 * uni(rng)});
  }
  const Eigen::Matrix2d A_inv = A.inverse();
  cv::Mat out(height, width, CV_8UC1);
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const Eigen::Vector2d x = A_inv * (Eigen::Vector2d(c, r) - t);
      double f = 0.0;
      for (const Wave& wv : waves) f += wv.amplitude * std::cos(wv.omega.dot(x) + wv.phase);
      out.at<uint8_t>(r, c) = cv::saturate_cast<uint8_t>(gain * (128.0 + 0.35 * f) + bias);
    }
  return out;
}

TEST(AffineRefiner, RecoversKnownAffineAndGainBias) {
  const int width = 400, height = 320;
  const cv::Mat image = waveImage(width, height, Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero(), 1.0, 0.0);
  const Eigen::Vector2d c(200.0, 160.0);
  struct Case {
    double s, a, shear, gain, bias;
  };
  const Case cases[] = {{1.0, 0.0, 0.0, 1.0, 0.0},
                        {1.15, 0.12, 0.04, 1.3, -25.0},
                        {0.85, -0.2, -0.05, 0.7, 30.0},
                        {1.4, 0.05, 0.08, 1.1, 10.0}};
  const std::vector<cv::Point2f> corners = FeatureDetector(DetectorConfig{}).detect(image, {});
  AffineRefiner refiner(RefineConfig{});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> offset(-1.0, 1.0);
  for (const Case& k : cases) {
    Eigen::Matrix2d A;
    A << k.s * std::cos(k.a), -k.s * std::sin(k.a) + k.shear, k.s * std::sin(k.a), k.s * std::cos(k.a);
    const Eigen::Vector2d t = c + Eigen::Vector2d(4.3, -2.7) - A * c;  // about the centre, then a shift
    const cv::Mat cur = waveImage(width, height, A, t, k.gain, k.bias);
    double sum2 = 0.0, max_e = 0.0, max_a = 0.0;
    int n = 0;
    for (const cv::Point2f& p : corners) {
      const Eigen::Vector2d x0(p.x, p.y);
      if ((x0 - c).norm() > 100.0) continue;  // the warped window stays inside the image
      const auto tmpl = refiner.makeTemplate(image, x0);
      if (!tmpl) continue;
      const Eigen::Vector2d truth = A * x0 + t;
      AffineWarp init;
      init.t = truth + Eigen::Vector2d(offset(rng), offset(rng));  // an LK result off by up to 1.4 px
      const RefineResult r = refiner.refine(*tmpl, cur, init);
      ASSERT_EQ(r.status, RefineStatus::kOk) << "case s " << k.s << " at " << x0.transpose();
      const double e = (r.warp.t - truth).norm();
      sum2 += e * e;
      max_e = std::max(max_e, e);
      max_a = std::max(max_a, (r.warp.A - A).cwiseAbs().maxCoeff());
      // Bilinear sampling lowers the aligned patch's contrast by 2-5 % (measured), hence the gain tolerance;
      // the bias follows (5 % of the mean gray level 128 is ~6).
      EXPECT_NEAR(r.gain, k.gain, 0.07 * k.gain);
      EXPECT_NEAR(r.bias, k.bias, 7.0);
      EXPECT_LT(r.dissimilarity, 0.1);
      ++n;
    }
    ASSERT_GT(n, 15);
    const double rms = std::sqrt(sum2 / n);
    std::printf("[refiner] s %.2f gain %.2f: %d points, rms %.4f px, max %.4f px, max |dA| %.4f\n", k.s, k.gain, n,
                rms, max_e, max_a);
    // Measured rms 0.024-0.028 px, max 0.09 px: the limit is bilinear sampling's second-order error (a
    // Laplacian-like residual that the 15x15 window's border terms turn into a shift; 0.010 px with a 21x21
    // window), not the solver (exact data, converged to 0.01 px).
    EXPECT_LT(rms, 0.035);
    EXPECT_LT(max_e, 0.12);
    EXPECT_LT(max_a, 0.025);
  }
}

TEST(AffineRefiner, RejectsOccludedAndSwappedPatches) {
  const cv::Mat image = test::randomTexture(640, 480, 22);
  const cv::Mat other = test::randomTexture(640, 480, 23);
  const std::vector<cv::Point2f> corners = FeatureDetector(DetectorConfig{}).detect(image, {});
  AffineRefiner refiner(RefineConfig{});
  const int half = RefineConfig{}.window_px / 2;
  int clean_ok = 0, occluded_rejected = 0, swapped_rejected = 0, n = 0;
  for (const cv::Point2f& p : corners) {
    const Eigen::Vector2d x0(p.x + 0.0, p.y + 0.0);
    const auto tmpl = refiner.makeTemplate(image, x0);
    if (!tmpl) continue;
    ++n;
    AffineWarp init;
    init.t = x0 + Eigen::Vector2d(0.3, -0.2);
    clean_ok += refiner.refine(*tmpl, image, init).status == RefineStatus::kOk;
    // Occluded: the left 60 % of the window (and what lies left of it) replaced by another surface, as at a
    // silhouette moving over the feature.
    cv::Mat occluded = image.clone();
    const int u = static_cast<int>(std::lround(p.x)), v = static_cast<int>(std::lround(p.y));
    const cv::Rect left(std::max(0, u - half - 20), std::max(0, v - half - 20), 0, 0);
    const cv::Rect region(left.x, left.y, std::min(u + 2 - left.x, image.cols - left.x),
                          std::min(2 * half + 41, image.rows - left.y));
    other(region).copyTo(occluded(region));
    occluded_rejected += refiner.refine(*tmpl, occluded, init).rejected();
    // Swapped: a different patch entirely (the track jumped to another corner).
    swapped_rejected += refiner.refine(*tmpl, other, init).rejected();
  }
  ASSERT_GT(n, 100);
  std::printf("[refiner] %d patches: clean accepted %d, occluded rejected %d, swapped rejected %d\n", n, clean_ok,
              occluded_rejected, swapped_rejected);
  EXPECT_EQ(clean_ok, n);
  EXPECT_GE(occluded_rejected, 0.95 * n);
  EXPECT_GE(swapped_rejected, 0.99 * n);
}

TEST(AffineRefiner, NoDriftOnSlowlyScalingPlaneOver100Frames) {
  // A textured plane approached slowly: frame k is the texture scaled by 1 + 0.004 k about a drifting centre
  // (an exact affine map of frame 0), with sensor noise. LK frame to frame accumulates a random walk; the
  // refinement against the first frame must not.
  const cv::Mat base = test::randomTexture(640, 480, 24);
  const Eigen::Vector2d c(320.0, 240.0);
  TrackerConfig tc;
  FeatureTracker tracker(tc);
  AffineRefiner refiner(RefineConfig{});
  std::vector<cv::Point2f> seeds;
  for (const cv::Point2f& p : FeatureDetector(DetectorConfig{}).detect(base, {}))
    if (std::abs(p.x - c.x()) < 180.0 && std::abs(p.y - c.y()) < 130.0) seeds.push_back(p);
  ASSERT_GT(seeds.size(), 40u);
  std::vector<std::shared_ptr<const AffineTemplate>> tmpl;
  for (const cv::Point2f& p : seeds) tmpl.push_back(refiner.makeTemplate(base, Eigen::Vector2d(p.x, p.y)));
  std::vector<cv::Point2f> lk = seeds, refined = seeds;
  std::vector<Eigen::Matrix2d> A(seeds.size(), Eigen::Matrix2d::Identity());
  std::vector<bool> alive_lk(seeds.size(), true), alive_ref(seeds.size(), true);
  ImagePyramid prev = tracker.buildPyramid(base);
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 2.0f);
  double rms_lk = 0.0, rms_ref = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const double s = 1.0 + 0.004 * k;
    const cv::Matx23d M = affineAbout(c, s, 0.002 * k, 0.0, Eigen::Vector2d(0.37 * k, -0.21 * k));
    cv::Mat f;
    base.convertTo(f, CV_32FC1);
    cv::warpAffine(f, f, cv::Mat(M), base.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
    for (int r = 0; r < f.rows; ++r)
      for (int q = 0; q < f.cols; ++q) f.at<float>(r, q) += noise(rng);
    cv::Mat cur;
    f.convertTo(cur, CV_8UC1);
    const ImagePyramid pyr = tracker.buildPyramid(cur);
    std::vector<cv::Point2f> out_lk, out_ref;
    const std::vector<TrackStatus> st_lk = tracker.track(prev, pyr, lk, lk, out_lk);
    const std::vector<TrackStatus> st_ref = tracker.track(prev, pyr, refined, refined, out_ref);
    double sum_lk = 0.0, sum_ref = 0.0;
    int n_lk = 0, n_ref = 0;
    for (size_t i = 0; i < seeds.size(); ++i) {
      const Eigen::Vector2d truth = apply(M, Eigen::Vector2d(seeds[i].x, seeds[i].y));
      alive_lk[i] = alive_lk[i] && st_lk[i] == TrackStatus::kOk;
      alive_ref[i] = alive_ref[i] && st_ref[i] == TrackStatus::kOk && tmpl[i];
      if (alive_ref[i]) {
        AffineWarp init;
        init.A = A[i];
        init.t = Eigen::Vector2d(out_ref[i].x, out_ref[i].y);
        const RefineResult r = refiner.refine(*tmpl[i], cur, init);
        alive_ref[i] = r.status == RefineStatus::kOk;
        out_ref[i] = cv::Point2f(static_cast<float>(r.warp.t.x()), static_cast<float>(r.warp.t.y()));
        A[i] = r.warp.A;
      }
      if (alive_lk[i]) {
        sum_lk += (truth - Eigen::Vector2d(out_lk[i].x, out_lk[i].y)).squaredNorm();
        ++n_lk;
      }
      if (alive_ref[i]) {
        sum_ref += (truth - Eigen::Vector2d(out_ref[i].x, out_ref[i].y)).squaredNorm();
        ++n_ref;
      }
    }
    lk = out_lk;
    refined = out_ref;
    prev = pyr;
    rms_lk = std::sqrt(sum_lk / std::max(1, n_lk));
    rms_ref = std::sqrt(sum_ref / std::max(1, n_ref));
    if (k % 25 == 0)
      std::printf("[refiner drift] frame %3d scale %.2f: LK only rms %.3f px (%d alive), refined rms %.3f px (%d)\n",
                  k, s, rms_lk, n_lk, rms_ref, n_ref);
    ASSERT_GT(n_ref, static_cast<int>(0.9 * seeds.size())) << "frame " << k;
  }
  // Measured: LK alone 1.17 px after 100 frames (growing ~linearly), refined 0.03-0.04 px throughout (noise
  // 2 gray levels, and cv::warpAffine's 1/32 px coordinate quantization in the frames themselves).
  EXPECT_LT(rms_ref, 0.06);
  EXPECT_LT(rms_ref, 0.2 * rms_lk);
}

TEST(AffineRefiner, ConfigValidation) {
  RefineConfig c;
  c.window_px = 14;
  EXPECT_THROW(c.validate(), InputError);
  c = RefineConfig{};
  c.max_dissimilarity = 0.0;
  EXPECT_THROW(c.validate(), InputError);
  c = RefineConfig{};
  c.min_scale = 1.2;
  EXPECT_THROW(c.validate(), InputError);
  const FrontendConfig f = loadFrontendConfig(YAML::Load("refine: {enabled: false, window_px: 11}"), "cfg.yaml");
  EXPECT_EQ(f.refine.enabled, std::optional<bool>(false));
  EXPECT_EQ(f.refine.window_px, 11);
  EXPECT_THROW(loadFrontendConfig(YAML::Load("refine: {windw_px: 11}"), "cfg.yaml"), InputError);
  const FrontendConfig back = loadFrontendConfig(toYaml(f), "roundtrip");
  EXPECT_EQ(back.refine.enabled, std::optional<bool>(false));
  EXPECT_EQ(back.refine.window_px, 11);
}

}  // namespace
}  // namespace gvins
