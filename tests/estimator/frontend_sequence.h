#pragma once
// Runs the VisualFrontend over a ray-cast scene and measures it against the exact ground truth.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <tuple>
#include <vector>

#include "frontend_scene.h"
#include "gvins/estimator/frontend/visual_frontend.h"

namespace gvins::test {

struct SequenceStats {
  int frames = 0, keyframes = 0, observation_frames = 0, resets = 0;
  int tracked_observations = 0;     // static-scene observations after their birth frame
  double rms_error_px = 0.0;        // accumulated error vs the birth point, of those with error <= 2 px
  int step_observations = 0;        // static-scene frame-to-frame steps
  double rms_step_error_px = 0.0;   // frame-to-frame error: tracked pixel vs true image of the previous pixel
  int wrong_steps = 0;              // steps with error > 1 px (a wrong match, not drift)
  int wrong_tracks = 0;             // error > 2 px (any scene part)
  int checked_tracks = 0;           // all observations after birth
  // Accumulated error (what the back-end sees: one landmark = one 3-D point): every static-world observation
  // after the birth frame vs the true projection of the point seen at the birth pixel. A point hidden in the
  // current frame (the ray to its true image hits another point, range differing by > 2 %) should have been
  // lost: counted as wrong.
  int acc_observations = 0;
  int acc_wrong = 0;          // accumulated error > 1 px, or occluded
  int acc_wrong_2px = 0;      // > 2 px, or occluded
  int acc_occluded = 0;
  double acc_rms_px = 0.0;    // RMS over the non-wrong (<= 1 px)
  int landmarks_created = 0;
  double rms_inverse_depth_rel = 0.0;  // relative inverse-depth error of triangulated static landmarks
  double max_depth_rel = 0.0;
  double median_depth_rel = 0.0;
  double p90_depth_rel = 0.0;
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
  std::map<uint64_t, Eigen::Vector2d> prev_pixel;
  Eigen::Isometry3d prev_T_w_c = Eigen::Isometry3d::Identity();
  double prev_t = 0.0, sum2_step = 0.0;
  SequenceStats s;
  double sum2 = 0.0, sum2_depth = 0.0, sum2_acc = 0.0;
  int n_depth = 0;
  std::vector<double> depth_rel;
  double sum_features = 0.0;
  for (int k = 0; k < n_frames; ++k) {
    const double t = 1.0 + k / frame_hz;
    const Eigen::Isometry3d T_w_c = fn(t) * T_b_c;
    const bool black = std::find(black_frames.begin(), black_frames.end(), k) != black_frames.end();
    // Rendering dominates the test time: frames of the same scene and trajectory are rendered once per process.
    // Keyed on a content fingerprint besides the address: a test's local Scene may reuse a destroyed one's
    // address (the dark and repetitive corridors used to get another scene's frames that way).
    static std::map<std::tuple<const Scene*, double, FunctionPoses::Fn, int64_t>, cv::Mat> cache;
    cv::Mat image;
    if (black) {
      image = cv::Mat(camera.height(), camera.width(), CV_8UC1, cv::Scalar(0));
    } else {
      double fingerprint = scene.brightness + 3.0 * scene.brightness_after + 5.0 * static_cast<double>(scene.rects.size());
      if (std::isfinite(scene.brightness_change_time)) fingerprint += 7.0 * scene.brightness_change_time;
      for (int i = 0; i < 64; ++i) fingerprint += (i + 1.0) * scene.texture.at<float>(i % scene.texture.rows, (37 * i) % scene.texture.cols);
      for (const SceneRect& r : scene.rects) fingerprint += r.centre.sum() + 11.0 * r.velocity.sum() + r.texture_offset;
      const auto key = std::make_tuple(&scene, fingerprint, fn, secondsToNs(t));
      auto it = cache.find(key);
      if (it == cache.end()) it = cache.emplace(key, scene.render(camera, T_w_c, t)).first;
      image = it->second;
    }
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
      if (auto pp = prev_pixel.find(o.id); pp != prev_pixel.end()) {
        // Frame-to-frame: where the point seen at the previous pixel truly is now.
        const auto hit = scene.pointAt(camera, prev_T_w_c, pp->second, prev_t);
        Eigen::Vector2d uv_step;
        if (hit && hit->second == tr.id) {
          Eigen::Vector3d p_now = hit->first;
          if (tr.rect >= 0)
            p_now += scene.rects[static_cast<size_t>(tr.rect)].centreAt(t) -
                     scene.rects[static_cast<size_t>(tr.rect)].centreAt(prev_t);
          if (camera.project(T_w_c.inverse() * p_now, &uv_step)) {
            const double e = (uv_step - o.pixel).norm();
            if (e > 1.0) {
              ++s.wrong_steps;
            } else if (tr.id == 0) {
              sum2_step += e * e;
              ++s.step_observations;
            }
          }
        }
      }
      const Eigen::Vector3d p_w =
          tr.rect >= 0 ? Eigen::Vector3d(scene.rects[static_cast<size_t>(tr.rect)].centreAt(t) + tr.p) : tr.p;
      Eigen::Vector2d uv;
      if (!camera.project(T_w_c.inverse() * p_w, &uv)) continue;
      const double e = (uv - o.pixel).norm();
      if (tr.id == 0) {
        ++s.acc_observations;
        const auto seen = scene.pointAt(camera, T_w_c, uv, t);
        const double range = (p_w - T_w_c.translation()).norm();
        const bool occluded =
            !seen || seen->second != 0 || std::abs((seen->first - T_w_c.translation()).norm() - range) > 0.02 * range;
        s.acc_occluded += occluded;
        if (occluded || e > 1.0) {
          ++s.acc_wrong;
        } else {
          sum2_acc += e * e;
        }
        s.acc_wrong_2px += occluded || e > 2.0;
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
      depth_rel.push_back(rel);
      s.max_depth_rel = std::max(s.max_depth_rel, rel);
      ++n_depth;
    }
    prev_pixel.clear();
    for (const FeatureObservation& o : r.observations) prev_pixel[o.id] = o.pixel;
    prev_T_w_c = T_w_c;
    prev_t = t;
    if (keep_results) s.results.push_back(std::move(r));
  }
  s.rms_step_error_px = s.step_observations ? std::sqrt(sum2_step / s.step_observations) : 0.0;
  s.rms_error_px = s.tracked_observations ? std::sqrt(sum2 / s.tracked_observations) : 0.0;
  s.acc_rms_px = s.acc_observations > s.acc_wrong ? std::sqrt(sum2_acc / (s.acc_observations - s.acc_wrong)) : 0.0;
  s.rms_inverse_depth_rel = n_depth ? std::sqrt(sum2_depth / n_depth) : 0.0;
  std::sort(depth_rel.begin(), depth_rel.end());
  if (!depth_rel.empty()) {
    s.median_depth_rel = depth_rel[depth_rel.size() / 2];
    s.p90_depth_rel = depth_rel[depth_rel.size() * 9 / 10];
  }
  s.mean_features = sum_features / std::max(1, s.frames);
  return s;
}

}  // namespace gvins::test
