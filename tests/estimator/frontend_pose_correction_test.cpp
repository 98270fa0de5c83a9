// VisualFrontend::correctPoses: triangulation with the back-end's poses instead of the INS poses recorded at each
// frame. The INS here drifts (a lateral velocity error) until a "solve" at the first keyframe after kSolveAfter
// resets it to the truth, as the estimator's feedback does; the back-end's keyframe poses at that solve are the
// truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <vector>

#include "frontend_scene.h"
#include "gvins/estimator/frontend/visual_frontend.h"

namespace gvins {
namespace {

Eigen::Isometry3d forwardDrive(double t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(2.0 * t, 0.3 * std::sin(1.5 * t), 0.05 * std::sin(2.0 * t));
  T.linear() = Eigen::AngleAxisd(0.1 * std::sin(t), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

constexpr double kStart = 1.0;       // s, first frame
constexpr double kSolveAfter = 1.2;  // s, the first keyframe after this is solved and resets the INS
constexpr double kDriftMps = 0.3;    // lateral velocity error of the INS before it

/// The truth, off by kDriftMps·(t − kStart) sideways until reset() (then the truth).
class DriftingIns : public PoseSource {
 public:
  std::optional<Eigen::Isometry3d> poseAt(TimeNs t_imu) const override {
    const double t = nsToSeconds(t_imu);
    Eigen::Isometry3d T = forwardDrive(t);
    if (!reset_) T.translation().y() += kDriftMps * (t - kStart);
    return T;
  }
  void reset() { reset_ = true; }

 private:
  bool reset_ = false;
};

struct Outcome {
  int landmarks_after = 0;     // created at keyframes after the correction
  int rejected_after = 0;      // triangulations rejected there
  std::vector<double> errors;  // of those landmarks' positions against the scene, relative to their range
  double quantile(double q) const {
    if (errors.empty()) return 0.0;
    std::vector<double> e = errors;
    std::sort(e.begin(), e.end());
    return e[static_cast<size_t>(q * static_cast<double>(e.size() - 1))];
  }
};

Outcome run(bool correct) {
  test::Scene scene = test::Scene::corridor(7);
  const CameraModel camera = test::testCamera();
  const Eigen::Isometry3d T_b_c = test::forwardCameraExtrinsic();
  VisualFrontend frontend(FrontendConfig{}, camera, T_b_c, 0);
  DriftingIns ins;
  std::map<uint64_t, double> keyframe_times;  // frame id -> t
  bool corrected = false;
  Outcome out;
  for (int k = 0; k < 40; ++k) {
    const double t = kStart + k / 20.0;
    const Eigen::Isometry3d T_w_c_true = forwardDrive(t) * T_b_c;
    const FrameResult r = frontend.processImage(secondsToNs(t), scene.render(camera, T_w_c_true, t), ins);
    if (r.type != FrameType::kKeyframe) continue;
    keyframe_times[r.frame_id] = t;
    if (corrected) {
      out.landmarks_after += static_cast<int>(r.new_landmarks.size());
      out.rejected_after += r.rejected_triangulation;
      for (const LandmarkInit& l : r.new_landmarks) {
        Eigen::Vector2d uv;
        const double t_anchor = nsToSeconds(l.anchor_time);
        const Eigen::Isometry3d T_anchor = forwardDrive(t_anchor) * T_b_c;
        if (!camera.project(l.anchor_bearing, &uv)) continue;
        const auto hit = scene.pointAt(camera, T_anchor, uv, t_anchor);
        if (hit) out.errors.push_back((hit->first - l.p_w).norm() / (hit->first - T_anchor.translation()).norm());
      }
    }
    if (!corrected && t >= kSolveAfter) {
      // The solve at this keyframe: the back-end's keyframe poses are the truth, and the INS follows it.
      corrected = true;
      ins.reset();
      if (correct) {
        std::vector<std::pair<uint64_t, Eigen::Isometry3d>> poses;
        for (const auto& [id, tk] : keyframe_times) poses.emplace_back(id, forwardDrive(tk));
        frontend.correctPoses(poses);
      }
    }
  }
  return out;
}

TEST(VisualFrontendPoseCorrection, TriangulatesWithTheBackEndsPosesAcrossAnInsReset) {
  const Outcome plain = run(false);
  const Outcome fixed = run(true);
  std::printf("INS poses: %d landmarks, %d rejected, error median %.3f p90 %.3f | corrected: %d landmarks, %d "
              "rejected, error median %.3f p90 %.3f\n",
              plain.landmarks_after, plain.rejected_after, plain.quantile(0.5), plain.quantile(0.9),
              fixed.landmarks_after, fixed.rejected_after, fixed.quantile(0.5), fixed.quantile(0.9));
  // With the recorded INS poses, the features seen on both sides of the reset fit no single point (the INS jumps
  // by 9 cm there): rejected (measured 173 landmarks, 128 rejected). With the corrected poses they are
  // triangulated (203, 11 rejected), and where they truly are (range error median 1.7 %, p90 5.9 %).
  EXPECT_GT(fixed.landmarks_after, plain.landmarks_after + 10);
  EXPECT_LT(fixed.rejected_after, plain.rejected_after / 2);
  EXPECT_LT(fixed.quantile(0.5), 0.05);
  EXPECT_LT(fixed.quantile(0.9), 0.2);
}

}  // namespace
}  // namespace gvins
