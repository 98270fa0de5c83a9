// InsPoseBuffer: interpolation between INS samples against an analytic trajectory, range and gap handling.
#include "gvins/estimator/frontend/ins_pose_buffer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "gvins/common/error.h"

namespace gvins {
namespace {

// Constant velocity and constant body rate: linear position and slerp are exact for it.
Eigen::Isometry3d uniformMotion(TimeNs t) {
  const double s = nsToSeconds(t);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(1.0, -2.0, 0.5) + s * Eigen::Vector3d(3.0, 1.0, -0.2);
  T.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()) *
                Eigen::AngleAxisd(0.4 * s, Eigen::Vector3d(0.2, -0.5, 1.0).normalized()))
                   .toRotationMatrix();
  return T;
}

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(InsPoseBuffer, EmptyBufferHasNoPose) {
  const InsPoseBuffer buf;
  EXPECT_FALSE(buf.poseAt(0).has_value());
  EXPECT_TRUE(buf.empty());
}

TEST(InsPoseBuffer, InterpolatesUniformMotionExactly) {
  InsPoseBuffer buf;
  const TimeNs step = 5'000'000;  // 200 Hz
  for (TimeNs t = 0; t <= secondsToNs(1.0); t += step) buf.add(t, uniformMotion(t));
  for (TimeNs t :
       {TimeNs{0}, TimeNs{1}, TimeNs{2'500'000}, TimeNs{123'456'789}, secondsToNs(0.9999), secondsToNs(1.0)}) {
    const std::optional<Eigen::Isometry3d> T = buf.poseAt(t);
    ASSERT_TRUE(T.has_value()) << t;
    const Eigen::Isometry3d truth = uniformMotion(t);
    EXPECT_LT((T->translation() - truth.translation()).norm(), 1e-9) << t;
    EXPECT_LT(angleBetween(T->linear(), truth.linear()), 1e-9) << t;
  }
}

TEST(InsPoseBuffer, SlerpIsBetweenTheSamplesForNonUniformMotion) {
  InsPoseBuffer buf;
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = Eigen::Isometry3d::Identity();
  b.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  buf.add(0, a);
  buf.add(10'000'000, b);
  const std::optional<Eigen::Isometry3d> m = buf.poseAt(2'500'000);
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(m->translation().x(), 0.25, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(m->linear()).angle(), 0.05, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(m->linear()).axis().z(), 1.0, 1e-12);
}

TEST(InsPoseBuffer, NothingOutsideTheRange) {
  InsPoseBuffer buf;
  buf.add(secondsToNs(1.0), uniformMotion(secondsToNs(1.0)));
  buf.add(secondsToNs(1.005), uniformMotion(secondsToNs(1.005)));
  EXPECT_FALSE(buf.poseAt(secondsToNs(0.999)).has_value());
  EXPECT_FALSE(buf.poseAt(secondsToNs(1.006)).has_value());
  EXPECT_TRUE(buf.poseAt(secondsToNs(1.002)).has_value());
}

TEST(InsPoseBuffer, DropsOldPosesBeyondTheSpan) {
  InsPoseBuffer buf(0.5);
  for (TimeNs t = 0; t <= secondsToNs(2.0); t += 5'000'000) buf.add(t, uniformMotion(t));
  EXPECT_FALSE(buf.poseAt(secondsToNs(1.0)).has_value());
  EXPECT_TRUE(buf.poseAt(secondsToNs(1.6)).has_value());
  EXPECT_GE(buf.oldestTime(), secondsToNs(1.5));
  EXPECT_EQ(buf.newestTime(), secondsToNs(2.0));
}

TEST(InsPoseBuffer, NoInterpolationAcrossAGap) {
  InsPoseBuffer buf(10.0, 0.1);
  buf.add(0, uniformMotion(0));
  buf.add(secondsToNs(0.05), uniformMotion(secondsToNs(0.05)));
  buf.add(secondsToNs(0.5), uniformMotion(secondsToNs(0.5)));  // 0.45 s IMU gap
  EXPECT_TRUE(buf.poseAt(secondsToNs(0.02)).has_value());
  EXPECT_FALSE(buf.poseAt(secondsToNs(0.2)).has_value());
  EXPECT_TRUE(buf.poseAt(secondsToNs(0.5)).has_value());  // exactly at a sample
}

TEST(InsPoseBuffer, SameTimeReplacesAndBackwardsThrows) {
  InsPoseBuffer buf;
  buf.add(0, uniformMotion(0));
  buf.add(10, uniformMotion(0));
  Eigen::Isometry3d moved = uniformMotion(0);
  moved.translation().x() += 1.0;
  buf.add(10, moved);  // re-mechanized sample
  EXPECT_EQ(buf.size(), 2u);
  EXPECT_NEAR(buf.poseAt(10)->translation().x(), moved.translation().x(), 1e-12);
  EXPECT_THROW(buf.add(5, uniformMotion(0)), InputError);
}

TEST(InsPoseBuffer, FromNavState) {
  InsPoseBuffer buf;
  NavState s;
  s.t = 100;
  s.p_w_b = Eigen::Vector3d(1, 2, 3);
  s.q_w_b = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()));
  buf.add(s);
  const std::optional<Eigen::Isometry3d> T = buf.poseAt(100);
  ASSERT_TRUE(T.has_value());
  EXPECT_LT((T->translation() - s.p_w_b).norm(), 1e-12);
  EXPECT_LT(angleBetween(T->linear(), s.q_w_b.toRotationMatrix()), 1e-12);
}

TEST(InsPoseBuffer, RejectsBadParameters) {
  EXPECT_THROW(InsPoseBuffer(0.0, 0.1), InputError);
  EXPECT_THROW(InsPoseBuffer(1.0, -1.0), InputError);
}

}  // namespace
}  // namespace gvins
