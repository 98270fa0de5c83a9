#include "gvins/estimator/visual_config.h"

#include "gvins/common/error.h"

namespace gvins {

std::string toString(EstimatorMode mode) {
  switch (mode) {
    case EstimatorMode::kGins: return "gins";
    case EstimatorMode::kVins: return "vins";
    case EstimatorMode::kGvins: return "gvins";
  }
  return "?";
}

EstimatorMode parseEstimatorMode(const std::string& text, const std::string& where) {
  if (text == "gins") return EstimatorMode::kGins;
  if (text == "vins") return EstimatorMode::kVins;
  if (text == "gvins") return EstimatorMode::kGvins;
  throw InputError(where + ": mode '" + text + "' is not one of gins, vins, gvins");
}

config_fields::Table visualConfigFields(VisualConfig& v) {
  using config_fields::atLeast;
  using config_fields::positive;
  return {
      {"window_keyframes", &v.window_keyframes, 1.0, atLeast(2)},
      {"pixel_std_px", &v.pixel_std, 1.0, positive()},
      {"huber_delta", &v.huber_delta, 1.0, positive()},
      {"chi2_threshold", &v.chi2_threshold, 1.0, positive()},
      {"min_depth_m", &v.min_depth_m, 1.0, positive()},
      {"max_depth_m", &v.max_depth_m},
      {"max_observation_error_px", &v.max_observation_error_px, 1.0, positive()},
      {"max_landmark_mean_error_px", &v.max_landmark_mean_error_px, 1.0, positive()},
      {"estimate_extrinsic", &v.estimate_extrinsic},
      {"estimate_td", &v.estimate_td},
      {"extrinsic_prior_position_std_m", &v.extrinsic_prior_position_std_m, 1.0, positive()},
      {"extrinsic_prior_rotation_std_deg", &v.extrinsic_prior_rotation_std_rad, kDegToRad, positive()},
      {"td_prior_std_s", &v.td_prior_std_s, 1.0, positive()},
      {"calibration_min_rotation_deg", &v.calibration_min_rotation_rad, kDegToRad, atLeast(0.0)},
      {"extrinsic_max_jump_m", &v.extrinsic_max_jump_m, 1.0, positive()},
      {"extrinsic_max_jump_deg", &v.extrinsic_max_jump_rad, kDegToRad, positive()},
      {"vins_gnss_s", &v.vins_gnss_s, 1.0, atLeast(0.0)},
      {"reanchor_landmarks", &v.reanchor_landmarks},
  };
}

void VisualConfig::validate(const std::string& source) const {
  VisualConfig copy = *this;  // the table points into a mutable configuration; validation only reads
  config_fields::validateFields(config_fields::withPrefix("visual", visualConfigFields(copy)), source);
  // Cross-field, by hand.
  if (!(max_depth_m > min_depth_m)) throw InputError(source, 0, "visual.max_depth_m", "must be > visual.min_depth_m");
}

}  // namespace gvins
