#pragma once
/// Settings of the visual part of the sliding window (IC-GVINS paper §III.D–E; values from the paper and the
/// public implementation where they exist). SI inside; the YAML keys (section `estimator.visual`) carry units.

#include <optional>
#include <string>

#include "gvins/common/io/config_fields.h"
#include "gvins/common/units.h"

namespace gvins {

/// Which sensors the estimator fuses (DESIGN §6, `gvins run --mode`).
enum class EstimatorMode {
  kGins,   ///< GNSS/INS, no camera (the camera stream is ignored)
  kVins,   ///< GNSS only for the first vins_gnss_s after initialization (w frame and heading), then camera + IMU
  kGvins,  ///< GNSS, camera and IMU all along
};
std::string toString(EstimatorMode mode);
/// "gins" / "vins" / "gvins"; throws InputError naming `where` for anything else.
EstimatorMode parseEstimatorMode(const std::string& text, const std::string& where);

struct VisualConfig {
  /// Keyframes kept in the window (paper: 10). The window also holds the GNSS-second nodes between them; the
  /// oldest node is marginalized while there are more keyframes than this, or more nodes than window_size
  /// (a long stop, where GNSS seconds arrive and keyframes do not, so the GNSS nodes never push the
  /// keyframes out while the vehicle moves).
  int window_keyframes = 10;
  double pixel_std = 1.5;              ///< reprojection σ (px); factor σ = pixel_std / f̄ (IC-GVINS)
  double huber_delta = 1.0;            ///< Huber loss on the reprojection factors, both passes (whitened units)
  double chi2_threshold = 5.991;       ///< 2 DoF, 95 %: failing factors leave the second pass
  double min_depth_m = 1.0;            ///< culling: an observation with depth outside [min, max] is an outlier
  double max_depth_m = 100.0;
  double max_observation_error_px = 4.5;  ///< culling: an observation above this is an outlier
  double max_landmark_mean_error_px = 1.5;  ///< culling: a landmark above this mean leaves the map
  /// Online extrinsic and time-offset estimation, released once the window holds window_keyframes keyframes.
  bool estimate_extrinsic = true;
  bool estimate_td = true;
  double extrinsic_prior_position_std_m = 0.05;   ///< prior σ of T_b_c around sensors.yaml (m)
  double extrinsic_prior_rotation_std_rad = 1.0 * kDegToRad;  ///< (rad; YAML extrinsic_prior_rotation_std_deg)
  double td_prior_std_s = 0.01;                   ///< prior σ of td around sensors.yaml (s)
  /// Excitation gate of td (0 = off, the default): td is free in a solve only when the window's keyframes
  /// turned through at least this much in all (the sum of the rotation angles between consecutive keyframes).
  /// Driving straight at constant speed a time shift is a shift of every camera along the track, which the
  /// landmark depths and the extrinsic translation take up, so the data cannot hold td and it drifts (to ~57 ms
  /// in ci_darkness's tunnel). Observability-aware self-calibration updates a calibration only on the segments
  /// that excite it (Schneider et al., "Observability-Aware Self-Calibration of Visual and Inertial Sensors for
  /// Ego-Motion Estimation", IEEE Sensors Journal 2019). (rad; YAML calibration_min_rotation_deg)
  double calibration_min_rotation_rad = 0.0;
  double extrinsic_max_jump_m = 1.0;   ///< an estimate moving further in one solve is refused (IC-GVINS)
  double extrinsic_max_jump_rad = 5.0 * kDegToRad;  ///< (rad; YAML extrinsic_max_jump_deg)
  double vins_gnss_s = 5.0;            ///< mode vins: GNSS used this long after initialization (s)
  /// What becomes of a landmark anchored in the oldest keyframe when that keyframe is marginalized while later
  /// keyframes still see it. true: it moves its anchor to the next keyframe that sees it and stays in the window;
  /// its observation in the marginalized keyframe is dropped, not marginalized, so the prior keeps nothing of it.
  /// false (IC-GVINS, ic_gvins.cc): it is marginalized with all its observations and leaves the map (the front-end
  /// drops the track), so what it said about the scale stays in the prior. Unset: false in mode vins, where the
  /// scale has nothing else to hold it (open_sky_loop_world seed 1: ATE 11.7 m against 29.0 m re-anchored), true
  /// in gvins, where GNSS holds it and the long tracks pulled td (open sky: ATE 0.016 against 0.033 m).
  std::optional<bool> reanchor_landmarks;
  bool reanchorLandmarks(EstimatorMode mode) const { return reanchor_landmarks.value_or(mode != EstimatorMode::kVins); }

  /// Throws InputError naming `source` for values out of range.
  void validate(const std::string& source) const;
};

/// The keys of the section `visual` of the estimator configuration (paths below the section), bound to `v`.
config_fields::Table visualConfigFields(VisualConfig& v);

}  // namespace gvins
