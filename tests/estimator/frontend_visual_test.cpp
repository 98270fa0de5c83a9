#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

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

void print(const char* name, const test::SequenceStats& s) {
  std::printf("[%s] frames %d kf %d obs %d resets %d | rms %.3f px over %d | wrong %d / %d | landmarks %d "
              "inv-depth rel rms %.4f max %.4f | moving det %d tri %d | features min %d mean %.1f\n",
              name, s.frames, s.keyframes, s.observation_frames, s.resets, s.rms_error_px, s.tracked_observations,
              s.wrong_tracks, s.checked_tracks, s.landmarks_created, s.rms_inverse_depth_rel, s.max_depth_rel,
              s.moving_detected, s.moving_triangulated, s.min_features, s.mean_features);
}

TEST(VisualFrontend, TracksAndTriangulatesAccuratelyOnForwardMotion) {
  test::Scene scene = test::Scene::corridor(7);
  const test::SequenceStats s = test::runSequence(scene, &forwardMotion, 40, FrontendConfig{});
  print("forward", s);
  EXPECT_EQ(s.resets, 0);
  EXPECT_GE(s.keyframes, 4);
  EXPECT_GT(s.tracked_observations, 2000);
  EXPECT_LE(s.rms_error_px, 0.3);
  EXPECT_LE(s.wrong_tracks, s.checked_tracks / 100);
  EXPECT_GT(s.landmarks_created, 50);
  EXPECT_LT(s.rms_inverse_depth_rel, 0.05);
}

TEST(VisualFrontend, PureRotationMakesNoKeyframeButObservationFrames) {
  test::Scene scene = test::Scene::corridor(8);
  FrontendConfig c;
  c.tracker.use_clahe = std::getenv("CLAHE") != nullptr;
  const test::SequenceStats s = test::runSequence(scene, &pureRotation, 30, c);
  print("rotation", s);
  EXPECT_EQ(s.keyframes, 1);            // only the first frame
  EXPECT_GE(s.observation_frames, 2);   // 1.5 s with none: one every 0.5 s
  EXPECT_EQ(s.landmarks_created, 0);    // no translation, nothing triangulated
}

}  // namespace
}  // namespace gvins
