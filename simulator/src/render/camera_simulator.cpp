#include "gvins/simulator/render/camera_simulator.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "gvins/common/error.h"
#include "gvins/simulator/random_stream.h"
#include "gvins/simulator/render/scene_renderer.h"
#include "sensor_pipeline.h"

namespace gvins::sim::render {

namespace {

bool inAny(const std::vector<TimeInterval>& intervals, double t) {
  for (const TimeInterval& i : intervals) {
    if (t >= i.start && t <= i.end) return true;
  }
  return false;
}

}  // namespace

struct CameraSimulator::Impl {
  std::shared_ptr<const Scene> scene;
  CameraSimConfig config;
  CameraModel camera;
  std::unique_ptr<SceneRenderer> renderer;
  TimeNs time_origin = 0;
  uint64_t noise_key = 0;
  // Ideal render: origin (u0, v0) in ideal pixel coordinates of the output camera, size render_w x render_h.
  int u0 = 0, v0 = 0, render_w = 0, render_h = 0;
  bool identity_warp = false;
  cv::Mat map_x, map_y;          // CV_32FC1: output pixel -> render pixel (nearest-neighbour warp of depth, mask)
  SensorPipeline sensor;
  std::shared_ptr<RenderCache> cache;
  RenderKey static_key;  // what every frame's key starts with (setRenderCache)
  double exposure_ms = 8.0;
  double gain = 1.0;
  RawFrame raw;
  // The frame whose GL draw was issued ahead (prefetch): its read-back is all that is left to do.
  std::optional<TimeNs> drawn_ahead;
  size_t frames_drawn_ahead = 0;    // frames that used a draw issued ahead
  bool last_frame_rendered = true;  // the last frame was rendered, not read from the cache

  void setUpWarp() {
    const CameraIntrinsics& k = camera.intrinsics();
    const int W = k.width;
    const int H = k.height;
    map_x.create(H, W, CV_32FC1);
    map_y.create(H, W, CV_32FC1);
    double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
    for (int v = 0; v < H; ++v) {
      float* mx = map_x.ptr<float>(v);
      float* my = map_y.ptr<float>(v);
      for (int u = 0; u < W; ++u) {
        const Eigen::Vector2d ideal = camera.undistortPixel(Eigen::Vector2d(u, v));
        mx[u] = static_cast<float>(ideal.x());
        my[u] = static_cast<float>(ideal.y());
        // Bilinear sampling reads the neighbours: the box of the sample points plus one pixel is what must exist.
        umin = std::min(umin, ideal.x());
        umax = std::max(umax, ideal.x());
        vmin = std::min(vmin, ideal.y());
        vmax = std::max(vmax, ideal.y());
      }
    }
    // The render covers the rays of all output pixels plus a 2-pixel margin; capped at 3x the image for lenses
    // whose undistortion runs away at the corners (those pixels then sample black).
    u0 = std::max(static_cast<int>(std::floor(umin)) - 2, -W);
    v0 = std::max(static_cast<int>(std::floor(vmin)) - 2, -H);
    render_w = std::min(static_cast<int>(std::ceil(umax)) + 2, 2 * W) - u0 + 1;
    render_h = std::min(static_cast<int>(std::ceil(vmax)) + 2, 2 * H) - v0 + 1;
    identity_warp = k.isPinhole();
    if (identity_warp) {
      u0 = 0;
      v0 = 0;
      render_w = W;
      render_h = H;
      for (int v = 0; v < H; ++v) {
        for (int u = 0; u < W; ++u) {
          map_x.at<float>(v, u) = static_cast<float>(u);
          map_y.at<float>(v, u) = static_cast<float>(v);
        }
      }
    }
    map_x -= static_cast<float>(u0);
    map_y -= static_cast<float>(v0);

    std::vector<float> vignette(static_cast<size_t>(W) * H);
    const double r_corner2 = std::max({k.cx * k.cx + k.cy * k.cy, (W - 1 - k.cx) * (W - 1 - k.cx) + k.cy * k.cy,
                                       k.cx * k.cx + (H - 1 - k.cy) * (H - 1 - k.cy),
                                       (W - 1 - k.cx) * (W - 1 - k.cx) + (H - 1 - k.cy) * (H - 1 - k.cy)});
    for (int v = 0; v < H; ++v) {
      for (int u = 0; u < W; ++u) {
        const double r2 = ((u - k.cx) * (u - k.cx) + (v - k.cy) * (v - k.cy)) / r_corner2;
        vignette[static_cast<size_t>(v) * W + u] = static_cast<float>(1.0 - config.photometric.vignetting * r2);
      }
    }
    const size_t count = static_cast<size_t>(W) * H;
    sensor = SensorPipeline(W, H, std::vector<float>(map_x.ptr<float>(0), map_x.ptr<float>(0) + count),
                            std::vector<float>(map_y.ptr<float>(0), map_y.ptr<float>(0) + count), std::move(vignette),
                            render_w, render_h, config.photometric);
  }

  PinholeView baseView() const {
    const CameraIntrinsics& k = camera.intrinsics();
    PinholeView view;
    view.width = render_w;
    view.height = render_h;
    view.fx = k.fx;
    view.fy = k.fy;
    view.cx = k.cx - u0;
    view.cy = k.cy - v0;
    view.dynamic_level = config.dynamic_level;
    return view;
  }

  double sceneTime(TimeNs t_imu) const { return static_cast<double>(t_imu - time_origin) * 1e-9; }

  void setTimeDependent(PinholeView* view, TimeNs t_imu) const {
    const double ts = sceneTime(t_imu);
    view->scene_time = ts;
    view->illumination.global = illuminationFactor(config.illumination_events, ts);
    view->illumination.cloud_shadow = config.clouds.strength;
    view->illumination.cloud_scale = config.clouds.scale_m;
    view->illumination.cloud_offset_w = -config.clouds.wind_ne * ts;  // the pattern drifts with the wind
  }

  // Exposure centre of motion-blur sub-frame i of the frame exposed around t_mid.
  TimeNs subframeTime(TimeNs t_mid, int i) const {
    const int n = config.blur.subframes;
    const double offset_ms = ((i + 0.5) / n - 0.5) * exposure_ms;
    return t_mid + static_cast<TimeNs>(std::llround(offset_ms * 1e6));
  }

  // Rolling shutter: time of band b of a sub-frame centred at t_center (the band centre's output row; render rows
  // are offset by v0, rows above/below the image clamp).
  TimeNs bandTime(TimeNs t_center, int b) const {
    const int bands = config.rolling_shutter.bands;
    const int row_begin = b * render_h / bands;
    const int row_end = (b + 1) * render_h / bands;
    const double row = std::clamp(0.5 * (row_begin + row_end) + v0, 0.0, static_cast<double>(camera.height() - 1));
    return t_center + static_cast<TimeNs>(std::llround(row * config.rolling_shutter.line_time_us * 1e3));
  }

  // Cache key of a frame: the camera's fixed key, then what varies per frame — stamp, exposure state and the pose
  // at every instant the renderer will query (so any change of the truth or the extrinsic changes the key).
  RenderKey frameKey(TimeNs t_cam, TimeNs t_mid, const PoseFunction& T_w_c) const {
    KeyHasher h;
    h.key(static_key);
    h.value(t_cam);
    h.value(t_mid);
    h.value(exposure_ms);
    h.value(gain);
    auto pose = [&](TimeNs t) {
      h.value(t);
      h.matrix(T_w_c(t).matrix());
    };
    h.matrix(T_w_c(t_mid).matrix());
    for (int i = 0; i < config.blur.subframes; ++i) {
      const TimeNs t = subframeTime(t_mid, i);
      if (!config.rolling_shutter.enabled) {
        pose(t);
      } else {
        for (int b = 0; b < config.rolling_shutter.bands; ++b) pose(bandTime(t, b));
      }
    }
    return h.key();
  }

  // The view of a global-shutter sub-frame centred at t_center.
  PinholeView globalShutterView(TimeNs t_center, const PoseFunction& T_w_c, bool ground_truth) const {
    PinholeView view = baseView();
    view.depth = ground_truth && config.output_depth;
    view.instance_mask = ground_truth && config.output_mask;
    setTimeDependent(&view, t_center);
    view.T_w_c = T_w_c(t_center);
    return view;
  }

  // Renders one sub-frame (all rolling-shutter bands) into `raw`.
  void renderSubframe(TimeNs t_center, const PoseFunction& T_w_c, bool ground_truth) {
    if (!config.rolling_shutter.enabled) {
      renderer->render(globalShutterView(t_center, T_w_c, ground_truth), &raw);
      return;
    }
    PinholeView view = baseView();
    view.depth = ground_truth && config.output_depth;
    view.instance_mask = ground_truth && config.output_mask;
    const int bands = config.rolling_shutter.bands;
    for (int b = 0; b < bands; ++b) {
      view.row_begin = b * render_h / bands;
      view.row_end = (b + 1) * render_h / bands;
      view.clear = b == 0;
      const TimeNs t = bandTime(t_center, b);
      setTimeDependent(&view, t);
      view.T_w_c = T_w_c(t);
      renderer->draw(view);
    }
    renderer->readBack(view, &raw);
  }

  TimeNs exposureCentre(TimeNs t_cam) const { return t_cam + static_cast<TimeNs>(std::llround(config.td * 1e9)); }

  // Draw ahead: with one global-shutter sub-frame, the radiance render of a frame does not depend on the exposure
  // state (exposure and gain enter only the sensor pass), so the next frame can be drawn before this frame's sensor
  // pass runs: llvmpipe's threads rasterize it while this thread develops the current frame (and, in a stream,
  // while the estimator works on it). Skipped where the next frame will not be rendered (drops, black frames) or
  // probably comes from the cache (the last frame did); a wrong guess costs time, never changes a frame.
  bool drawsAhead(TimeNs t_next) const {
    if (config.blur.subframes != 1 || config.rolling_shutter.enabled) return false;
    if (cache && !last_frame_rendered) return false;
    const double ts = sceneTime(exposureCentre(t_next));
    return !inAny(config.faults.drops, ts) && !inAny(config.faults.black, ts);
  }

  std::optional<CameraFrame> frame(TimeNs t_cam, const PoseFunction& T_w_c, std::optional<TimeNs> t_next) {
    const bool drawn = drawn_ahead == t_cam;
    drawn_ahead.reset();
    const TimeNs t_mid = exposureCentre(t_cam);
    const double ts = sceneTime(t_mid);
    if (inAny(config.faults.drops, ts)) return std::nullopt;
    const CameraIntrinsics& k = camera.intrinsics();
    CameraFrame out;
    out.t = t_cam;
    out.T_w_c = T_w_c(t_mid);
    out.exposure_ms = exposure_ms;
    out.gain = gain;
    auto image = std::make_shared<GrayImage>();
    image->width = k.width;
    image->height = k.height;
    if (inAny(config.faults.black, ts)) {
      image->pixels.assign(static_cast<size_t>(k.width) * k.height, 0);
      out.black = true;
      if (config.output_depth) out.depth.assign(image->pixels.size(), 0.0f);
      if (config.output_mask) out.mask.assign(image->pixels.size(), 0);
      out.image = std::move(image);
      return out;
    }

    std::optional<RenderKey> key;
    if (cache) {
      key = frameKey(t_cam, t_mid, T_w_c);
      if (std::optional<CachedFrame> hit = cache->load(*key)) {
        image->pixels = std::move(hit->image);
        out.depth = std::move(hit->depth);
        out.mask = std::move(hit->mask);
        last_frame_rendered = false;
        if (config.photometric.auto_exposure) {
          // The mean as the sensor pipeline computes it: a sum of integers, exact in any order.
          uint64_t sum = 0;
          for (uint8_t dn : image->pixels) sum += dn;
          updateExposure(static_cast<double>(sum) / static_cast<double>(image->pixels.size()));
        }
        out.image = std::move(image);
        return out;
      }
    }

    // Motion blur: sub-frames at the centres of N equal slices of the exposure, averaged.
    const int n = config.blur.subframes;
    sensor.begin(n);
    std::vector<float> depth_render;
    std::vector<uint16_t> mask_render;
    last_frame_rendered = true;
    for (int i = 0; i < n; ++i) {
      const TimeNs t = subframeTime(t_mid, i);
      const bool ground_truth = i == n / 2;
      if (drawn) {  // drawn by the previous call (drawsAhead: one global-shutter sub-frame, the same view)
        renderer->readBack(globalShutterView(t, T_w_c, ground_truth), &raw);
        ++frames_drawn_ahead;
      } else {
        renderSubframe(t, T_w_c, ground_truth);
      }
      sensor.add(raw.radiance);
      if (ground_truth) {
        depth_render.swap(raw.depth);
        mask_render.swap(raw.instance);
      }
    }

    if (t_next && drawsAhead(*t_next)) {
      const TimeNs t_center = subframeTime(exposureCentre(*t_next), 0);
      renderer->draw(globalShutterView(t_center, T_w_c, true));
      renderer->flush();
      drawn_ahead = *t_next;
    }

    // Lens, vignetting, electrons, noise, gain, quantization (sensor_pipeline.h).
    SensorFrameParams params;
    params.exposure_ms = exposure_ms;
    params.gain = gain;
    params.noise_key = splitMix64(noise_key ^ static_cast<uint64_t>(t_cam));
    const double mean = sensor.develop(params, &image->pixels);

    // Ground truth: each output pixel takes the render pixel nearest to where its ray lands.
    if (config.output_depth) {
      out.depth.resize(image->pixels.size());
      cv::Mat src(render_h, render_w, CV_32FC1, depth_render.data());
      cv::Mat dst(k.height, k.width, CV_32FC1, out.depth.data());
      if (identity_warp) {
        src.copyTo(dst);
      } else {
        cv::remap(src, dst, map_x, map_y, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
      }
    }
    if (config.output_mask) {
      out.mask.resize(image->pixels.size());
      cv::Mat src(render_h, render_w, CV_16UC1, mask_render.data());
      cv::Mat dst(k.height, k.width, CV_16UC1, out.mask.data());
      if (identity_warp) {
        src.copyTo(dst);
      } else {
        cv::remap(src, dst, map_x, map_y, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
      }
    }

    if (config.photometric.auto_exposure) updateExposure(mean);
    if (key) cache->store(*key, CachedFrame{k.width, k.height, image->pixels, out.depth, out.mask});
    out.image = std::move(image);
    return out;
  }

  // Auto-exposure: move exposure x gain a fraction of the way (in log) towards the set point; exposure first, then
  // gain above max_exposure (as camera firmware does, to keep noise low).
  void updateExposure(double mean) {
    const PhotometricConfig& p = config.photometric;
    const double ratio = p.target_mean / std::max(mean, 0.5);
    const double total = exposure_ms * gain * std::pow(ratio, p.ae_rate);
    exposure_ms = std::clamp(total, p.min_exposure_ms, p.max_exposure_ms);
    gain = std::clamp(total / exposure_ms, 1.0, p.max_gain);
  }
};

CameraSimulator::CameraSimulator(std::shared_ptr<const Scene> scene, const CameraSimConfig& config,
                                 uint64_t scenario_seed, TimeNs time_origin)
    : impl_(std::make_unique<Impl>()) {
  config.validate("camera");
  impl_->scene = std::move(scene);
  impl_->config = config;
  impl_->camera = CameraModel(config.intrinsics);
  impl_->time_origin = time_origin;
  RandomStream stream(scenario_seed, "camera");
  impl_->noise_key = static_cast<uint64_t>(stream.uniform() * 0x1.0p53);
  impl_->exposure_ms = config.photometric.exposure_ms;
  impl_->gain = config.photometric.gain;
  SceneRendererOptions options;
  options.context.backend = config.backend;
  options.texture_filter = config.texture_filter;
  impl_->renderer = std::make_unique<SceneRenderer>(impl_->scene, options);
  impl_->setUpWarp();
}

CameraSimulator::~CameraSimulator() = default;

std::vector<TimeNs> CameraSimulator::frameTimes(TimeNs t_begin, TimeNs t_end) const {
  const double period_ns = 1e9 / impl_->config.rate_hz;
  std::vector<TimeNs> times;
  for (auto i = static_cast<int64_t>(std::ceil(static_cast<double>(t_begin) / period_ns - 1e-9));; ++i) {
    const auto t = static_cast<TimeNs>(std::llround(static_cast<double>(i) * period_ns));
    if (t > t_end) break;
    if (t >= t_begin) times.push_back(t);
  }
  return times;
}

std::optional<CameraFrame> CameraSimulator::render(TimeNs t_cam, const PoseFunction& T_w_b,
                                                   std::optional<TimeNs> t_next) {
  const Eigen::Isometry3d T_b_c = impl_->config.T_b_c;
  return impl_->frame(t_cam, [&](TimeNs t) { return T_w_b(t) * T_b_c; }, t_next);
}

void CameraSimulator::run(TimeNs t_begin, TimeNs t_end, const PoseFunction& T_w_b,
                          const std::function<void(CameraFrame&&)>& sink) {
  const std::vector<TimeNs> times = frameTimes(t_begin, t_end);
  for (size_t i = 0; i < times.size(); ++i) {
    std::optional<CameraFrame> frame =
        render(times[i], T_w_b, i + 1 < times.size() ? std::optional<TimeNs>(times[i + 1]) : std::nullopt);
    if (frame) sink(std::move(*frame));
  }
}

std::optional<CameraFrame> CameraSimulator::renderCameraPoses(TimeNs t_cam, const PoseFunction& T_w_c,
                                                              std::optional<TimeNs> t_next) {
  return impl_->frame(t_cam, T_w_c, t_next);
}

void CameraSimulator::setRenderCache(std::shared_ptr<RenderCache> cache) {
  Impl& m = *impl_;
  m.cache = std::move(cache);
  if (!m.cache) return;
  KeyHasher h;
  h.text("gvins camera frame v1");  // bump when the renderer or the sensor pipeline changes what they produce
  h.text(m.renderer->description());  // another GL implementation may rasterize differently
  h.key(sceneKey(*m.scene));
  h.key(cameraConfigKey(m.config));
  h.value(m.noise_key);
  h.value(m.time_origin);
  m.static_key = h.key();
}

size_t CameraSimulator::framesDrawnAhead() const { return impl_->frames_drawn_ahead; }

SceneRenderer::DrawStats CameraSimulator::lastDrawStats() const { return impl_->renderer->lastDrawStats(); }

RenderCache::Stats CameraSimulator::cacheStats() const {
  return impl_->cache ? impl_->cache->stats() : RenderCache::Stats{};
}

const CameraModel& CameraSimulator::camera() const { return impl_->camera; }
const CameraSimConfig& CameraSimulator::config() const { return impl_->config; }
Eigen::Vector2i CameraSimulator::renderSize() const { return {impl_->render_w, impl_->render_h}; }
std::string CameraSimulator::description() const { return impl_->renderer->description(); }

}  // namespace gvins::sim::render
