// The INS-aided front-end on frames rendered by the simulator (OSMesa), measured against the renderer's ground
// truth: depth gives the true image of every tracked pixel in the next frame, the instance mask tells which
// features sit on moving vehicles. Scene: the shipped `campus` avenue with its cars.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "gvins/common/error.h"
#include "gvins/estimator/frontend/visual_frontend.h"
#include "gvins/simulator/render/camera_simulator.h"

namespace gvins {
namespace {

using sim::render::CameraSimConfig;
using sim::render::CameraSimulator;

// Body FRD driving north along the avenue centre at 6 m/s, 1.6 m above the road, with a gentle weave.
Eigen::Isometry3d truthBody(TimeNs t_imu) {
  const double t = nsToSeconds(t_imu);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(-60.0 + 6.0 * t, 0.8 * std::sin(0.8 * t), -1.6);
  T.linear() = (Eigen::AngleAxisd(0.1 * std::cos(0.8 * t), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.02 * std::sin(2.0 * t), Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return T;
}

class TruthPoses : public PoseSource {
 public:
  std::optional<Eigen::Isometry3d> poseAt(TimeNs t) const override { return truthBody(t); }
};

Eigen::Isometry3d extrinsic() {
  Eigen::Isometry3d T_b_c = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R_b_c;
  R_b_c << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  T_b_c.linear() = R_b_c;
  T_b_c.translation() = Eigen::Vector3d(0.2, 0.0, -0.1);
  return T_b_c;
}

/// Depth at a sub-pixel position: bilinear in inverse depth (exact for planes, whose 1/z is affine in the
/// pixel coordinates); nullopt at a depth edge (the 4 neighbours' depths spread by > 2 %) or on the sky.
std::optional<double> depthAt(const sim::render::CameraFrame& f, int width, int height, const Eigen::Vector2d& uv) {
  const int u0 = static_cast<int>(std::floor(uv.x())), v0 = static_cast<int>(std::floor(uv.y()));
  if (u0 < 0 || v0 < 0 || u0 >= width - 1 || v0 >= height - 1) return std::nullopt;
  const double fu = uv.x() - u0, fv = uv.y() - v0;
  double lo = 1e9, hi = 0.0, inv = 0.0;
  for (int dv = 0; dv <= 1; ++dv)
    for (int du = 0; du <= 1; ++du) {
      const double d = f.depth[static_cast<size_t>((v0 + dv) * width + u0 + du)];
      lo = std::min(lo, d);
      hi = std::max(hi, d);
      inv += (du ? fu : 1.0 - fu) * (dv ? fv : 1.0 - fv) / std::max(d, 1e-9);
    }
  if (lo <= 0.0 || hi > 1.02 * lo) return std::nullopt;
  return 1.0 / inv;
}

/// True when the surface within `radius` px of uv is not one smooth surface: inverse depth is affine in the pixel
/// coordinates on a plane, so a second difference above 2 % of its value marks a depth edge (or sky). A corner
/// there may be a T-junction of two surfaces, which no tracker can follow as one 3-D point.
bool nearDepthEdge(const sim::render::CameraFrame& f, int width, int height, const Eigen::Vector2d& uv, int radius) {
  const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
  if (u - radius < 1 || v - radius < 1 || u + radius >= width - 1 || v + radius >= height - 1) return true;
  auto inv = [&](int x, int y) {
    const double d = f.depth[static_cast<size_t>(y * width + x)];
    return d > 0.0 ? 1.0 / d : 0.0;
  };
  for (int y = v - radius; y <= v + radius; ++y)
    for (int x = u - radius; x <= u + radius; ++x) {
      const double c = inv(x, y);
      if (c <= 0.0) return true;
      if (std::abs(inv(x - 1, y) - 2.0 * c + inv(x + 1, y)) > 0.02 * c) return true;
      if (std::abs(inv(x, y - 1) - 2.0 * c + inv(x, y + 1)) > 0.02 * c) return true;
    }
  return false;
}

/// Figures of one front-end run over rendered frames, against the renderer's ground truth.
struct RenderedStats {
  int frames = 0, keyframes = 0, landmarks_min = 1 << 30, landmarks_sum = 0, landmark_keyframes = 0;
  double features_sum = 0.0;
  int moving_born = 0, moving_triangulated = 0;
  // Frame to frame: tracked pixel vs the true image of the previous tracked pixel.
  int steps = 0, wrong_steps = 0, interior_steps = 0, interior_wrong_steps = 0;
  double step_sum2 = 0.0, interior_step_sum2 = 0.0;
  // Accumulated: tracked pixel vs the true image of the 3-D point seen at the birth pixel; wrong = > 1 px or
  // hidden in this frame (it should have been lost). "interior": born away from depth edges.
  int acc = 0, acc_wrong = 0, acc_wrong_2px = 0, acc_occluded = 0, interior_acc = 0, interior_acc_wrong = 0;
  double acc_sum2 = 0.0, interior_acc_sum2 = 0.0;
  int landmark_acc = 0, landmark_acc_wrong = 0;  // the same over observations with a triangulated landmark
  double landmark_acc_sum2 = 0.0;
  int rejected_appearance = 0;
  int lost_right = 0, lost_wrong = 0;  // static tracks that ended, by the state of their last observation
  double refine_ms = 0.0, tracking_ms = 0.0;

  static double rms(double sum2, int n, int wrong) { return std::sqrt(sum2 / std::max(1, n - wrong)); }
  static double pct(int wrong, int n) { return 100.0 * wrong / std::max(1, n); }
};

/// Static-world truth of a feature at its birth: a 3-D point (w, m), or a direction (sky, at infinity).
struct BirthPoint {
  bool moving = false;
  bool at_infinity = false;
  bool interior = false;
  Eigen::Vector3d p_w = Eigen::Vector3d::Zero();  // point, or unit direction in w when at infinity
};

/// True when the rendered depth of a pixel within 1 px of uv (3x3 around the nearest pixel, the tolerance of the
/// birth rule) matches camera depth z within 2 % (visible there).
bool visibleAt(const sim::render::CameraFrame& f, int width, int height, const Eigen::Vector2d& uv, double z) {
  const int u0 = static_cast<int>(std::lround(uv.x())), v0 = static_cast<int>(std::lround(uv.y()));
  if (u0 < 1 || v0 < 1 || u0 >= width - 1 || v0 >= height - 1) return false;
  for (int dv = -1; dv <= 1; ++dv)
    for (int du = -1; du <= 1; ++du) {
      const double d = f.depth[static_cast<size_t>((v0 + dv) * width + u0 + du)];
      if (z <= 0.0 ? d <= 0.0 : (d > 0.0 && std::abs(d - z) <= 0.02 * z)) return true;
    }
  return false;
}

RenderedStats runFrontend(const std::vector<sim::render::CameraFrame>& frames, const CameraModel& camera,
                          const FrontendConfig& fc) {
  VisualFrontend frontend(fc, camera, extrinsic(), 0);
  const TruthPoses ins;
  const int w = camera.width(), h = camera.height();
  std::map<uint64_t, BirthPoint> birth;
  std::map<uint64_t, Eigen::Vector2d> prev_pixel;
  std::map<uint64_t, bool> last_wrong;  // static features of the previous frame: was the observation wrong
  const sim::render::CameraFrame* prev = nullptr;
  RenderedStats st;
  for (const sim::render::CameraFrame& f : frames) {
    const FrameResult r = frontend.processFrame(f.toImageFrame(), ins);
    ++st.frames;
    st.features_sum += static_cast<double>(r.observations.size());
    st.rejected_appearance += r.rejected_appearance;
    st.refine_ms += r.timing.refine_ms;
    st.tracking_ms += r.timing.tracking_ms;
    if (r.type == FrameType::kKeyframe) {
      ++st.keyframes;
      if (st.keyframes > 3) {
        st.landmarks_min = std::min(st.landmarks_min, r.landmarks);
        st.landmarks_sum += r.landmarks;
        ++st.landmark_keyframes;
      }
    }
    const Eigen::Isometry3d T_c_w = f.T_w_c.inverse();
    for (const FeatureObservation& o : r.observations) {
      const int u = static_cast<int>(std::lround(o.pixel.x())), v = static_cast<int>(std::lround(o.pixel.y()));
      auto bit = birth.find(o.id);
      if (bit == birth.end()) {
        BirthPoint b;
        b.moving = f.mask[static_cast<size_t>(v * w + u)] != 0;
        st.moving_born += b.moving;
        const Eigen::Vector3d ray = camera.unproject(o.pixel);
        // At a depth edge depthAt() has no answer: the corner is taken as the nearest surface's (3x3 pixels):
        // the corner of an occluding contour (a roof against the sky) is a true 3-D point, while a T-junction
        // with the background slides along that contour and so counts as wrong unless the front-end drops it.
        std::optional<double> z = depthAt(f, w, h, o.pixel);
        if (!z) {
          float nearest = 0.0f;
          for (int dv = -1; dv <= 1; ++dv)
            for (int du = -1; du <= 1; ++du) {
              const int x = std::clamp(u + du, 0, w - 1), y = std::clamp(v + dv, 0, h - 1);
              const float d = f.depth[static_cast<size_t>(y * w + x)];
              if (d > 0.0f && (nearest == 0.0f || d < nearest)) nearest = d;
            }
          if (nearest > 0.0f) z = nearest;
        }
        if (z) {
          b.p_w = f.T_w_c * Eigen::Vector3d(ray * (*z / ray.z()));
        } else {
          b.at_infinity = true;
          b.p_w = f.T_w_c.linear() * ray.normalized();
        }
        b.interior = !nearDepthEdge(f, w, h, o.pixel, 10);
        birth[o.id] = b;
        continue;
      }
      const BirthPoint& b = bit->second;
      if (b.moving) continue;
      // Accumulated error vs the birth point.
      const Eigen::Vector3d p_c = b.at_infinity ? Eigen::Vector3d(T_c_w.linear() * b.p_w) : Eigen::Vector3d(T_c_w * b.p_w);
      Eigen::Vector2d uv;
      const bool projects = camera.project(p_c, &uv);
      const double e = projects ? (uv - o.pixel).norm() : 1e9;
      const bool hidden = !projects || !visibleAt(f, w, h, uv, b.at_infinity ? 0.0 : p_c.z());
      ++st.acc;
      st.acc_occluded += hidden;
      const bool wrong = hidden || e > 1.0;
      last_wrong[o.id] = wrong;
      st.acc_wrong += wrong;
      st.acc_wrong_2px += hidden || e > 2.0;
      if (!wrong) st.acc_sum2 += e * e;
      if (o.has_landmark) {
        ++st.landmark_acc;
        st.landmark_acc_wrong += wrong;
        if (!wrong) st.landmark_acc_sum2 += e * e;
      }
      if (b.interior) {
        ++st.interior_acc;
        st.interior_acc_wrong += wrong;
        if (!wrong) st.interior_acc_sum2 += e * e;
      }
      // Frame to frame: the true image now of the point seen at the previous tracked pixel.
      const auto pp = prev_pixel.find(o.id);
      if (pp == prev_pixel.end() || prev == nullptr) continue;
      const std::optional<double> zp = depthAt(*prev, w, h, pp->second);
      if (!zp) continue;
      const Eigen::Vector3d bp = camera.unproject(pp->second);
      const Eigen::Vector3d q_w = prev->T_w_c * Eigen::Vector3d(bp * (*zp / bp.z()));
      Eigen::Vector2d uv_step;
      if (!camera.project(T_c_w * q_w, &uv_step)) continue;
      const double es = (uv_step - o.pixel).norm();
      ++st.steps;
      if (es > 1.0) {
        ++st.wrong_steps;
      } else {
        st.step_sum2 += es * es;
      }
      if (!nearDepthEdge(*prev, w, h, pp->second, 10)) {
        ++st.interior_steps;
        if (es > 1.0) {
          ++st.interior_wrong_steps;
        } else {
          st.interior_step_sum2 += es * es;
        }
      }
    }
    for (const LandmarkInit& l : r.new_landmarks) st.moving_triangulated += birth.at(l.id).moving;
    for (auto it = last_wrong.begin(); it != last_wrong.end();) {
      const bool alive = std::any_of(r.observations.begin(), r.observations.end(),
                                     [&](const FeatureObservation& o) { return o.id == it->first; });
      if (alive) {
        ++it;
        continue;
      }
      (it->second ? st.lost_wrong : st.lost_right) += 1;
      it = last_wrong.erase(it);
    }
    prev_pixel.clear();
    for (const FeatureObservation& o : r.observations) prev_pixel[o.id] = o.pixel;
    prev = &f;
  }
  return st;
}

void print(const char* name, const RenderedStats& s) {
  using S = RenderedStats;
  std::printf("[rendered %s] frames %d keyframes %d | features mean %.1f | landmarks per keyframe (after the 3rd) "
              "min %d mean %.1f | moving born %d, triangulated %d | rejected by appearance %d | refine %.3f ms/frame, "
              "tracking %.3f ms/frame\n",
              name, s.frames, s.keyframes, s.features_sum / std::max(1, s.frames), s.landmarks_min,
              s.landmarks_sum / std::max(1.0, static_cast<double>(s.landmark_keyframes)), s.moving_born,
              s.moving_triangulated, s.rejected_appearance, s.refine_ms / s.frames, s.tracking_ms / s.frames);
  std::printf("[rendered %s] step: rms %.3f px over %d, wrong (>1 px) %.2f %% | interior: rms %.3f px over %d, "
              "wrong %.2f %%\n",
              name, S::rms(s.step_sum2, s.steps, s.wrong_steps), s.steps, S::pct(s.wrong_steps, s.steps),
              S::rms(s.interior_step_sum2, s.interior_steps, s.interior_wrong_steps), s.interior_steps,
              S::pct(s.interior_wrong_steps, s.interior_steps));
  std::printf("[rendered %s] accumulated: rms %.3f px over %d, wrong (>1 px or hidden) %.2f %% (>2 px %.2f %%, hidden "
              "%d) | interior: rms %.3f px over %d, wrong %.2f %%\n",
              name, S::rms(s.acc_sum2, s.acc, s.acc_wrong), s.acc, S::pct(s.acc_wrong, s.acc),
              S::pct(s.acc_wrong_2px, s.acc), s.acc_occluded,
              S::rms(s.interior_acc_sum2, s.interior_acc, s.interior_acc_wrong), s.interior_acc,
              S::pct(s.interior_acc_wrong, s.interior_acc));
  std::printf("[rendered %s] accumulated, observations with a landmark: rms %.3f px over %d, wrong %.2f %% | "
              "tracks ended: %d right, %d wrong at their last observation\n", name,
              S::rms(s.landmark_acc_sum2, s.landmark_acc, s.landmark_acc_wrong), s.landmark_acc,
              S::pct(s.landmark_acc_wrong, s.landmark_acc), s.lost_right, s.lost_wrong);
}

/// Renders `n_frames` of the campus avenue at `rate_hz` (nullopt: no renderer).
std::optional<std::vector<sim::render::CameraFrame>> renderCampus(double rate_hz, int n_frames,
                                                                  std::unique_ptr<CameraSimulator>& camera_sim) {
  CameraSimConfig config;
  config.intrinsics.width = 640;
  config.intrinsics.height = 480;
  config.intrinsics.fx = 400.0;
  config.intrinsics.fy = 400.5;
  config.intrinsics.cx = 319.2;
  config.intrinsics.cy = 241.1;
  config.intrinsics.k1 = -0.09;
  config.intrinsics.k2 = 0.08;
  config.intrinsics.p1 = 1.7e-4;
  config.intrinsics.p2 = 1.6e-4;
  config.rate_hz = rate_hz;
  config.T_b_c = extrinsic();
  config.photometric.auto_exposure = true;
  config.output_depth = true;
  config.output_mask = true;
  config.dynamic_level = sim::render::DynamicLevel::kHigh;
  try {
    const auto scene = std::make_shared<const sim::render::Scene>(
        sim::render::loadScene(std::string(GVINS_SOURCE_DIR) + "/scenes/campus/scene.yaml"));
    camera_sim = std::make_unique<CameraSimulator>(scene, config, 42, 0);
  } catch (const InputError&) {
    return std::nullopt;
  }
  std::vector<sim::render::CameraFrame> frames;
  for (int k = 0; k < n_frames; ++k) {
    std::optional<sim::render::CameraFrame> f = camera_sim->render(secondsToNs(1.0 + k / rate_hz), &truthBody);
    if (!f) return std::nullopt;
    frames.push_back(std::move(*f));
  }
  return frames;
}

TEST(FrontendRendered, CampusAvenueAccuracyOutliersAndMovingVehicles) {
  std::unique_ptr<CameraSimulator> camera_sim;
  const auto frames = renderCampus(10.0, 40, camera_sim);  // the IC-GVINS datasets' camera rate
  if (!frames) GTEST_SKIP() << "no renderer";
  const CameraModel& camera = camera_sim->camera();
  FrontendConfig lk_only, refined, renewed;
  lk_only.refine.enabled = false;
  refined.refine.enabled = true;
  refined.refine.renew_at_keyframes = false;
  // The first-patch figures below are those of the noise-blind appearance test. Its noise-aware form forgives
  // the share of the dissimilarity that the pixel noise explains (1.8 gray levels here), which over a first
  // patch's long life lets more sliding tracks through: interior accumulated wrong 1.1 % -> 3.5 % (measured).
  refined.refine.account_for_noise = false;
  renewed.refine.enabled = true;
  renewed.refine.renew_at_keyframes = true;
  const RenderedStats lk = runFrontend(*frames, camera, lk_only);
  const RenderedStats ref = runFrontend(*frames, camera, refined);
  const RenderedStats kf = runFrontend(*frames, camera, renewed);
  print("campus 10 Hz, LK only", lk);
  print("campus 10 Hz, refined against the first patch", ref);
  print("campus 10 Hz, refined against the patch renewed at keyframes", kf);
  EXPECT_GT(lk.steps, 1500);
  EXPECT_GE(lk.keyframes, 5);
  EXPECT_GT(lk.landmarks_min, 40);  // the paper's Fig. 11 level for INS-aided tracking
  for (const RenderedStats* s : {&lk, &ref, &kf}) {
    if (s->moving_born >= 20) {
      EXPECT_LE(s->moving_triangulated, s->moving_born / 20);
    }
  }
  // Refined (measured): accumulated wrong 57 % -> 23 % overall (nearly all of the rest within 10 px of a depth
  // edge: silhouettes and T-junctions the appearance check does not catch), 30 % -> 1.0 % for features born away
  // from depth edges (rms 0.52 -> 0.21 px); steps 7.7 % -> 1.6 % wrong. Landmarks per keyframe min 33 (LK only 57):
  // short of the 40 of paper Fig. 11, which is why refinement renews the patch at keyframes unless told otherwise
  // (below). Asserted with margin for platform differences in the renderer.
  EXPECT_GE(ref.keyframes, 5);
  EXPECT_LE(ref.acc_wrong * 2, lk.acc_wrong);
  EXPECT_LE(RenderedStats::pct(ref.acc_wrong, ref.acc), 30.0);
  EXPECT_LE(RenderedStats::pct(ref.interior_acc_wrong, ref.interior_acc), 2.5);
  EXPECT_LT(RenderedStats::rms(ref.interior_acc_sum2, ref.interior_acc, ref.interior_acc_wrong), 0.27);
  EXPECT_LE(RenderedStats::pct(ref.wrong_steps, ref.steps), 3.0);
  EXPECT_GT(ref.landmarks_min, 25);
  // The patch renewed at every keyframe, noise-aware tests (measured): accumulated wrong 57 % -> 36 %, for
  // features born away from depth edges 32 % -> 5.6 % (rms 0.51 -> 0.25 px); landmarks per keyframe min 50 (LK
  // only 54, first patch 28); noise-blind it was 34 %, 7.0 % (0.27 px) and 41. Asserted at the paper's Fig. 11
  // level of 40 landmarks; refinement 0.7 ms per frame.
  EXPECT_GE(kf.keyframes, 5);
  EXPECT_GE(kf.landmarks_min, 40);
  EXPECT_LE(kf.acc_wrong * 4, lk.acc_wrong * 3);
  EXPECT_LE(RenderedStats::pct(kf.interior_acc_wrong, kf.interior_acc), 11.0);
  EXPECT_LT(RenderedStats::rms(kf.interior_acc_sum2, kf.interior_acc, kf.interior_acc_wrong), 0.33);
  EXPECT_LE(RenderedStats::pct(kf.wrong_steps, kf.steps), 8.5);
}

// The same at 20 Hz (half the image motion per frame, twice the frames for a track's life): reported only.
TEST(FrontendRendered, CampusAvenueAt20Hz) {
  std::unique_ptr<CameraSimulator> camera_sim;
  const auto frames = renderCampus(20.0, 80, camera_sim);
  if (!frames) GTEST_SKIP() << "no renderer";
  const CameraModel& camera = camera_sim->camera();
  FrontendConfig refined;
  refined.refine.enabled = true;
  refined.refine.renew_at_keyframes = false;
  FrontendConfig lk_only;
  lk_only.refine.enabled = false;
  const RenderedStats lk = runFrontend(*frames, camera, lk_only);
  const RenderedStats ref = runFrontend(*frames, camera, refined);
  print("campus 20 Hz, LK only", lk);
  print("campus 20 Hz, refined", ref);
  EXPECT_LT(ref.acc_wrong, lk.acc_wrong);
}

}  // namespace
}  // namespace gvins
