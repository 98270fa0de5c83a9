#pragma once
// The camera's sensor half as it was before the fused pipeline (sensor_pipeline.cpp), kept only as the tests'
// reference: R16 render -> float image (convertTo) -> cv::remap INTER_LINEAR through the fixed-point maps of
// cv::convertMaps -> exposure x vignetting, shot/read noise from the frame's hash, gain, 8-bit quantization.
// Renders with its own SceneRenderer, so it shares no code with CameraSimulator's sensor path.

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "gvins/common/camera_model.h"
#include "gvins/simulator/random_stream.h"
#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/render/scene_renderer.h"

namespace gvins::sim::render::testing {

class ReferenceCamera {
 public:
  ReferenceCamera(std::shared_ptr<const Scene> scene, const CameraSimConfig& config, uint64_t seed)
      : config_(config), camera_(config.intrinsics) {
    SceneRendererOptions options;
    options.context.backend = config.backend;
    options.texture_filter = config.texture_filter;
    renderer_ = std::make_unique<SceneRenderer>(std::move(scene), options);
    RandomStream stream(seed, "camera");
    noise_key_ = static_cast<uint64_t>(stream.uniform() * 0x1.0p53);
    setUpWarp();
  }

  /// The frame stamped t_cam (no td, no rolling shutter, fixed exposure) with camera pose T_w_c(t).
  std::vector<uint8_t> frame(TimeNs t_cam, const std::function<Eigen::Isometry3d(TimeNs)>& T_w_c) {
    const CameraIntrinsics& k = camera_.intrinsics();
    const int n = config_.blur.subframes;
    const double radiance_scale = RawFrame::kRadianceRange / 65535.0;
    cv::Mat accumulator;
    RawFrame raw;
    for (int i = 0; i < n; ++i) {
      const double offset_ms = ((i + 0.5) / n - 0.5) * config_.photometric.exposure_ms;
      const TimeNs t = t_cam + static_cast<TimeNs>(std::llround(offset_ms * 1e6));
      PinholeView view;
      view.width = render_w_;
      view.height = render_h_;
      view.fx = k.fx;
      view.fy = k.fy;
      view.cx = k.cx - u0_;
      view.cy = k.cy - v0_;
      view.dynamic_level = config_.dynamic_level;
      view.scene_time = static_cast<double>(t) * 1e-9;
      view.T_w_c = T_w_c(t);
      renderer_->render(view, &raw);
      const cv::Mat radiance(render_h_, render_w_, CV_16UC1, raw.radiance.data());
      if (i == 0) {
        radiance.convertTo(accumulator, CV_32F, radiance_scale / n);
      } else {
        cv::Mat scaled;
        radiance.convertTo(scaled, CV_32F, radiance_scale / n);
        accumulator += scaled;
      }
    }
    cv::Mat radiance_out;
    if (identity_) {
      radiance_out = accumulator;
    } else {
      cv::remap(accumulator, radiance_out, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    }
    const PhotometricConfig& p = config_.photometric;
    const double e_per_dn = p.full_well / 255.0;
    const auto electrons_per_radiance = static_cast<float>(p.exposure_ms * p.responsivity * e_per_dn);
    const auto dn_per_electron = static_cast<float>(p.gain / e_per_dn);
    const auto read_var = static_cast<float>(p.read_noise * p.read_noise);
    const uint64_t frame_key = splitMix64(noise_key_ ^ static_cast<uint64_t>(t_cam));
    std::vector<uint8_t> out(static_cast<size_t>(k.width) * k.height);
    for (int v = 0; v < k.height; ++v) {
      const float* L = radiance_out.ptr<float>(v);
      const float* vignette = exposure_scale_.ptr<float>(v);
      size_t index = static_cast<size_t>(v) * k.width;
      uint64_t bits = splitMix64(frame_key + (index >> 2)) >> (16 * (index & 3));
      for (int u = 0; u < k.width; ++u, ++index) {
        float s = L[u] * vignette[u] * electrons_per_radiance;
        if (p.noise) {
          if ((index & 3) == 0) bits = splitMix64(frame_key + (index >> 2));
          const float z = quantile(bits & 0xffff);
          bits >>= 16;
          s += std::sqrt(std::max(s, 0.0f) + read_var) * z;
        }
        out[index] = static_cast<uint8_t>(std::clamp(s * dn_per_electron + 0.5f, 0.0f, 255.0f));
      }
    }
    return out;
  }

 private:
  static float quantile(uint64_t i) {
    const double p = (static_cast<double>(i) + 0.5) / 65536.0;
    double lo = -9.0;
    double hi = 9.0;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
    }
    return static_cast<float>(0.5 * (lo + hi));
  }

  void setUpWarp() {
    const CameraIntrinsics& k = camera_.intrinsics();
    const int W = k.width;
    const int H = k.height;
    cv::Mat map_x(H, W, CV_32FC1), map_y(H, W, CV_32FC1);
    double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
    for (int v = 0; v < H; ++v) {
      for (int u = 0; u < W; ++u) {
        const Eigen::Vector2d ideal = camera_.undistortPixel(Eigen::Vector2d(u, v));
        map_x.at<float>(v, u) = static_cast<float>(ideal.x());
        map_y.at<float>(v, u) = static_cast<float>(ideal.y());
        umin = std::min(umin, ideal.x());
        umax = std::max(umax, ideal.x());
        vmin = std::min(vmin, ideal.y());
        vmax = std::max(vmax, ideal.y());
      }
    }
    u0_ = std::max(static_cast<int>(std::floor(umin)) - 2, -W);
    v0_ = std::max(static_cast<int>(std::floor(vmin)) - 2, -H);
    render_w_ = std::min(static_cast<int>(std::ceil(umax)) + 2, 2 * W) - u0_ + 1;
    render_h_ = std::min(static_cast<int>(std::ceil(vmax)) + 2, 2 * H) - v0_ + 1;
    identity_ = k.isPinhole();
    if (identity_) {
      u0_ = v0_ = 0;
      render_w_ = W;
      render_h_ = H;
    }
    map_x -= static_cast<float>(u0_);
    map_y -= static_cast<float>(v0_);
    cv::convertMaps(map_x, map_y, map1_, map2_, CV_16SC2);
    exposure_scale_.create(H, W, CV_32FC1);
    const double r_corner2 = std::max({k.cx * k.cx + k.cy * k.cy, (W - 1 - k.cx) * (W - 1 - k.cx) + k.cy * k.cy,
                                       k.cx * k.cx + (H - 1 - k.cy) * (H - 1 - k.cy),
                                       (W - 1 - k.cx) * (W - 1 - k.cx) + (H - 1 - k.cy) * (H - 1 - k.cy)});
    for (int v = 0; v < H; ++v) {
      for (int u = 0; u < W; ++u) {
        const double r2 = ((u - k.cx) * (u - k.cx) + (v - k.cy) * (v - k.cy)) / r_corner2;
        exposure_scale_.at<float>(v, u) = static_cast<float>(1.0 - config_.photometric.vignetting * r2);
      }
    }
  }

  CameraSimConfig config_;
  CameraModel camera_;
  std::unique_ptr<SceneRenderer> renderer_;
  uint64_t noise_key_ = 0;
  int u0_ = 0, v0_ = 0, render_w_ = 0, render_h_ = 0;
  bool identity_ = false;
  cv::Mat map1_, map2_, exposure_scale_;
};

}  // namespace gvins::sim::render::testing
