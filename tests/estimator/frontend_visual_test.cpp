#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "frontend_sequence.h"

namespace gvins {
namespace {

// Body trajectories (world: x forward, y right, z down; body FRD).
Eigen::Isometry3d forwardMotion(double t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(2.0 * t, 0.3 * std::sin(1.5 * t), 0.05 * std::sin(2.0 * t));
  T.linear() = (Eigen::AngleAxisd(0.1 * std::sin(t), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.02 * std::sin(3.0 * t), Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return T;
}

Eigen::Isometry3d pureRotation(double t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(5.0, 0.0, 0.0);
  T.linear() = (Eigen::AngleAxisd(0.3 * (t - 1.0), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.05 * std::sin(4.0 * t), Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return T;
}

// A vehicle at 3 m/s crossing a speed bump at t = 1.6 s: a damped pitch oscillation of up to 3 rad/s, seen by a
// 10 Hz camera (the rate of the IC-GVINS datasets): up to ~100 px of image motion per frame. Paper Fig. 11
// shows how unaided tracking then loses its landmarks.
Eigen::Isometry3d speedBump(double t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const double tb = t - 1.6;
  const double envelope = tb > 0.0 ? std::exp(-2.0 * tb) : 0.0;
  const double amp = 0.12, freq = 4.0;  // rad, Hz: peak pitch rate 3 rad/s
  const double pitch = amp * envelope * std::sin(2.0 * M_PI * freq * tb);
  const double heave = -0.05 * envelope * std::sin(2.0 * M_PI * freq * tb);
  T.translation() = Eigen::Vector3d(3.0 * t, 0.0, heave);
  T.linear() = (Eigen::AngleAxisd(0.03 * std::sin(t), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(0.6 * pitch, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

// One scene object shared by the tests on the plain corridor, so the frame cache of runSequence() is reused.
test::Scene& corridor() {
  static test::Scene scene = test::Scene::corridor(7);
  return scene;
}

void print(const char* name, const test::SequenceStats& s) {
  std::printf("[%s] frames %d kf %d obs %d resets %d | step rms %.3f px over %d, wrong steps %d | "
              "accumulated rms %.3f px over %d | >2px %d / %d | landmarks %d "
              "inv-depth rel median %.4f p90 %.4f rms %.4f max %.4f | moving det %d tri %d | features min %d mean %.1f\n",
              name, s.frames, s.keyframes, s.observation_frames, s.resets, s.rms_step_error_px, s.step_observations,
              s.wrong_steps, s.rms_error_px, s.tracked_observations,
              s.wrong_tracks, s.checked_tracks, s.landmarks_created, s.median_depth_rel, s.p90_depth_rel, s.rms_inverse_depth_rel, s.max_depth_rel,
              s.moving_detected, s.moving_triangulated, s.min_features, s.mean_features);
  std::printf("[%s] accumulated (vs birth point, all static obs): rms %.3f px over %d non-wrong, wrong (>1 px or "
              "occluded) %.2f %% of %d, >2 px %.2f %%, occluded %d\n",
              name, s.acc_rms_px, s.acc_observations - s.acc_wrong, 100.0 * s.acc_wrong / std::max(1, s.acc_observations),
              s.acc_observations, 100.0 * s.acc_wrong_2px / std::max(1, s.acc_observations), s.acc_occluded);
}

/// Frame-to-frame LK alone (no alignment against a reference patch).
FrontendConfig lkOnly() {
  FrontendConfig c;
  c.refine.enabled = false;
  return c;
}

/// Aligned against the patch of the first detection for the whole track (no renewal at keyframes).
FrontendConfig withRefinement() {
  FrontendConfig c;
  c.refine.enabled = true;
  c.refine.renew_at_keyframes = false;
  return c;
}

TEST(VisualFrontend, TracksAndTriangulatesAccuratelyOnForwardMotion) {
  test::Scene& scene = corridor();
  const test::SequenceStats s = test::runSequence(scene, &forwardMotion, 40, FrontendConfig{});
  print("forward", s);
  EXPECT_EQ(s.resets, 0);
  EXPECT_GE(s.keyframes, 4);
  // Tracker accuracy: each frame-to-frame step against the true image of the previous pixel, rms at most 0.3 px,
  // and wrong matches (a step off by > 1 px) at most 1 %.
  EXPECT_GT(s.step_observations, 4000);
  EXPECT_LE(s.rms_step_error_px, 0.3);
  EXPECT_LE(s.wrong_steps, s.step_observations / 100);
  // The error against the birth point accumulates as a random walk over a track's life (40 frames here);
  // reported, not asserted at 0.3 px (it is ~0.9 px). Triangulation: median inverse-depth error.
  EXPECT_GT(s.landmarks_created, 50);
  EXPECT_LT(s.median_depth_rel, 0.05);
}

// Drift-free tracks (RefineConfig): the accumulated error against the birth point, which is what one landmark =
// one 3-D point needs, with and without the affine refinement against the first-detection patch.
TEST(VisualFrontend, RefinementRemovesAccumulatedDriftOnForwardMotion) {
  test::Scene& scene = corridor();
  const test::SequenceStats lk = test::runSequence(scene, &forwardMotion, 40, lkOnly());
  const test::SequenceStats ref = test::runSequence(scene, &forwardMotion, 40, withRefinement());
  print("forward LK only", lk);
  print("forward refined", ref);
  // Measured: LK only 43 % of the observations > 1 px from the birth point's image (rms of the rest 0.50 px);
  // refined 4.2 % (0.19 px), inverse-depth median error 1.5 % -> 0.09 %. Asserted with ~1.5x margin.
  ASSERT_GT(ref.acc_observations, 4000);
  EXPECT_LE(ref.acc_wrong, ref.acc_observations * 6 / 100);
  EXPECT_LE(ref.acc_wrong * 5, lk.acc_wrong);
  EXPECT_LT(ref.acc_rms_px, 0.27);
  EXPECT_LT(ref.acc_rms_px, lk.acc_rms_px);
  EXPECT_LE(ref.rms_step_error_px, 0.2);
  EXPECT_LE(ref.wrong_steps, ref.step_observations / 100);
  EXPECT_GT(ref.landmarks_created, lk.landmarks_created * 9 / 10);  // no collapse (measured 255 vs 245)
  EXPECT_GT(ref.min_features, 100);                                 // measured 123 (LK only 138)
  EXPECT_LT(ref.median_depth_rel, 0.005);
}

// The reference patch renewed at every keyframe (RefineConfig::renew_at_keyframes): a track is aligned against
// the patch of its latest keyframe, so the warp stays small and a failed alignment keeps the LK position instead
// of dropping the track. The accumulated error is then one alignment error per keyframe.
TEST(VisualFrontend, RenewedReferenceKeepsTracksAndBoundsDrift) {
  test::Scene& scene = corridor();
  FrontendConfig renew;
  renew.refine.enabled = true;
  ASSERT_TRUE(renew.refine.renew_at_keyframes);  // the mode refinement runs in unless told otherwise
  const test::SequenceStats lk = test::runSequence(scene, &forwardMotion, 40, lkOnly());
  const test::SequenceStats ref = test::runSequence(scene, &forwardMotion, 40, renew);
  print("forward LK only", lk);
  print("forward renewed", ref);
  // Measured: 8.3 % of the observations > 1 px from the birth point's image (LK only 43 %), rms of the rest
  // 0.22 px (0.50); landmarks 242 (245) and at least 136 features per frame (138): the drift of the first-patch
  // alignment nearly, without its track losses. Asserted with ~1.5x margin.
  ASSERT_GT(ref.acc_observations, 4000);
  EXPECT_LE(ref.acc_wrong, ref.acc_observations * 125 / 1000);
  EXPECT_LE(ref.acc_wrong * 3, lk.acc_wrong);
  EXPECT_LT(ref.acc_rms_px, 0.33);
  EXPECT_LT(ref.acc_rms_px, lk.acc_rms_px);
  EXPECT_GT(ref.landmarks_created, lk.landmarks_created * 9 / 10);
  EXPECT_GE(ref.min_features, lk.min_features * 9 / 10);
  EXPECT_LT(ref.median_depth_rel, 0.005);
}

TEST(VisualFrontend, PureRotationMakesNoKeyframeButObservationFrames) {
  test::Scene scene = test::Scene::corridor(8);
  const test::SequenceStats s = test::runSequence(scene, &pureRotation, 30, FrontendConfig{});
  print("rotation", s);
  EXPECT_EQ(s.keyframes, 1);            // only the first frame
  EXPECT_GE(s.observation_frames, 2);   // 1.5 s with none: one every 0.5 s
  EXPECT_EQ(s.landmarks_created, 0);    // no translation, nothing triangulated
}

TEST(VisualFrontend, TranslationMakesKeyframes) {
  test::Scene& scene = corridor();
  const test::SequenceStats s = test::runSequence(scene, &forwardMotion, 20, FrontendConfig{}, {}, 20.0,
                                                  Eigen::Matrix3d::Identity(), true);
  int keyframes = 0;
  for (const FrameResult& r : s.results) {
    if (r.type == FrameType::kKeyframe && r.frame_id > 0) {
      ++keyframes;
      EXPECT_GT(r.parallax_px, FrontendConfig{}.keyframe.min_parallax_px);
    }
    if (r.type == FrameType::kNone) {
      EXPECT_LE(r.parallax_px, FrontendConfig{}.keyframe.min_parallax_px + 1e-9);
    }
  }
  EXPECT_GE(keyframes, 2);
}

TEST(VisualFrontend, FeaturesOnMovingObjectsAreNotTriangulated) {
  test::Scene scene = test::Scene::corridor(10);
  test::SceneRect car;  // a board crossing the road ahead at 1.5 m/s, facing the camera
  car.centre = Eigen::Vector3d(14.0, -3.5, 0.2);
  car.axis_u = Eigen::Vector3d::UnitY();
  car.axis_v = Eigen::Vector3d::UnitZ();
  car.half_u = 2.0;
  car.half_v = 1.2;
  car.velocity = Eigen::Vector3d(0.0, 1.5, 0.0);
  car.id = 1;
  car.texture_offset = 333.0;
  scene.rects.push_back(car);
  const test::SequenceStats s = test::runSequence(scene, &forwardMotion, 40, FrontendConfig{});
  print("moving", s);
  ASSERT_GT(s.moving_detected, 10);
  const double rejected = 1.0 - static_cast<double>(s.moving_triangulated) / s.moving_detected;
  std::printf("[moving] rejected before triangulation: %.1f %% of %d\n", 100.0 * rejected, s.moving_detected);
  EXPECT_GE(rejected, 0.95);
  const test::SequenceStats r = test::runSequence(scene, &forwardMotion, 40, withRefinement());
  print("moving refined", r);
  ASSERT_GT(r.moving_detected, 10);
  const double rejected_refined = 1.0 - static_cast<double>(r.moving_triangulated) / r.moving_detected;
  std::printf("[moving refined] rejected before triangulation: %.1f %% of %d\n", 100.0 * rejected_refined,
              r.moving_detected);
  // Measured 95.0 % (3 of 60 triangulated): exactly the 95 % asserted, so checked in integers (at most 1 in 20).
  EXPECT_LE(r.moving_triangulated * 20, r.moving_detected);
}

TEST(VisualFrontend, InsAidingKeepsLandmarksThroughSpeedBump) {
  test::Scene& scene = corridor();
  FrontendConfig aided, unaided;
  unaided.tracker.use_ins_prediction = false;
  const test::SequenceStats a = test::runSequence(scene, &speedBump, 22, aided, {}, 10.0);
  const test::SequenceStats u = test::runSequence(scene, &speedBump, 22, unaided, {}, 10.0);
  auto summary = [](const char* name, const test::SequenceStats& s) {
    int mn = 1 << 30;
    double mean = 0.0;
    // Landmarks in every keyframe after the first triangulations (the first two keyframes have none yet).
    for (size_t i = 2; i < s.landmarks_per_keyframe.size(); ++i) {
      mn = std::min(mn, s.landmarks_per_keyframe[i]);
      mean += s.landmarks_per_keyframe[i];
    }
    mean /= std::max<size_t>(1, s.landmarks_per_keyframe.size() - 2);
    std::printf("[bump %s] keyframes %zu landmarks per keyframe min %d mean %.1f | features min %d mean %.1f\n",
                name, s.landmarks_per_keyframe.size(), mn, mean, s.min_features, s.mean_features);
    return std::make_pair(mn, mean);
  };
  const auto [a_min, a_mean] = summary("aided", a);
  const auto [u_min, u_mean] = summary("unaided", u);
  print("bump aided", a);
  print("bump unaided", u);
  EXPECT_GT(a_min, 40);
  EXPECT_GT(a_min, u_min);
  EXPECT_GT(a_mean, u_mean);
}

class VisualFrontendDeterminism : public ::testing::TestWithParam<bool> {};

TEST_P(VisualFrontendDeterminism, ResultsIndependentOfThreadCount) {
  test::Scene& scene = corridor();
  FrontendConfig one, two;
  one.refine.enabled = two.refine.enabled = GetParam();
  one.detector.num_threads = 1;
  two.detector.num_threads = 3;
  const test::SequenceStats a =
      test::runSequence(scene, &forwardMotion, 16, one, {}, 20.0, Eigen::Matrix3d::Identity(), true);
  const test::SequenceStats b =
      test::runSequence(scene, &forwardMotion, 16, two, {}, 20.0, Eigen::Matrix3d::Identity(), true);
  ASSERT_EQ(a.results.size(), b.results.size());
  for (size_t k = 0; k < a.results.size(); ++k) {
    const FrameResult& ra = a.results[k];
    const FrameResult& rb = b.results[k];
    EXPECT_EQ(ra.type, rb.type);
    EXPECT_EQ(ra.parallax_px, rb.parallax_px);
    ASSERT_EQ(ra.observations.size(), rb.observations.size());
    for (size_t i = 0; i < ra.observations.size(); ++i) {
      EXPECT_EQ(ra.observations[i].id, rb.observations[i].id);
      EXPECT_EQ(ra.observations[i].pixel, rb.observations[i].pixel);
      EXPECT_EQ(ra.observations[i].bearing, rb.observations[i].bearing);
    }
    ASSERT_EQ(ra.new_landmarks.size(), rb.new_landmarks.size());
    for (size_t i = 0; i < ra.new_landmarks.size(); ++i)
      EXPECT_EQ(ra.new_landmarks[i].inverse_depth, rb.new_landmarks[i].inverse_depth);
  }
}

INSTANTIATE_TEST_SUITE_P(RefineOffOn, VisualFrontendDeterminism, ::testing::Bool());

TEST(VisualFrontend, BlackFramesResetTrackingCleanly) {
  test::Scene& scene = corridor();
  const test::SequenceStats s = test::runSequence(scene, &forwardMotion, 20, FrontendConfig{}, {0, 8, 9}, 20.0,
                                                  Eigen::Matrix3d::Identity(), true);
  // Frame 0 black: nothing to track, no keyframe; frame 1 starts.
  EXPECT_TRUE(s.results[0].observations.empty());
  EXPECT_EQ(s.results[0].type, FrameType::kNone);
  EXPECT_EQ(s.results[1].type, FrameType::kKeyframe);
  // Frame 8 black: every track is lost, the front-end resets; frame 9 black again: nothing; frame 10 restarts.
  EXPECT_TRUE(s.results[8].reset);
  EXPECT_TRUE(s.results[8].observations.empty());
  EXPECT_FALSE(s.results[9].reset);
  EXPECT_TRUE(s.results[9].observations.empty());
  EXPECT_EQ(s.results[10].type, FrameType::kKeyframe);
  EXPECT_GT(s.results[10].observations.size(), 100u);
  EXPECT_GT(s.results[19].observations.size(), 100u);
  EXPECT_EQ(s.resets, 1);
}

// Degenerated scenes: report features per frame and the wrong-match rate; the front-end must keep running.
TEST(VisualFrontend, DegeneratedSceneDarkness) {
  test::Scene dark = test::Scene::corridor(7);
  dark.brightness = 0.04;  // mean gray level ~5: texture quantized to a handful of levels
  const test::SequenceStats d = test::runSequence(dark, &forwardMotion, 16, FrontendConfig{});
  print("dark", d);
  // Fewer features, but what is tracked is right.
  EXPECT_GT(d.min_features, 0);
  EXPECT_LE(d.wrong_steps, std::max(1, d.step_observations / 100));
}

TEST(VisualFrontend, DegeneratedSceneRepetitiveTexture) {
  test::Scene repetitive = test::Scene::repetitiveCorridor(5);
  const test::SequenceStats r = test::runSequence(repetitive, &forwardMotion, 16, FrontendConfig{});
  print("repetitive", r);
  EXPECT_GT(r.min_features, 100);
  EXPECT_LE(r.wrong_steps, std::max(1, r.step_observations / 100));
}

TEST(VisualFrontend, DegeneratedSceneTunnelEntry) {
  test::Scene tunnel = test::Scene::corridor(7);
  tunnel.brightness_change_time = 1.5;  // 11th frame: the light drops to 15 %
  tunnel.brightness_after = 0.15;
  FrontendConfig with_histogram;
  with_histogram.tracker.check_histogram = true;
  const test::SequenceStats t = test::runSequence(tunnel, &forwardMotion, 16, FrontendConfig{}, {}, 20.0,
                                                  Eigen::Matrix3d::Identity(), true);
  const test::SequenceStats th = test::runSequence(tunnel, &forwardMotion, 16, with_histogram, {}, 20.0,
                                                   Eigen::Matrix3d::Identity(), true);
  print("tunnel", t);
  print("tunnel+histogram", th);
  std::printf("[tunnel] features per frame (histogram check off / on, s = skipped):");
  for (size_t k = 7; k < 16; ++k)
    std::printf(" %zu/%zu%s", t.results[k].observations.size(), th.results[k].observations.size(),
                th.results[k].skipped ? "s" : "");
  std::printf("\n");
  // The histogram check skips the first two frames of the new brightness, then accepts it.
  EXPECT_TRUE(th.results[10].skipped);
  EXPECT_TRUE(th.results[11].skipped);
  EXPECT_FALSE(th.results[12].skipped);
  // Neither variant crashes; tracking continues or restarts and recovers.
  EXPECT_GT(t.results.back().observations.size(), 50u);
  EXPECT_GT(th.results.back().observations.size(), 50u);
  EXPECT_LE(t.wrong_steps, std::max(1, t.step_observations / 100));
}

}  // namespace
}  // namespace gvins
