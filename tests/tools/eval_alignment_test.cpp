// Every alignment mode against hand-made cases with a known offset.
#include <gtest/gtest.h>

#include <cmath>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/tools/absolute_errors.h"
#include "gvins/tools/error_statistics.h"
#include "gvins/tools/trajectory_alignment.h"

namespace gvins::tools {
namespace {

// A non-planar helix-like truth so that every rotation axis is observable.
std::vector<StampedPose> helixTruth(int n = 60) {
  std::vector<StampedPose> out;
  for (int k = 0; k < n; ++k) {
    const double s = 0.2 * k;
    StampedPose p;
    p.t = static_cast<TimeNs>(k) * 100'000'000;
    p.p = Eigen::Vector3d(10.0 * std::cos(s), 7.0 * std::sin(s), 0.5 * k - 3.0 * std::sin(2.0 * s));
    p.q = quaternionFromEuler(Eigen::Vector3d(0.1 * std::sin(s), -0.05 * s, s + 0.3));
    out.push_back(p);
  }
  return out;
}

// est = T⁻¹ applied to truth, i.e. truth = R (s est) + t exactly.
std::vector<StampedPose> transformInverse(const std::vector<StampedPose>& truth, const Eigen::Matrix3d& R,
                                          const Eigen::Vector3d& t, double s) {
  std::vector<StampedPose> est;
  for (const StampedPose& g : truth) {
    StampedPose e = g;
    e.p = R.transpose() * (g.p - t) / s;
    e.q = Eigen::Quaterniond(R.transpose() * g.q.toRotationMatrix());
    est.push_back(e);
  }
  return est;
}

const Eigen::Matrix3d kR =
    (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitY()) *
     Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
const Eigen::Vector3d kT(120.0, -45.5, 3.25);

TEST(EvalAlignment, Se3RecoversKnownOffsetExactly) {
  const auto truth = helixTruth();
  const auto est = transformInverse(truth, kR, kT, 1.0);
  const Sim3Transform T = computeAlignment(est, truth, AlignmentMode::kSe3);
  EXPECT_LT((T.R - kR).norm(), 1e-12);
  EXPECT_LT((T.t - kT).norm(), 1e-10);
  EXPECT_EQ(T.scale, 1.0);
  const auto aligned = applyAlignment(T, est);
  EXPECT_LT(computeStatistics(translationErrors(truth, aligned)).max, 1e-10);
  EXPECT_LT(computeStatistics(rotationErrorsDeg(truth, aligned)).max, 1e-9);
}

TEST(EvalAlignment, Sim3RecoversScale) {
  const auto truth = helixTruth();
  const auto est = transformInverse(truth, kR, kT, 1.037);
  const Sim3Transform T = computeAlignment(est, truth, AlignmentMode::kSim3);
  EXPECT_NEAR(T.scale, 1.037, 1e-12);
  EXPECT_LT((T.R - kR).norm(), 1e-12);
  EXPECT_LT((T.t - kT).norm(), 1e-10);
  EXPECT_LT(computeStatistics(translationErrors(truth, applyAlignment(T, est))).max, 1e-10);
  // se3 cannot absorb the scale: a clearly non-zero ATE remains.
  const Sim3Transform T_se3 = computeAlignment(est, truth, AlignmentMode::kSe3);
  EXPECT_GT(computeStatistics(translationErrors(truth, applyAlignment(T_se3, est))).rmse, 0.1);
}

TEST(EvalAlignment, Sim3ScaleUsesEstimateVarianceAsUmeyama) {
  // Three points, no rotation: est = truth / 2 -> c = 2 exactly; with noise c = Σ y_c·x_c / Σ|x_c|².
  const std::vector<Eigen::Vector3d> est = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0.5}};
  std::vector<Eigen::Vector3d> truth;
  for (const auto& x : est) truth.push_back(2.0 * x + Eigen::Vector3d(1, 2, 3));
  const Sim3Transform T = umeyamaAlignment(est, truth, true);
  EXPECT_NEAR(T.scale, 2.0, 1e-14);
  EXPECT_LT((T.t - Eigen::Vector3d(1, 2, 3)).norm(), 1e-14);
}

TEST(EvalAlignment, PosYawRecoversYawAndTranslationOnly) {
  const auto truth = helixTruth();
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(-2.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto est = transformInverse(truth, Rz, kT, 1.0);
  const Sim3Transform T = computeAlignment(est, truth, AlignmentMode::kPosYaw);
  EXPECT_LT((T.R - Rz).norm(), 1e-12);
  EXPECT_LT((T.t - kT).norm(), 1e-10);
  // With a tilt in the offset, posyaw keeps R a pure z rotation.
  const auto est_tilted = transformInverse(truth, kR, kT, 1.0);
  const Sim3Transform T2 = computeAlignment(est_tilted, truth, AlignmentMode::kPosYaw);
  EXPECT_NEAR(T2.R(2, 2), 1.0, 1e-15);
  EXPECT_NEAR(T2.R(0, 2), 0.0, 1e-15);
  EXPECT_NEAR(T2.R(2, 0), 0.0, 1e-15);
}

TEST(EvalAlignment, PosYawAngleMatchesHandComputedCase) {
  // Two centred points: est (1,0), (-1,0); truth rotated by +90°: (0,1), (0,-1). θ = atan2(2, 0) = 90°.
  const std::vector<Eigen::Vector3d> est = {{1, 0, 5}, {-1, 0, 5}};
  const std::vector<Eigen::Vector3d> truth = {{10, 1, 0}, {10, -1, 0}};
  const Sim3Transform T = posYawAlignment(est, truth);
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((T.R - expected).norm(), 1e-15);
  EXPECT_LT((T.t - Eigen::Vector3d(10, 0, -5)).norm(), 1e-14);
}

TEST(EvalAlignment, OriginUsesFirstPoseIncludingOrientation) {
  const auto truth = helixTruth();
  auto est = transformInverse(truth, kR, kT, 1.0);
  // Perturb all but the first pose: origin alignment must still be exactly the first pose's offset.
  for (std::size_t k = 1; k < est.size(); ++k) est[k].p += Eigen::Vector3d(0.01 * k, 0, 0);
  const Sim3Transform T = computeAlignment(est, truth, AlignmentMode::kOrigin);
  EXPECT_LT((T.R - kR).norm(), 1e-12);
  EXPECT_LT((T.t - kT).norm(), 1e-10);
  const StampedPose first = T.apply(est.front());
  EXPECT_LT((first.p - truth.front().p).norm(), 1e-10);
  EXPECT_LT(first.q.angularDistance(truth.front().q), 1e-12);
}

TEST(EvalAlignment, NoneIsIdentity) {
  const auto truth = helixTruth();
  const auto est = transformInverse(truth, kR, kT, 1.0);
  const Sim3Transform T = computeAlignment(est, truth, AlignmentMode::kNone);
  EXPECT_EQ(T.R, Eigen::Matrix3d::Identity());
  EXPECT_EQ(T.t, Eigen::Vector3d::Zero());
  const auto same = applyAlignment(T, est);
  EXPECT_EQ(same[5].p, est[5].p);
}

TEST(EvalAlignment, CollinearPositionsAreDegenerate) {
  std::vector<Eigen::Vector3d> line;
  for (int k = 0; k < 10; ++k) line.emplace_back(k, 2.0 * k, 0.0);
  EXPECT_THROW(umeyamaAlignment(line, line, false), InputError);
  EXPECT_THROW(umeyamaAlignment({Eigen::Vector3d::Zero()}, {Eigen::Vector3d::Zero()}, false), InputError);
}

TEST(EvalAlignment, ModeNamesRoundTrip) {
  for (AlignmentMode m : {AlignmentMode::kNone, AlignmentMode::kSe3, AlignmentMode::kSim3, AlignmentMode::kPosYaw,
                          AlignmentMode::kOrigin}) {
    EXPECT_EQ(parseAlignmentMode(alignmentModeName(m)), m);
  }
  EXPECT_THROW(parseAlignmentMode("sE3"), InputError);
}

}  // namespace
}  // namespace gvins::tools
