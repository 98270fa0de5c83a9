#pragma once
/// The rendered camera: given the body pose as a function of time, produces the 8-bit frames the camera would
/// deliver, with ground truth (pose, depth, instance mask).
///
/// Pipeline per frame: for each motion-blur sub-frame (and rolling-shutter band) the ideal pinhole image is rendered
/// over the distorted image's field of view plus a margin (SceneRenderer); the sub-frames are averaged; then one fused
/// pass per output pixel (sensor_pipeline.h) samples the average bilinearly where the pixel's ray lands (the camera
/// model's undistortion, so the frame obeys the radtan model exactly) and applies exposure x gain x vignetting, shot
/// and read noise and 8-bit quantization; auto-exposure updates for the next frame; scheduled faults drop or black
/// out frames.
///
/// Timing (DESIGN §3): a frame stamped t_cam is exposed at IMU time t_cam + td. That instant is the centre of the
/// exposure (of row 0 with rolling shutter; row r is r x line_time later). Moving objects and illumination use scene
/// time = (IMU time - time_origin) in seconds.
///
/// Determinism: the noise of a frame is drawn from the seeded "camera" RandomStream keyed by the frame's stamp, so it
/// does not depend on which other frames were rendered. Rendering itself is deterministic on OSMesa. The seed is
/// the scenario's camera seed (`seeds.camera`, default `seeds.scenario`), not the IMU/GNSS sensor seed, so a study
/// over `--seed` renders the same frames and a render cache (setRenderCache) serves them.

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "gvins/common/camera_model.h"
#include "gvins/common/gps_time.h"
#include "gvins/common/measurements.h"
#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/render/render_cache.h"
#include "gvins/simulator/render/scene.h"
#include "gvins/simulator/render/scene_renderer.h"

namespace gvins::sim::render {

/// Body pose T_w_b at an IMU time (ns) — e.g. the truth's dense output.
using PoseFunction = std::function<Eigen::Isometry3d(TimeNs t_imu)>;

/// One simulated frame with its ground truth.
struct CameraFrame {
  TimeNs t = 0;                           ///< camera stamp
  std::shared_ptr<const GrayImage> image; ///< 8-bit, width x height of the intrinsics
  Eigen::Isometry3d T_w_c = Eigen::Isometry3d::Identity();  ///< camera pose at the exposure centre (row 0)
  double exposure_ms = 0.0;               ///< exposure actually used
  double gain = 1.0;                      ///< gain actually used
  bool black = false;                     ///< a scheduled black frame
  std::vector<float> depth;               ///< camera z (m) per pixel, 0 = sky; empty unless output_depth
  std::vector<uint16_t> mask;             ///< moving-object instance id per pixel, 0 = static; empty unless output_mask

  /// The frame as the measurement stream carries it.
  ImageFrame toImageFrame() const { return ImageFrame{t, image, ""}; }
};

/// Renders frames of one camera. Owns a GL context (not thread-safe; use from one thread). Frames with
/// auto-exposure must be requested in time order (the controller carries state from frame to frame).
class CameraSimulator {
 public:
  /// Creates the renderer (throws InputError if the GL context cannot be created or the config is invalid).
  /// `scenario_seed` seeds the "camera" random stream (image noise); `time_origin` is the IMU time of scene time 0.
  CameraSimulator(std::shared_ptr<const Scene> scene, const CameraSimConfig& config, uint64_t scenario_seed,
                  TimeNs time_origin);
  ~CameraSimulator();
  CameraSimulator(const CameraSimulator&) = delete;
  CameraSimulator& operator=(const CameraSimulator&) = delete;

  /// Camera stamps in [t_begin, t_end]: the integer multiples of the frame period (1 / rate_hz).
  std::vector<TimeNs> frameTimes(TimeNs t_begin, TimeNs t_end) const;

  /// Renders the frame stamped t_cam from the body pose function; std::nullopt if a scheduled drop removes it.
  /// `t_next`, the stamp the caller will ask for next (if known), lets the camera draw that frame ahead: GL then
  /// rasterizes it on llvmpipe's threads while this call's sensor pass runs and until the next call. The frames are
  /// the same with or without it (render_draw_ahead_test.cpp); a next call for another stamp discards the draw.
  /// The next call must use the same pose function.
  std::optional<CameraFrame> render(TimeNs t_cam, const PoseFunction& T_w_b,
                                    std::optional<TimeNs> t_next = std::nullopt);

  /// Renders every frame stamped in [t_begin, t_end] in time order and hands each delivered frame to `sink`
  /// (dropped frames are skipped). T_w_b is queried at IMU times up to exposure/2 (+ readout with rolling shutter)
  /// around each t_cam + td, so it must be defined slightly beyond the span.
  void run(TimeNs t_begin, TimeNs t_end, const PoseFunction& T_w_b, const std::function<void(CameraFrame&&)>& sink);

  /// Same as render(), with the camera pose directly: T_w_c(t_imu).
  std::optional<CameraFrame> renderCameraPoses(TimeNs t_cam, const PoseFunction& T_w_c,
                                               std::optional<TimeNs> t_next = std::nullopt);

  /// Reads frames from and writes them to `cache` (render_cache.h: keyed by everything that determines a frame);
  /// nullptr switches caching off. A cached frame is byte-identical to the rendered one.
  void setRenderCache(std::shared_ptr<RenderCache> cache);
  /// Lookup counts of the cache (all zero without one).
  RenderCache::Stats cacheStats() const;
  /// Frames so far whose GL draw had been issued ahead by the previous call (render's t_next) and was used.
  size_t framesDrawnAhead() const;
  /// What the renderer's last draw did with the static cells (in the frustum, drawn; scene_renderer.h).
  SceneRenderer::DrawStats lastDrawStats() const;

  const CameraModel& camera() const;
  const CameraSimConfig& config() const;
  /// Size of the ideal pinhole render (distorted field of view plus margin), pixels.
  Eigen::Vector2i renderSize() const;
  /// GL renderer and version strings.
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gvins::sim::render
