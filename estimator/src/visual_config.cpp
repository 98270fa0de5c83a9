#include "gvins/estimator/visual_config.h"

#include <cmath>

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

void VisualConfig::validate(const std::string& source) const {
  auto positive = [&](double v, const char* key) {
    if (!(v > 0.0) || !std::isfinite(v)) throw InputError(source, 0, key, "must be > 0");
  };
  if (window_keyframes < 2) throw InputError(source, 0, "visual.window_keyframes", "must be >= 2");
  positive(pixel_std, "visual.pixel_std_px");
  positive(huber_delta, "visual.huber_delta");
  positive(chi2_threshold, "visual.chi2_threshold");
  positive(min_depth_m, "visual.min_depth_m");
  if (!(max_depth_m > min_depth_m)) throw InputError(source, 0, "visual.max_depth_m", "must be > visual.min_depth_m");
  positive(max_observation_error_px, "visual.max_observation_error_px");
  positive(max_landmark_mean_error_px, "visual.max_landmark_mean_error_px");
  positive(extrinsic_prior_position_std_m, "visual.extrinsic_prior_position_std_m");
  positive(extrinsic_prior_rotation_std_rad, "visual.extrinsic_prior_rotation_std_deg");
  positive(td_prior_std_s, "visual.td_prior_std_s");
  positive(extrinsic_max_jump_m, "visual.extrinsic_max_jump_m");
  positive(extrinsic_max_jump_rad, "visual.extrinsic_max_jump_deg");
  if (!(vins_gnss_s >= 0.0) || !std::isfinite(vins_gnss_s))
    throw InputError(source, 0, "visual.vins_gnss_s", "must be >= 0");
}

}  // namespace gvins
