#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include <opencv2/video/tracking.hpp>

#include "frontend_test_images.h"
#include "gvins/estimator/frontend/feature_detector.h"
#include "gvins/estimator/frontend/feature_tracker.h"

namespace gvins {
namespace {

struct Pair {
  cv::Mat prev, cur;
  cv::Matx33d H;  // prev px -> cur px (exact)
};

/// A textured plane seen from two poses is an exact homography; here a rotation by 2 deg about the centre,
/// 1.5 % zoom, a perspective tilt and a shift of (dx, dy) px.
Pair makePair(double dx, double dy, uint32_t seed) {
  Pair p;
  p.prev = test::randomTexture(1280, 1024, seed);
  const double a = 2.0 * M_PI / 180.0, s = 1.015;
  const cv::Matx33d C(1, 0, -640, 0, 1, -512, 0, 0, 1);
  const cv::Matx33d Ci(1, 0, 640, 0, 1, 512, 0, 0, 1);
  const cv::Matx33d R(s * std::cos(a), -s * std::sin(a), dx, s * std::sin(a), s * std::cos(a), dy, 2e-6, -1e-6, 1);
  p.H = Ci * R * C;
  p.cur = test::warpByHomography(p.prev, p.H);
  return p;
}

double rmsError(const std::vector<cv::Point2f>& prev, const std::vector<cv::Point2f>& cur,
                const std::vector<TrackStatus>& status, const cv::Matx33d& H, int* n_ok) {
  double sum2 = 0.0;
  *n_ok = 0;
  for (size_t i = 0; i < prev.size(); ++i) {
    if (status[i] != TrackStatus::kOk) continue;
    const cv::Point2f t = test::applyHomography(H, prev[i]);
    sum2 += (t.x - cur[i].x) * (t.x - cur[i].x) + (t.y - cur[i].y) * (t.y - cur[i].y);
    ++*n_ok;
  }
  return *n_ok ? std::sqrt(sum2 / *n_ok) : 1e9;
}

TEST(FeatureTracker, AccurateOnKnownHomographyWithAndWithoutPrediction) {
  const Pair pair = makePair(14.0, -9.0, 11);
  const std::vector<cv::Point2f> prev_px = FeatureDetector(DetectorConfig{}).detect(pair.prev, {});
  ASSERT_GT(prev_px.size(), 150u);
  FeatureTracker tracker(TrackerConfig{});
  const ImagePyramid p0 = tracker.buildPyramid(pair.prev), p1 = tracker.buildPyramid(pair.cur);

  // Unpredicted (guess = previous pixel): the pyramid must bridge ~20 px.
  std::vector<cv::Point2f> cur_px;
  std::vector<TrackStatus> status = tracker.track(p0, p1, prev_px, prev_px, cur_px);
  int n_ok = 0;
  const double rms_plain = rmsError(prev_px, cur_px, status, pair.H, &n_ok);
  EXPECT_GT(n_ok, static_cast<int>(0.9 * prev_px.size()));
  EXPECT_LT(rms_plain, 0.3);

  // Predicted to within ~1 px (what the INS gives).
  std::vector<cv::Point2f> guess;
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  for (const cv::Point2f& q : prev_px) guess.push_back(test::applyHomography(pair.H, q) + cv::Point2f(noise(rng), noise(rng)));
  status = tracker.track(p0, p1, prev_px, guess, cur_px);
  const double rms_pred = rmsError(prev_px, cur_px, status, pair.H, &n_ok);
  EXPECT_GT(n_ok, static_cast<int>(0.9 * prev_px.size()));
  EXPECT_LT(rms_pred, 0.3);
  RecordProperty("rms_plain_px", std::to_string(rms_plain));
  RecordProperty("rms_predicted_px", std::to_string(rms_pred));
}

TEST(FeatureTracker, BackwardCheckRejectsOccludedFeatures) {
  Pair pair = makePair(6.0, 4.0, 12);
  // Replace a region of the current image by unrelated texture: features there have no true match.
  const cv::Rect occluder(300, 250, 400, 300);
  test::randomTexture(occluder.width, occluder.height, 99).copyTo(pair.cur(occluder));
  const std::vector<cv::Point2f> prev_px = FeatureDetector(DetectorConfig{}).detect(pair.prev, {});
  FeatureTracker tracker(TrackerConfig{});
  const ImagePyramid p0 = tracker.buildPyramid(pair.prev), p1 = tracker.buildPyramid(pair.cur);
  std::vector<cv::Point2f> cur_px;
  const std::vector<TrackStatus> status = tracker.track(p0, p1, prev_px, prev_px, cur_px);
  int inside = 0, inside_ok = 0, outside = 0, outside_ok = 0, wrong_ok = 0;
  for (size_t i = 0; i < prev_px.size(); ++i) {
    const cv::Point2f t = test::applyHomography(pair.H, prev_px[i]);
    // Deep inside the occluder (its whole LK window is replaced).
    const bool occluded = t.x > occluder.x + 15 && t.y > occluder.y + 15 && t.x < occluder.br().x - 15 &&
                          t.y < occluder.br().y - 15;
    const bool clear = !cv::Rect(occluder.x - 15, occluder.y - 15, occluder.width + 30, occluder.height + 30)
                            .contains(cv::Point(static_cast<int>(t.x), static_cast<int>(t.y)));
    const bool ok = status[i] == TrackStatus::kOk;
    if (occluded) {
      ++inside;
      inside_ok += ok;
    }
    if (clear) {
      ++outside;
      outside_ok += ok;
    }
    if (ok && cv::norm(t - cur_px[i]) > 1.0) ++wrong_ok;
  }
  ASSERT_GT(inside, 10);
  EXPECT_EQ(inside_ok, 0);
  EXPECT_GT(outside_ok, static_cast<int>(0.9 * outside));
  EXPECT_EQ(wrong_ok, 0);
}

TEST(FeatureTracker, RansacRejectsInjectedOutliers) {
  // Random 3-D points seen from two known poses; 15 % of the correspondences displaced by 4-30 px.
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> ux(-8, 8), uz(4, 40), mag(4, 30), ang(0, 2 * M_PI);
  const double f = 800.0;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.03, Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.3, -0.05, 0.1);
  std::vector<cv::Point2f> a, b;
  std::vector<bool> injected;
  std::vector<double> epipolar_px;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(ux(rng), ux(rng) * 0.6, uz(rng));
    const Eigen::Vector3d q = R * p + t;
    a.emplace_back(static_cast<float>(f * p.x() / p.z()), static_cast<float>(f * p.y() / p.z()));
    cv::Point2f bq(static_cast<float>(f * q.x() / q.z()), static_cast<float>(f * q.y() / q.z()));
    const bool bad = i % 7 == 3;
    if (bad) {
      const double m = mag(rng), th = ang(rng);
      bq += cv::Point2f(static_cast<float>(m * std::cos(th)), static_cast<float>(m * std::sin(th)));
    }
    b.push_back(bq);
    // Epipolar distance of the (possibly displaced) point to the true epipolar line, in pixels.
    const Eigen::Vector3d xa(a.back().x / f, a.back().y / f, 1.0), xb(bq.x / f, bq.y / f, 1.0);
    Eigen::Matrix3d tx;
    tx << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
    const Eigen::Vector3d line = tx * R * xa;
    epipolar_px.push_back(f * std::abs(xb.dot(line)) / line.head<2>().norm());
    injected.push_back(bad);
  }
  FeatureTracker tracker(TrackerConfig{});
  const std::vector<bool> inlier = tracker.ransacInliers(a, b);
  int kept_bad = 0, lost_good = 0, n_detectable = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    // An outlier displaced along its epipolar line is invisible to any two-view test: only those off the line
    // by more than twice the threshold count as detectable.
    const bool detectable = injected[i] && epipolar_px[i] > 2.0 * tracker.config().ransac_threshold_px;
    n_detectable += detectable;
    kept_bad += detectable && inlier[i];
    lost_good += !injected[i] && !inlier[i];
  }
  ASSERT_GT(n_detectable, 20);
  EXPECT_EQ(kept_bad, 0);
  EXPECT_LE(lost_good, 3);
}

/// Forward and backward LK with OpenCV's own derivative pyramids (computed over every pixel): the reference the
/// tracker's lazily filled derivative tiles must reproduce bit for bit.
std::vector<TrackStatus> referenceTrack(const TrackerConfig& c, const cv::Mat& prev, const cv::Mat& cur,
                                        const std::vector<cv::Point2f>& prev_px, std::vector<cv::Point2f>& cur_px) {
  const cv::Size w(c.window_px, c.window_px);
  std::vector<cv::Mat> p0, p1;
  cv::buildOpticalFlowPyramid(prev, p0, w, c.max_pyramid_level, true);
  cv::buildOpticalFlowPyramid(cur, p1, w, c.max_pyramid_level, true);
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, c.max_iterations, c.epsilon_px);
  std::vector<uchar> fwd, bwd;
  cur_px = prev_px;
  cv::calcOpticalFlowPyrLK(p0, p1, prev_px, cur_px, fwd, cv::noArray(), w, c.max_pyramid_level, criteria,
                           cv::OPTFLOW_USE_INITIAL_FLOW);
  std::vector<cv::Point2f> back = prev_px;
  cv::calcOpticalFlowPyrLK(p1, p0, cur_px, back, bwd, cv::noArray(), w, c.backward_max_pyramid_level, criteria,
                           cv::OPTFLOW_USE_INITIAL_FLOW);
  std::vector<TrackStatus> status(prev_px.size(), TrackStatus::kLost);
  for (size_t i = 0; i < prev_px.size(); ++i) {
    if (!fwd[i]) continue;
    const cv::Point2f& p = cur_px[i];
    const float b = static_cast<float>(c.border_px);
    if (!(p.x >= b && p.y >= b && p.x <= static_cast<float>(cur.cols - 1) - b &&
          p.y <= static_cast<float>(cur.rows - 1) - b)) {
      status[i] = TrackStatus::kBorder;
      continue;
    }
    if (!bwd[i]) continue;
    status[i] = cv::norm(back[i] - prev_px[i]) <= c.backward_check_px ? TrackStatus::kOk : TrackStatus::kBackward;
  }
  return status;
}

TEST(FeatureTracker, LazyDerivativesReproduceOpenCvPyramidExactly) {
  const Pair pair = makePair(9.0, -5.0, 13);
  std::vector<cv::Point2f> prev_px = FeatureDetector(DetectorConfig{}).detect(pair.prev, {});
  // Points at and beyond the edges, where the derivative border (zero) and the reflected image border matter.
  for (const cv::Point2f& q : {cv::Point2f(0.3f, 0.2f), cv::Point2f(2.5f, 500.0f), cv::Point2f(1279.0f, 1023.0f),
                               cv::Point2f(1276.4f, 3.7f), cv::Point2f(640.0f, 1022.5f), cv::Point2f(-3.0f, 10.0f)})
    prev_px.push_back(q);
  for (const TrackerConfig& c : {TrackerConfig{}, [] {
                                   TrackerConfig t;
                                   t.window_px = 21;
                                   t.max_iterations = 30;
                                   t.backward_max_pyramid_level = 1;
                                   return t;
                                 }()}) {
    FeatureTracker tracker(c);
    const ImagePyramid p0 = tracker.buildPyramid(pair.prev), p1 = tracker.buildPyramid(pair.cur);
    std::vector<cv::Point2f> cur_px, ref_px;
    const std::vector<TrackStatus> status = tracker.track(p0, p1, prev_px, prev_px, cur_px);
    const std::vector<TrackStatus> ref = referenceTrack(c, pair.prev, pair.cur, prev_px, ref_px);
    ASSERT_EQ(status.size(), ref.size());
    int mismatches = 0;
    for (size_t i = 0; i < status.size(); ++i)
      if (status[i] != ref[i] || (status[i] == TrackStatus::kOk && cur_px[i] != ref_px[i])) ++mismatches;
    EXPECT_EQ(mismatches, 0) << "window " << c.window_px;
  }
}

TEST(FeatureTracker, RecycledPyramidStorageGivesTheSameTracks) {
  const Pair a = makePair(5.0, 3.0, 14), b = makePair(-4.0, 6.0, 15);
  const std::vector<cv::Point2f> px = FeatureDetector(DetectorConfig{}).detect(b.prev, {});
  FeatureTracker tracker(TrackerConfig{});
  std::vector<cv::Point2f> fresh, recycled;
  {
    const ImagePyramid q0 = tracker.buildPyramid(b.prev), q1 = tracker.buildPyramid(b.cur);
    tracker.track(q0, q1, px, px, fresh);
  }
  // Fill the pool with other images (and their derivative tiles), release them, then build again.
  for (int k = 0; k < 3; ++k) {
    const ImagePyramid p0 = tracker.buildPyramid(a.prev), p1 = tracker.buildPyramid(a.cur);
    std::vector<cv::Point2f> tmp;
    tracker.track(p0, p1, px, px, tmp);
  }
  const ImagePyramid held = tracker.buildPyramid(a.prev);  // held: its storage must not be reused below
  const ImagePyramid q0 = tracker.buildPyramid(b.prev), q1 = tracker.buildPyramid(b.cur);
  EXPECT_NE(q0.buffers, held.buffers);
  EXPECT_NE(q1.buffers, held.buffers);
  tracker.track(q0, q1, px, px, recycled);
  EXPECT_EQ(fresh, recycled);
}

TEST(FeatureTracker, EmptyInputsAreHandled) {
  FeatureTracker tracker(TrackerConfig{});
  const cv::Mat black(480, 640, CV_8UC1, cv::Scalar(0));
  const ImagePyramid p = tracker.buildPyramid(black);
  std::vector<cv::Point2f> cur;
  EXPECT_TRUE(tracker.track(p, p, {}, {}, cur).empty());
  EXPECT_TRUE(tracker.ransacInliers({}, {}).empty());
}

}  // namespace
}  // namespace gvins
