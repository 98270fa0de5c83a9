#pragma once
// Runs the VisualFrontend over a ray-cast scene and measures it against the exact ground truth.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <vector>

#include "frontend_scene.h"
#include "gvins/estimator/frontend/visual_frontend.h"

namespace gvins::test {

struct SequenceStats {
  int frames = 0, keyframes = 0, observation_frames = 0, resets = 0;
  int tracked_observations = 0;     // static-scene observations after their birth frame
  double rms_error_px = 0.0;        // of those with error <= 2 px
  int wrong_tracks = 0;             // error > 2 px (any scene part)
  int checked_tracks = 0;           // all observations after birth
  int landmarks_created = 0;
  double rms_inverse_depth_rel = 0.0;  // relative inverse-depth error of triangulated static landmarks
  double max_depth_rel = 0.0;
  int moving_detected = 0, moving_triangulated = 0;
  int min_features = 1 << 30;
  double mean_features = 0.0;
  std::vector<int> landmarks_per_keyframe;
  std::vector<FrameResult> results;
};

struct Truth {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // static: w; moving: offset from the object centre
  int id = 0;
  int rect = -1;
  double birth = 0.0;
};

/// `black_frames`: frame indices rendered completely black. `frame_hz`: frame rate.
inline SequenceStats runSequence(Scene& scene, FunctionPoses::Fn fn, int n_frames, const FrontendConfig& config,
                                 const std::vector<int>& black_frames = {}, double frame_hz = 20.0,
                                 const Eigen::Matrix3d& ins_attitude_error = Eigen::Matrix3d::Identity(),
                                 bool keep_results = false) {
  const CameraModel camera = testCamera();
  const Eigen::Isometry3d T_b_c = forwardCameraExtrinsic();
  VisualFrontend frontend(config, camera, T_b_c, 0);
  const FunctionPoses ins(fn, ins_attitude_error);
  std::map<uint64_t, Truth> truth;
  SequenceStats s;
  double sum2 = 0.0, sum2_depth = 0.0;
  int n_depth = 0;
  double sum_features = 0.0;
  for (int k = 0; k < n_frames; ++k) {
    const double t = 1.0 + k / frame_hz;
    const Eigen::Isometry3d T_w_c = fn(t) * T_b_c;
    const bool black = std::find(black_frames.begin(), black_frames.end(), k) != black_frames.end();
    const cv::Mat image = black ? cv::Mat(camera.height(), camera.width(), CV_8UC1, cv::Scalar(0))
                                : scene.render(camera, T_w_c, t);
    FrameResult r = frontend.processImage(secondsToNs(t), image, ins);
    ++s.frames;
    s.keyframes += r.type == FrameType::kKeyframe;
    s.observation_frames += r.type == FrameType::kObservation;
    s.resets += r.reset;
    s.min_features = std::min(s.min_features, static_cast<int>(r.observations.size()));
    sum_features += static_cast<double>(r.observations.size());
    if (r.type == FrameType::kKeyframe) s.landmarks_per_keyframe.push_back(r.landmarks);
    for (const FeatureObservation& o : r.observations) {
      auto it = truth.find(o.id);
      if (it == truth.end()) {
        const auto hit = scene.pointAt(camera, T_w_c, o.pixel, t);
        Truth tr;
        if (hit) {
          tr.id = hit->second;
          for (size_t i = 0; i < scene.rects.size(); ++i)
            if (scene.rects[i].id == tr.id && tr.id != 0) tr.rect = static_cast<int>(i);
          tr.p = tr.rect >= 0 ? Eigen::Vector3d(hit->first - scene.rects[static_cast<size_t>(tr.rect)].centreAt(t))
                              : hit->first;
          s.moving_detected += tr.id != 0;
        } else {
          tr.id = -1;
        }
        tr.birth = t;
        truth[o.id] = tr;
        continue;
      }
      const Truth& tr = it->second;
      if (tr.id < 0) continue;
      const Eigen::Vector3d p_w =
          tr.rect >= 0 ? Eigen::Vector3d(scene.rects[static_cast<size_t>(tr.rect)].centreAt(t) + tr.p) : tr.p;
      Eigen::Vector2d uv;
      if (!camera.project(T_w_c.inverse() * p_w, &uv)) continue;
      const double e = (uv - o.pixel).norm();
      if (std::getenv("AGEDBG")) {
        static std::map<int, std::pair<double, int>> by_age;
        auto& a = by_age[static_cast<int>(std::lround((t - tr.birth) * frame_hz))];
        a.first += e * e;
        a.second++;
        if (k == n_frames - 1 && &o == &r.observations.back())
          for (auto& [age, v] : by_age) std::printf("age %d rms %.3f n %d\n", age, std::sqrt(v.first / v.second), v.second);
      }
      ++s.checked_tracks;
      if (e > 2.0) {
        ++s.wrong_tracks;
      } else if (tr.id == 0) {
        sum2 += e * e;
        ++s.tracked_observations;
      }
    }
    for (const LandmarkInit& l : r.new_landmarks) {
      ++s.landmarks_created;
      const Truth& tr = truth.at(l.id);
      if (tr.id != 0) {
        s.moving_triangulated += tr.id > 0;
        continue;
      }
      const Eigen::Isometry3d T_w_anchor = fn(nsToSeconds(l.anchor_time)) * T_b_c;
      const double true_inv = 1.0 / (T_w_anchor.inverse() * tr.p).z();
      const double rel = std::abs(l.inverse_depth - true_inv) / true_inv;
      sum2_depth += rel * rel;
      s.max_depth_rel = std::max(s.max_depth_rel, rel);
      ++n_depth;
    }
    if (keep_results) s.results.push_back(std::move(r));
  }
  s.rms_error_px = s.tracked_observations ? std::sqrt(sum2 / s.tracked_observations) : 0.0;
  s.rms_inverse_depth_rel = n_depth ? std::sqrt(sum2_depth / n_depth) : 0.0;
  s.mean_features = sum_features / std::max(1, s.frames);
  return s;
}

}  // namespace gvins::test
