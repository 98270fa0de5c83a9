#pragma once
// A small ray-cast 3-D scene for front-end tests: textured rectangles (static or moving at constant velocity),
// rendered exactly through the shared camera model (distortion included), with depth and instance id per
// pixel. Slow but exact ground truth: every pixel's 3-D point is known.

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "frontend_test_images.h"
#include "gvins/common/camera_model.h"
#include "gvins/estimator/frontend/pose_source.h"

namespace gvins::test {

struct SceneRect {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();    // at t = 0 (m, w)
  Eigen::Vector3d axis_u = Eigen::Vector3d::UnitX();   // unit
  Eigen::Vector3d axis_v = Eigen::Vector3d::UnitY();   // unit, orthogonal to axis_u
  double half_u = 1.0, half_v = 1.0;                   // m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s (moving objects)
  int id = 0;                                          // instance id (0 = static world)
  double texture_offset = 0.0;                         // px, so surfaces do not share texture
  Eigen::Vector3d centreAt(double t) const { return centre + velocity * t; }
};

struct RayHit {
  double range = std::numeric_limits<double>::infinity();
  int rect = -1;
  double u = 0, v = 0;  // surface coordinates (m)
};

class Scene {
 public:
  std::vector<SceneRect> rects;
  cv::Mat texture;             // float texture, sampled with wrap-around
  std::vector<cv::Mat> mips;   // texture blurred with sigma 0, 1, 2, 4, 8, 16 texels (anti-aliasing)
  double texture_px_per_m = 40.0;
  double brightness = 1.0;
  mutable std::vector<Eigen::Vector3d> bearings_;  // per-pixel bearing cache (one camera per scene)

  double brightness_change_time = std::numeric_limits<double>::infinity();  // s: a tunnel entry
  double brightness_after = 1.0;

  explicit Scene(uint32_t seed) : Scene(randomTexture(1024, 1024, seed)) {}
  /// With a given 8-bit texture (wrapped around).
  explicit Scene(const cv::Mat& t8) {
    t8.convertTo(texture, CV_32FC1);
    mips.push_back(texture);
    for (double sigma : {1.0, 2.0, 4.0, 8.0, 16.0}) {
      // Periodic blur: pad by wrap-around (GaussianBlur itself has no wrap border), blur, crop.
      const int pad = static_cast<int>(4 * sigma) + 1;
      cv::Mat padded, blurred;
      cv::copyMakeBorder(texture, padded, pad, pad, pad, pad, cv::BORDER_WRAP);
      cv::GaussianBlur(padded, blurred, cv::Size(0, 0), sigma);
      mips.push_back(blurred(cv::Rect(pad, pad, texture.cols, texture.rows)).clone());
    }
  }

  /// A corridor: ground 1.5 m below the camera (z down), walls at y = +-4 m, a far wall at x = 60 m.
  static Scene corridor(uint32_t seed) {
    Scene s(seed);
    addCorridor(s);
    return s;
  }

  /// The corridor with a periodic texture (a 32 px random tile repeated): the aperture problem in the large.
  static Scene repetitiveCorridor(uint32_t seed) {
    const cv::Mat tile = randomTexture(32, 32, seed);
    cv::Mat t8;
    cv::repeat(tile, 32, 32, t8);
    Scene s(t8);
    addCorridor(s);
    return s;
  }

  static void addCorridor(Scene& s) {
    auto add = [&s](Eigen::Vector3d c, Eigen::Vector3d u, Eigen::Vector3d v, double hu, double hv, double offset) {
      SceneRect r;
      r.centre = c;
      r.axis_u = u;
      r.axis_v = v;
      r.half_u = hu;
      r.half_v = hv;
      r.texture_offset = offset;
      s.rects.push_back(r);
    };
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
    add({30, 0, 1.5}, x, y, 40, 4, 0);        // ground
    add({30, -4, -1}, x, z, 40, 3, 211);      // left wall
    add({30, 4, -1}, x, z, 40, 3, 427);       // right wall
    add({60, 0, -1}, y, z, 4, 3, 613);        // far wall
    add({14, -1.5, 0}, y, z, 1.2, 1.0, 801);  // static pillar face
  }

  RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t) const {
    RayHit best;
    for (size_t i = 0; i < rects.size(); ++i) {
      const SceneRect& r = rects[i];
      const Eigen::Vector3d n = r.axis_u.cross(r.axis_v);
      const double denom = n.dot(dir);
      if (std::abs(denom) < 1e-12) continue;
      const Eigen::Vector3d c = r.centreAt(t);
      const double s = n.dot(c - origin) / denom;
      if (s <= 1e-6 || s >= best.range) continue;
      const Eigen::Vector3d q = origin + s * dir - c;
      const double u = q.dot(r.axis_u), v = q.dot(r.axis_v);
      if (std::abs(u) > r.half_u || std::abs(v) > r.half_v) continue;
      best = {s, static_cast<int>(i), u, v};
    }
    return best;
  }

  /// Texture value at (x, y) texels, filtered for a pixel footprint of `footprint` texels (a Gaussian of about
  /// half the footprint, blended between the two nearest pre-blurred levels) so that minified surfaces do not
  /// alias: aliasing would make the appearance depend on the viewpoint, which no tracker can follow.
  double sampleFiltered(double x, double y, double footprint) const {
    const double sigma = 0.5 * footprint;
    if (sigma <= 1.0) return (1.0 - sigma) * sample(mips[0], x, y) + sigma * sample(mips[1], x, y);
    const double level = std::min(std::log2(sigma) + 1.0, 5.0);
    const int lo = std::min(static_cast<int>(level), 4);
    const double w = level - lo;
    return (1.0 - w) * sample(mips[static_cast<size_t>(lo)], x, y) + w * sample(mips[static_cast<size_t>(lo + 1)], x, y);
  }

  static double sample(const cv::Mat& texture, double x, double y) {
    const int w = texture.cols, h = texture.rows;
    x -= std::floor(x / w) * w;
    y -= std::floor(y / h) * h;
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const double fx = x - x0, fy = y - y0;
    const int x1 = (x0 + 1) % w, y1 = (y0 + 1) % h;
    const float* r0 = texture.ptr<float>(y0);
    const float* r1 = texture.ptr<float>(y1);
    return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x1]);
  }

  /// Renders the image seen by `camera` at pose T_w_c and scene time t; optional instance ids (-1: nothing).
  cv::Mat render(const CameraModel& camera, const Eigen::Isometry3d& T_w_c, double t, cv::Mat* ids = nullptr) const {
    cv::Mat img(camera.height(), camera.width(), CV_8UC1);
    if (ids) *ids = cv::Mat(camera.height(), camera.width(), CV_32SC1, cv::Scalar(-1));
    const Eigen::Matrix3d R = T_w_c.linear();
    const Eigen::Vector3d o = T_w_c.translation();
    if (bearings_.size() != static_cast<size_t>(img.rows * img.cols)) {
      bearings_.clear();
      for (int r = 0; r < img.rows; ++r)
        for (int c = 0; c < img.cols; ++c) bearings_.push_back(camera.unproject(Eigen::Vector2d(c, r)));
    }
    for (int r = 0; r < img.rows; ++r)
      for (int c = 0; c < img.cols; ++c) {
        const Eigen::Vector3d dir = R * bearings_[static_cast<size_t>(r * img.cols + c)];
        const RayHit h = cast(o, dir, t);
        double value = 0.0;
        if (h.rect >= 0) {
          const SceneRect& sr = rects[static_cast<size_t>(h.rect)];
          const double cos_incidence = std::abs(sr.axis_u.cross(sr.axis_v).dot(dir)) / dir.norm();
          const double footprint = texture_px_per_m * h.range / (camera.intrinsics().fx * std::max(cos_incidence, 0.05));
          value = (t >= brightness_change_time ? brightness_after : brightness) * sampleFiltered(h.u * texture_px_per_m + sr.texture_offset, h.v * texture_px_per_m, footprint);
          if (ids) ids->at<int>(r, c) = sr.id;
        }
        img.at<uint8_t>(r, c) = static_cast<uint8_t>(std::clamp(value, 0.0, 255.0));
      }
    return img;
  }

  /// The 3-D point (w, at time t) seen at pixel uv, and its instance id; nullopt when the ray hits nothing.
  std::optional<std::pair<Eigen::Vector3d, int>> pointAt(const CameraModel& camera, const Eigen::Isometry3d& T_w_c,
                                                         const Eigen::Vector2d& uv, double t) const {
    const Eigen::Vector3d dir = T_w_c.linear() * camera.unproject(uv);
    const RayHit h = cast(T_w_c.translation(), dir, t);
    if (h.rect < 0) return std::nullopt;
    return std::make_pair(Eigen::Vector3d(T_w_c.translation() + h.range * dir), rects[static_cast<size_t>(h.rect)].id);
  }
};

/// A body trajectory given as a function of time, served as a PoseSource (the "INS" = truth here, or truth with
/// a constant attitude error to mimic INS drift).
class FunctionPoses : public PoseSource {
 public:
  using Fn = Eigen::Isometry3d (*)(double t_s);
  explicit FunctionPoses(Fn fn, const Eigen::Matrix3d& attitude_error = Eigen::Matrix3d::Identity())
      : fn_(fn), attitude_error_(attitude_error) {}
  std::optional<Eigen::Isometry3d> poseAt(TimeNs t_imu) const override {
    Eigen::Isometry3d T = fn_(nsToSeconds(t_imu));
    T.linear() = T.linear() * attitude_error_;
    return T;
  }

 private:
  Fn fn_;
  Eigen::Matrix3d attitude_error_;
};

/// Camera (x right, y down, z forward) mounted looking along the body x axis (FRD body), with a lever arm.
inline Eigen::Isometry3d forwardCameraExtrinsic() {
  Eigen::Isometry3d T_b_c = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R_b_c;
  R_b_c << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  T_b_c.linear() = R_b_c * Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T_b_c.translation() = Eigen::Vector3d(0.10, -0.03, 0.12);
  return T_b_c;
}

inline CameraModel testCamera() {
  CameraIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = 420.0;
  k.fy = 421.0;
  k.cx = 321.3;
  k.cy = 238.7;
  k.k1 = -0.12;
  k.k2 = 0.05;
  k.p1 = 2e-4;
  k.p2 = -1e-4;
  return CameraModel(k);
}

}  // namespace gvins::test
