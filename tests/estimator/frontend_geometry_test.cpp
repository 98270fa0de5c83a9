#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "gvins/common/error.h"
#include "gvins/estimator/frontend/frontend_config.h"
#include "gvins/estimator/frontend/keyframe_selector.h"
#include "gvins/estimator/frontend/tracking_log.h"
#include "gvins/estimator/frontend/triangulator.h"
#include "../common/scratch_dir.h"

namespace gvins {
namespace {

Eigen::Isometry3d pose(const Eigen::Vector3d& p, const Eigen::Vector3d& rotvec) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p;
  if (rotvec.norm() > 0) T.linear() = Eigen::AngleAxisd(rotvec.norm(), rotvec.normalized()).toRotationMatrix();
  return T;
}

TriangulationView view(const Eigen::Isometry3d& T_w_c, const Eigen::Vector3d& p_w) {
  return {T_w_c, (T_w_c.inverse() * p_w).normalized()};
}

TEST(Triangulator, ExactBearingsGiveExactPoint) {
  const Triangulator tri(KeyframeConfig{}, 400.0);
  const Eigen::Vector3d p_w(1.0, -0.5, 12.0);
  const Eigen::Isometry3d a = pose({0, 0, 0}, {0.01, 0.02, -0.01});
  const Eigen::Isometry3d b = pose({0.8, 0.1, 0.3}, {-0.02, 0.05, 0.01});
  const Triangulation r = tri.triangulate({view(a, p_w), view(b, p_w)});
  ASSERT_EQ(r.status, TriangulationStatus::kOk);
  EXPECT_LT((r.p_w - p_w).norm(), 1e-9);
  EXPECT_NEAR(r.anchor_depth, (a.inverse() * p_w).z(), 1e-9);
  EXPECT_LT(r.max_reprojection_px, 1e-6);
}

TEST(Triangulator, NoisyBearingsAccuracyMatchesGeometry) {
  // 0.3 px bearing noise, 1 m baseline, points at 5..30 m over 3 views: depth error ~ z^2 sigma / (f b).
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 0.3 / 400.0);
  std::uniform_real_distribution<double> ux(-4, 4), uz(5, 30);
  const Triangulator tri(KeyframeConfig{}, 400.0);
  const std::vector<Eigen::Isometry3d> poses = {pose({0, 0, 0}, {0, 0, 0}), pose({0.5, 0, 0.2}, {0, 0.02, 0}),
                                                pose({1.0, 0.05, 0.4}, {0.01, 0.04, 0})};
  double sum2_rel = 0.0;
  int ok = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p_w(ux(rng), ux(rng) * 0.5, uz(rng));
    std::vector<TriangulationView> views;
    for (const Eigen::Isometry3d& T : poses) {
      Eigen::Vector3d b = T.inverse() * p_w;
      b /= b.z();
      b.x() += n(rng);
      b.y() += n(rng);
      views.push_back({T, b.normalized()});
    }
    const Triangulation r = tri.triangulate(views);
    if (r.status == TriangulationStatus::kLowParallax) continue;
    ASSERT_EQ(r.status, TriangulationStatus::kOk) << "point " << i;
    // First-order depth σ: z² σ_disparity / b⊥, with b⊥ the anchor->last baseline perpendicular to the ray and
    // σ_disparity = √2 σ_angle (both end views are noisy; the middle view only helps).
    const double z = p_w.z();
    const Eigen::Vector3d ray = p_w.normalized();
    const Eigen::Vector3d baseline = poses.back().translation() - poses.front().translation();
    const double b_perp = (baseline - baseline.dot(ray) * ray).norm();
    const double expected_sigma = std::sqrt(2.0) * z * z * (0.3 / 400.0) / b_perp;
    EXPECT_LT(std::abs(r.anchor_depth - z), 5.0 * expected_sigma + 1e-6);
    sum2_rel += std::pow((r.anchor_depth - z) / z, 2);
    ++ok;
  }
  EXPECT_GT(ok, 100);
  EXPECT_LT(std::sqrt(sum2_rel / ok), 0.02);
}

TEST(Triangulator, RejectsLowParallaxDepthRangeAndInconsistentViews) {
  const Triangulator tri(KeyframeConfig{}, 400.0);
  const Eigen::Isometry3d a = pose({0, 0, 0}, {0, 0, 0});
  // Pure rotation: no parallax however large the rotation.
  const Eigen::Vector3d far(2, 1, 20);
  EXPECT_EQ(tri.triangulate({view(a, far), view(pose({0, 0, 0}, {0, 0.2, 0}), far)}).status,
            TriangulationStatus::kLowParallax);
  // Too near (0.5 m) and too far (300 m, with a large baseline so the parallax suffices).
  const Eigen::Vector3d near(0.05, 0.02, 0.5);
  EXPECT_EQ(tri.triangulate({view(a, near), view(pose({0.3, 0, 0}, {0, 0, 0}), near)}).status,
            TriangulationStatus::kDepthOutOfRange);
  const Eigen::Vector3d very_far(10, 0, 300);
  EXPECT_EQ(tri.triangulate({view(a, very_far), view(pose({30, 0, 0}, {0, 0, 0}), very_far)}).status,
            TriangulationStatus::kDepthOutOfRange);
  // A third view that saw something else (3 px off): reprojection outlier.
  const Eigen::Vector3d p(1, 0.5, 10);
  const Eigen::Isometry3d b = pose({0.5, 0, 0}, {0, 0, 0}), c = pose({1.0, 0, 0}, {0, 0, 0});
  TriangulationView bad = view(c, p);
  Eigen::Vector3d x = bad.bearing / bad.bearing.z();
  x.y() += 3.0 / 400.0;
  bad.bearing = x.normalized();
  EXPECT_EQ(tri.triangulate({view(a, p), view(b, p), bad}).status, TriangulationStatus::kReprojection);
  EXPECT_EQ(tri.triangulate({view(a, p), view(b, p), view(c, p)}).status, TriangulationStatus::kOk);
}

TEST(Triangulator, ParallaxCompensatesRotation) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.1, 1, 0).normalized()).toRotationMatrix();
  const Eigen::Vector3d b_ref = Eigen::Vector3d(0.1, -0.2, 1).normalized();
  EXPECT_NEAR(rotationCompensatedParallaxPx(R, b_ref, R * b_ref, 500.0), 0.0, 1e-9);
  const Eigen::Vector3d b_cur = (R * b_ref / (R * b_ref).z() + Eigen::Vector3d(0.02, 0, 0)).normalized();
  EXPECT_NEAR(rotationCompensatedParallaxPx(R, b_ref, b_cur, 500.0), 10.0, 1e-6);
}

TEST(KeyframeSelector, ParallaxIntervalAndObservationFrames) {
  KeyframeSelector s(KeyframeConfig{});
  const TimeNs ms = 1'000'000;
  EXPECT_EQ(s.decide(0, 0.0), FrameType::kKeyframe);               // first frame
  EXPECT_EQ(s.decide(50 * ms, 50.0), FrameType::kNone);            // parallax but < 0.08 s
  EXPECT_EQ(s.decide(100 * ms, 25.0), FrameType::kKeyframe);
  EXPECT_EQ(s.decide(200 * ms, 19.0), FrameType::kNone);
  EXPECT_EQ(s.decide(574 * ms, 19.0), FrameType::kNone);           // 0.474 s < 0.475 s
  EXPECT_EQ(s.decide(575 * ms, 19.0), FrameType::kObservation);    // 0.95 x 0.5 s
  EXPECT_EQ(s.decide(600 * ms, 19.0), FrameType::kNone);           // interval restarts
  EXPECT_EQ(s.decide(700 * ms, 21.0), FrameType::kKeyframe);
  EXPECT_EQ(*s.lastKeyframeTime(), 700 * ms);
  s.reset();
  EXPECT_EQ(s.decide(800 * ms, 0.0), FrameType::kKeyframe);
}

TEST(FrontendConfig, YamlLoaderFillsValidatesAndRejectsUnknownKeys) {
  const YAML::Node ok = YAML::Load(
      "detector: {max_features: 150, grid_cell_px: 160}\n"
      "tracker: {backward_check_px: 0.4, use_ins_prediction: false}\n"
      "keyframe: {min_parallax_px: 10}\n");
  const FrontendConfig c = loadFrontendConfig(ok, "cfg.yaml");
  EXPECT_EQ(c.detector.max_features, 150);
  EXPECT_EQ(c.detector.grid_cell_px, 160);
  EXPECT_DOUBLE_EQ(c.tracker.backward_check_px, 0.4);
  EXPECT_FALSE(c.tracker.use_ins_prediction);
  EXPECT_DOUBLE_EQ(c.keyframe.min_parallax_px, 10.0);
  EXPECT_EQ(c.tracker.window_px, 21);  // default kept

  auto message = [](const char* text) {
    try {
      loadFrontendConfig(YAML::Load(text), "cfg.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("detector: {max_feature: 3}").find("frontend.detector.max_feature"), std::string::npos);
  EXPECT_NE(message("trackr: {}").find("frontend.trackr"), std::string::npos);
  EXPECT_NE(message("tracker: {window_px: abc}").find("frontend.tracker.window_px"), std::string::npos);
  EXPECT_NE(message("tracker: {window_px: 20}").find("window_px"), std::string::npos);  // must be odd
  EXPECT_NE(message("keyframe: {min_depth_m: 5, max_depth_m: 2}").find("max_depth_m"), std::string::npos);

  // Round trip through toYaml.
  const FrontendConfig back = loadFrontendConfig(toYaml(c), "roundtrip");
  EXPECT_EQ(back.detector.max_features, 150);
  EXPECT_FALSE(back.tracker.use_ins_prediction);
}

TEST(TrackingLogWriter, WritesOneLinePerKeyframe) {
  const std::string path = test::freshScratchDir("tracking_log") + "/tracking.txt";
  {
    TrackingLogWriter w(path);
    FrameResult r;
    r.t = fromWeekSow(2200, 1234.5);
    r.type = FrameType::kKeyframe;
    r.parallax_px = 21.5;
    r.observations.resize(3);
    r.new_features = 2;
    r.lost = 1;
    r.timing.total_ms = 4.25;
    w.write(r);
    r.type = FrameType::kNone;
    w.write(r);  // ignored
    r.type = FrameType::kObservation;
    w.write(r);
  }
  std::ifstream in(path);
  std::string header, l1, l2, l3;
  std::getline(in, header);
  std::getline(in, l1);
  std::getline(in, l2);
  EXPECT_FALSE(std::getline(in, l3));
  EXPECT_EQ(header[0], '#');
  std::istringstream s(l1);
  double sow, parallax, ms;
  char type;
  int features, landmarks, fresh, lost, rb, rr, rt;
  s >> sow >> type >> parallax >> features >> landmarks >> fresh >> lost >> rb >> rr >> rt >> ms;
  EXPECT_NEAR(sow, 1234.5, 1e-6);
  EXPECT_EQ(type, 'K');
  EXPECT_NEAR(parallax, 21.5, 1e-9);
  EXPECT_EQ(features, 3);
  EXPECT_EQ(fresh, 2);
  EXPECT_EQ(lost, 1);
  EXPECT_NEAR(ms, 4.25, 1e-9);
  EXPECT_EQ(l2[l2.find(' ') + 1], 'O');
  EXPECT_THROW(TrackingLogWriter("/nonexistent/dir/tracking.txt"), InputError);
}

}  // namespace
}  // namespace gvins
