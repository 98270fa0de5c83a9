#pragma once
/// Configuration of the rendered camera: lens, timing, photometric sensor model, motion blur, rolling shutter,
/// illumination schedule and scheduled faults. Plain structs with in-class defaults; loadCameraSimConfig()
/// fills them from a YAML mapping (a scenario's camera section) strictly: unknown keys and bad values are
/// InputErrors naming the file, line and key path. Times in the schedules are seconds since the simulator's time
/// origin (scene time), durations in seconds; keys in other units say so (`exposure_ms`, `line_time_us`).

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include "gvins/common/camera_model.h"
#include "gvins/simulator/render/gl_context.h"
#include "gvins/simulator/render/scene.h"
#include "gvins/simulator/render/scene_renderer.h"

namespace gvins::sim::render {

/// Exposure, gain and the sensor's noise. Digital number (DN, 0..255) of a pixel:
///   DN = gain x (S + shot + read) / e_per_dn,  S = L x exposure_ms x responsivity x e_per_dn x vignette(u, v)
/// with scene radiance L (lit albedo, nominally 0..1), shot noise ~ N(0, S), read noise ~ N(0, read_noise²) in
/// electrons, e_per_dn = full_well / 255 (at gain 1 a full well is 255 DN); then rounded and clamped to 0..255.
struct PhotometricConfig {
  double exposure_ms = 8.0;              ///< exposure time (ms) when auto-exposure is off; start value when on
  double gain = 1.0;                     ///< analogue gain (x), >= 1 when auto-exposure is on
  double responsivity = 28.0;            ///< DN per ms for radiance 1 at gain 1 (8 ms: radiance 1 -> 224 DN)
  bool auto_exposure = false;            ///< adapt exposure (then gain) to reach target_mean
  double target_mean = 110.0;            ///< DN, auto-exposure set point for the frame mean
  double ae_rate = 0.5;                  ///< fraction of the log-brightness error corrected per frame (0..1]
  double min_exposure_ms = 0.05;         ///< auto-exposure limits
  double max_exposure_ms = 20.0;
  double max_gain = 16.0;
  double vignetting = 0.25;              ///< relative light loss at the image corner: 1 - v (r/r_corner)², 0..1
  bool noise = true;                     ///< shot and read noise on/off
  double full_well = 8000.0;             ///< electrons
  double read_noise = 4.0;               ///< electrons, σ
};

/// Motion blur: the frame is the mean of `subframes` renders spread evenly over the exposure.
struct MotionBlurConfig {
  int subframes = 1;  ///< 1 = no blur
};

/// Rolling shutter: row r is exposed line_time later than row r-1; rendered in `bands` horizontal bands of the ideal
/// (undistorted) image, each with the pose at its centre row's time. Approximations: time is constant within a band
/// (error <= half a band's readout), and the band's row is the ideal-image row, which differs from the distorted row
/// by the lens distortion's vertical displacement. Each band re-draws the scene's geometry (cost ~ bands x vertices).
struct RollingShutterConfig {
  bool enabled = false;
  double line_time_us = 30.0;  ///< µs per row
  int bands = 16;
};

/// A scheduled change of the global illumination: from 1 the factor ramps linearly to `factor` over `ramp` s
/// starting at `start`, holds until `end`, and ramps back over `ramp` s (sudden darkening: ramp small).
struct IlluminationEvent {
  double start = 0.0;   ///< s
  double end = 0.0;     ///< s, >= start
  double factor = 0.2;  ///< >= 0
  double ramp = 0.2;    ///< s, >= 0
};

/// Cloud shadows drifting over the scene.
struct CloudConfig {
  double strength = 0.0;  ///< 0..1, light removed under a cloud; 0 = clear sky
  double scale_m = 60.0;  ///< size of the cloud pattern (m)
  Eigen::Vector2d wind_ne = Eigen::Vector2d(3.0, 1.0);  ///< m/s, north/east drift of the shadows
};

/// An interval [start, end] in scene time (s).
struct TimeInterval {
  double start = 0.0;
  double end = 0.0;
};

/// Scheduled camera faults: frames in a drop interval are not delivered; frames in a black interval are all 0.
struct CameraFaults {
  std::vector<TimeInterval> drops;
  std::vector<TimeInterval> black;
};

/// A camera calibration: what the estimator is told in sensors.yaml (CameraSimConfig::assumed), or the truth.
struct CameraCalibration {
  CameraIntrinsics intrinsics;                              ///< lens and resolution
  Eigen::Isometry3d T_b_c = Eigen::Isometry3d::Identity();  ///< camera to body (p_b = R_b_c p_c + t_b_c)
  double td = 0.0;                                          ///< s: a frame stamped t was exposed at IMU time t + td
};

/// The whole rendered camera. The top-level intrinsics, T_b_c and td are the truth the frames are rendered with;
/// `assumed` is what sensors.yaml (and Simulator::sensors()) states: equal to the truth unless the scenario's
/// `assumed:` section overrides some of it (a calibration the estimator must discover).
struct CameraSimConfig {
  CameraIntrinsics intrinsics;                                  ///< lens, resolution (the estimator's model)
  double rate_hz = 10.0;                                        ///< frame rate (Hz); frames at integer multiples of 1/rate
  Eigen::Isometry3d T_b_c = Eigen::Isometry3d::Identity();      ///< camera to body (p_b = R_b_c p_c + t_b_c)
  double td = 0.0;                                              ///< s: a frame stamped t was exposed at IMU time t + td
  PhotometricConfig photometric;
  MotionBlurConfig blur;
  RollingShutterConfig rolling_shutter;
  std::vector<IlluminationEvent> illumination_events;
  CloudConfig clouds;
  CameraFaults faults;
  DynamicLevel dynamic_level = DynamicLevel::kMid;              ///< which moving objects exist
  bool output_depth = false;                                    ///< per-frame metric depth ground truth
  bool output_mask = false;                                     ///< per-frame instance mask ground truth
  GlBackend backend = GlBackend::kOsMesa;
  TextureFilter texture_filter = TextureFilter::kTrilinear;   ///< trilinear, or the faster bilinear-nearest-mip
  CameraCalibration assumed;                                    ///< the calibration sensors.yaml states

  /// The true calibration (intrinsics, T_b_c, td above) as one value.
  CameraCalibration truth() const { return {intrinsics, T_b_c, td}; }

  /// Throws InputError naming `where` for an out-of-range value.
  void validate(const std::string& where) const;
};

/// Global illumination factor of the schedule at scene time t (s): the product of the events' factors.
double illuminationFactor(const std::vector<IlluminationEvent>& events, double t);

/// Fills a CameraSimConfig from a YAML mapping (`key_path` e.g. "camera" names it in errors). Keys:
///   width height fx fy cx cy k1 k2 p1 p2 k3 rate_hz td_ms  T_b_c: {translation: [..], rpy_deg: [..]}
///   photometric: {exposure_ms, gain, responsivity, auto_exposure, target_mean, ae_rate, min_exposure_ms,
///                 max_exposure_ms, max_gain, vignetting, noise, full_well, read_noise}
///   blur_subframes  rolling_shutter: {enabled, line_time_us, bands}
///   illumination_events: [{start, end, factor, ramp}]  clouds: {strength, scale_m, wind_ne}
///   faults: {drops: [[start, end]], black: [[start, end]]}  dynamic_level  depth  mask  backend (osmesa | egl)
///   assumed: {fx, fy, cx, cy, k1, k2, p1, p2, k3, td_ms, T_b_c: {translation, rpy_deg}}: the calibration
///     sensors.yaml states, each key overriding the true value above (absent keys: the truth; the resolution is
///     never overridden). T_b_c.translation and T_b_c.rpy_deg override separately.
CameraSimConfig loadCameraSimConfig(const YAML::Node& node, const std::string& file, const std::string& key_path);

}  // namespace gvins::sim::render
