#include "gvins/estimator/frontend/frontend_config.h"

#include "gvins/common/error.h"

namespace gvins {

namespace {

void require(bool ok, const std::string& where, const std::string& field, const std::string& what) {
  if (!ok) throw InputError(where, 0, field, what);
}

using config_fields::Table;

Table fieldsOf(DetectorConfig& c) {
  return {{"max_features", &c.max_features},
          {"grid_cell_px", &c.grid_cell_px},
          {"min_distance_px", &c.min_distance_px},
          {"quality_level", &c.quality_level},
          {"subpix_half_window_px", &c.subpix_half_window_px},
          {"subpix_max_iterations", &c.subpix_max_iterations},
          {"subpix_epsilon_px", &c.subpix_epsilon_px},
          {"border_px", &c.border_px},
          {"num_threads", &c.num_threads}};
}

Table fieldsOf(TrackerConfig& c) {
  return {{"window_px", &c.window_px},
          {"max_pyramid_level", &c.max_pyramid_level},
          {"max_iterations", &c.max_iterations},
          {"epsilon_px", &c.epsilon_px},
          {"backward_check_px", &c.backward_check_px},
          {"backward_max_pyramid_level", &c.backward_max_pyramid_level},
          {"border_px", &c.border_px},
          {"ransac_threshold_px", &c.ransac_threshold_px},
          {"ransac_confidence", &c.ransac_confidence},
          {"ransac_min_points", &c.ransac_min_points},
          {"use_ins_prediction", &c.use_ins_prediction},
          {"check_histogram", &c.check_histogram},
          {"histogram_change_ratio", &c.histogram_change_ratio},
          {"use_clahe", &c.use_clahe},
          {"clahe_clip_limit", &c.clahe_clip_limit},
          {"clahe_tile_px", &c.clahe_tile_px}};
}

Table fieldsOf(KeyframeConfig& c) {
  return {{"min_parallax_px", &c.min_parallax_px},
          {"max_interval_s", &c.max_interval_s},
          {"min_interval_s", &c.min_interval_s},
          {"triangulation_parallax_px", &c.triangulation_parallax_px},
          {"min_depth_m", &c.min_depth_m},
          {"max_depth_m", &c.max_depth_m},
          {"max_reprojection_px", &c.max_reprojection_px},
          {"max_keyframe_history", &c.max_keyframe_history},
          {"use_all_frames", &c.use_all_frames},
          {"min_triangulation_keyframes", &c.min_triangulation_keyframes},
          {"use_backend_poses", &c.use_backend_poses}};
}

Table fieldsOf(RefineConfig& c) {
  return {{"enabled", &c.enabled},
          {"window_px", &c.window_px},
          {"max_iterations", &c.max_iterations},
          {"epsilon_px", &c.epsilon_px},
          {"max_dissimilarity", &c.max_dissimilarity},
          {"max_shift_px", &c.max_shift_px},
          {"min_scale", &c.min_scale},
          {"max_scale", &c.max_scale},
          {"max_anisotropy", &c.max_anisotropy},
          {"min_gain", &c.min_gain},
          {"max_gain", &c.max_gain},
          {"min_gradient", &c.min_gradient},
          {"renew_at_keyframes", &c.renew_at_keyframes},
          {"account_for_noise", &c.account_for_noise},
          {"min_snr", &c.min_snr}};
}

}  // namespace

void DetectorConfig::validate(const std::string& where) const {
  require(max_features > 0, where, "max_features", "must be > 0");
  require(grid_cell_px >= 16, where, "grid_cell_px", "must be >= 16");
  require(min_distance_px >= 0.0, where, "min_distance_px", "must be >= 0");
  require(quality_level > 0.0 && quality_level < 1.0, where, "quality_level", "must be in (0, 1)");
  require(subpix_half_window_px >= 1, where, "subpix_half_window_px", "must be >= 1");
  require(subpix_max_iterations >= 1, where, "subpix_max_iterations", "must be >= 1");
  require(subpix_epsilon_px > 0.0, where, "subpix_epsilon_px", "must be > 0");
  require(border_px >= 0, where, "border_px", "must be >= 0");
  require(num_threads >= 1, where, "num_threads", "must be >= 1");
}

void TrackerConfig::validate(const std::string& where) const {
  require(window_px >= 5 && window_px % 2 == 1, where, "window_px", "must be odd and >= 5");
  require(max_pyramid_level >= 0 && max_pyramid_level <= 6, where, "max_pyramid_level", "must be in [0, 6]");
  require(max_iterations >= 1, where, "max_iterations", "must be >= 1");
  require(epsilon_px > 0.0, where, "epsilon_px", "must be > 0");
  require(backward_check_px > 0.0, where, "backward_check_px", "must be > 0");
  require(backward_max_pyramid_level >= 0 && backward_max_pyramid_level <= max_pyramid_level, where,
          "backward_max_pyramid_level", "must be in [0, max_pyramid_level]");
  require(border_px >= 0, where, "border_px", "must be >= 0");
  require(ransac_threshold_px > 0.0, where, "ransac_threshold_px", "must be > 0");
  require(ransac_confidence > 0.0 && ransac_confidence < 1.0, where, "ransac_confidence", "must be in (0, 1)");
  require(ransac_min_points >= 8, where, "ransac_min_points", "must be >= 8 (eight-point minimum)");
  require(histogram_change_ratio > 0.0, where, "histogram_change_ratio", "must be > 0");
  require(clahe_clip_limit > 0.0, where, "clahe_clip_limit", "must be > 0");
  require(clahe_tile_px >= 1, where, "clahe_tile_px", "must be >= 1");
}

void KeyframeConfig::validate(const std::string& where) const {
  require(min_parallax_px > 0.0, where, "min_parallax_px", "must be > 0");
  require(max_interval_s > 0.0, where, "max_interval_s", "must be > 0");
  require(min_interval_s >= 0.0 && min_interval_s < max_interval_s, where, "min_interval_s",
          "must be in [0, max_interval_s)");
  require(triangulation_parallax_px > 0.0, where, "triangulation_parallax_px", "must be > 0");
  require(min_depth_m > 0.0, where, "min_depth_m", "must be > 0");
  require(max_depth_m > min_depth_m, where, "max_depth_m", "must be > min_depth_m");
  require(max_reprojection_px > 0.0, where, "max_reprojection_px", "must be > 0");
  require(max_keyframe_history >= 2, where, "max_keyframe_history", "must be >= 2");
  require(min_triangulation_keyframes >= 2 && min_triangulation_keyframes <= max_keyframe_history, where,
          "min_triangulation_keyframes", "must be in [2, max_keyframe_history]");
}

void RefineConfig::validate(const std::string& where) const {
  require(window_px >= 5 && window_px % 2 == 1 && window_px <= 41, where, "window_px", "must be odd, in [5, 41]");
  require(max_iterations >= 1, where, "max_iterations", "must be >= 1");
  require(epsilon_px > 0.0, where, "epsilon_px", "must be > 0");
  require(max_dissimilarity > 0.0 && max_dissimilarity <= 1.0, where, "max_dissimilarity", "must be in (0, 1]");
  require(max_shift_px > 0.0, where, "max_shift_px", "must be > 0");
  require(min_scale > 0.0 && min_scale < 1.0, where, "min_scale", "must be in (0, 1)");
  require(max_scale > 1.0, where, "max_scale", "must be > 1");
  require(max_anisotropy >= 1.0, where, "max_anisotropy", "must be >= 1");
  require(min_gain > 0.0 && min_gain < 1.0, where, "min_gain", "must be in (0, 1)");
  require(max_gain > 1.0, where, "max_gain", "must be > 1");
  require(min_gradient >= 0.0, where, "min_gradient", "must be >= 0");
  require(min_snr >= 0.0, where, "min_snr", "must be >= 0");
}

void FrontendConfig::validate(const std::string& where) const {
  detector.validate(where + ".detector");
  tracker.validate(where + ".tracker");
  keyframe.validate(where + ".keyframe");
  refine.validate(where + ".refine");
}

Table frontendConfigFields(FrontendConfig& c) {
  Table t;
  for (Table section : {config_fields::withPrefix("detector", fieldsOf(c.detector)),
                        config_fields::withPrefix("tracker", fieldsOf(c.tracker)),
                        config_fields::withPrefix("keyframe", fieldsOf(c.keyframe)),
                        config_fields::withPrefix("refine", fieldsOf(c.refine))}) {
    t.insert(t.end(), section.begin(), section.end());
  }
  return t;
}

FrontendConfig loadFrontendConfig(const YAML::Node& node, const std::string& file) {
  FrontendConfig c;
  config_fields::loadFields(frontendConfigFields(c), node, file, "frontend");
  c.validate(file + ": frontend");
  return c;
}

YAML::Node toYaml(const FrontendConfig& config) {
  FrontendConfig c = config;  // the table points into a mutable configuration; writing only reads
  YAML::Node out(YAML::NodeType::Map);
  config_fields::writeFields(frontendConfigFields(c), &out);
  return out;
}

}  // namespace gvins
