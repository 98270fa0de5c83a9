#include "gvins/estimator/gins_config.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "gvins/common/error.h"
#include "gvins/common/io/yaml_strict.h"
#include "gvins/common/rotation.h"
#include "gvins/common/units.h"

namespace gvins {

namespace {

/// A YAML map where every key is optional but every present key must be known (strict loading).
class StrictMap {
 public:
  StrictMap(const YAML::Node& node, std::string path, const std::string& source)
      : node_(node), path_(std::move(path)), source_(source) {
    if (node_ && !node_.IsMap()) fail(node_, "", "must be a map");
  }
  ~StrictMap() = default;

  bool has(const char* key) {
    seen_.insert(key);
    return node_ && node_[key];
  }
  void number(const char* key, double* v) {
    if (!has(key)) return;
    const YAML::Node n = node_[key];
    *v = yaml_strict::as<double>(n, source_, path_ + key, "a finite number");
  }
  /// A key in a datasheet unit: the field gets value × to_si (units.h); absent, the field keeps its value.
  void scaled(const char* key, double* v, double to_si) {
    if (!has(key)) return;
    double value = 0.0;
    number(key, &value);
    *v = value * to_si;
  }
  void integer(const char* key, int* v) {
    if (!has(key)) return;
    const YAML::Node n = node_[key];
    *v = yaml_strict::as<int>(n, source_, path_ + key, "an integer");
  }
  void boolean(const char* key, bool* v) {
    if (!has(key)) return;
    const YAML::Node n = node_[key];
    *v = yaml_strict::as<bool>(n, source_, path_ + key, "true or false");
  }
  void vector3(const char* key, Eigen::Vector3d* v) {
    if (!has(key)) return;
    const YAML::Node n = node_[key];
    if (!n.IsSequence() || n.size() != 3) fail(n, key, "must be a list of 3 numbers");
    for (int i = 0; i < 3; ++i) {
      (*v)[i] = yaml_strict::as<double>(n[i], source_, path_ + key, "a list of 3 numbers");
    }
  }
  StrictMap sub(const char* key) {
    seen_.insert(key);
    return StrictMap(node_ ? node_[key] : YAML::Node(), path_ + key + ".", source_);
  }
  /// Rejects keys nobody asked for.
  void finish() const {
    // Paths here end with '.', the helper joins with one.
    yaml_strict::checkKeys(node_, source_, path_.empty() ? path_ : path_.substr(0, path_.size() - 1), seen_);
  }

 private:
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& message) const {
    const int line = n.Mark().is_null() ? 0 : n.Mark().line + 1;
    throw InputError(source_, line, path_ + key, message);
  }
  YAML::Node node_;
  std::string path_;
  std::string source_;
  std::set<std::string> seen_;
};

GinsConfig parseRoot(const YAML::Node& root_node, const std::string& source, const GinsConfig& base,
                     const std::string& key_prefix) {
  GinsConfig c = base;
  StrictMap root(root_node, key_prefix, source);
  {
    StrictMap m = root.sub("imu_noise");
    ImuNoiseModel& n = c.imu_noise;
    if (root.has("imu_noise")) c.imu_noise_from_config = true;
    // Only the keys given replace a value; the others keep the base's (the dataset's or the default) bit for bit.
    m.scaled("arw_deg_per_sqrt_hr", &n.gyro_arw, kDegPerSqrtHour);
    m.scaled("vrw_m_per_s_per_sqrt_hr", &n.accel_vrw, kMPerSPerSqrtHour);
    m.scaled("gyro_bias_std_deg_per_hr", &n.gyro_bias_std, kDegPerHour);
    m.scaled("accel_bias_std_mgal", &n.accel_bias_std, kMilliGal);
    m.scaled("corr_time_hr", &n.bias_corr_time, kHour);
    m.scaled("gyro_scale_ppm", &n.gyro_scale_std, kPpm);
    m.scaled("gyro_misalignment_deg", &n.gyro_misalignment_std, kDegToRad);
    m.finish();
  }
  if (root.has("origin")) {
    StrictMap m = root.sub("origin");
    double lat = std::nan(""), lon = std::nan(""), h = std::nan("");
    m.number("lat_deg", &lat);
    m.number("lon_deg", &lon);
    m.number("h_m", &h);
    m.finish();
    if (!std::isfinite(lat) || !std::isfinite(lon) || !std::isfinite(h))
      throw InputError(source, 0, key_prefix + "origin", "needs lat_deg, lon_deg and h_m");
    c.origin = Geodetic{lat * kDegToRad, lon * kDegToRad, h};
  }
  root.number("imu_rate_hz", &c.imu_rate_hz);
  root.boolean("earth_rotation", &c.earth_rotation);
  {
    StrictMap m = root.sub("window");
    m.integer("size", &c.window_size);
    m.integer("first_pass_iterations", &c.first_pass_iterations);
    m.integer("second_pass_iterations", &c.second_pass_iterations);
    m.number("reintegration_sigmas", &c.reintegration_sigmas);
    m.finish();
  }
  {
    StrictMap m = root.sub("chi2");
    m.boolean("enabled", &c.chi2_enabled);
    m.number("threshold", &c.chi2_threshold);
    m.number("huber_delta", &c.huber_delta);
    m.finish();
  }
  {
    StrictMap m = root.sub("gnss");
    m.boolean("enabled", &c.gnss_enabled);
    m.vector3("lever_arm_m", &c.gnss_lever_b);
    m.number("max_std_m", &c.gnss_max_std_m);
    m.number("snap_s", &c.gnss_snap_s);
    m.number("node_latency_s", &c.node_latency_s);
    m.number("min_std_m", &c.gnss_min_std_m);
    m.boolean("outlier_rejection", &c.gnss_outlier_rejection);
    m.number("outlier_chi2", &c.gnss_outlier_chi2);
    m.number("outlier_prediction_std_m", &c.gnss_outlier_prediction_std_m);
    m.number("outlier_max_accel_m_per_s2", &c.gnss_outlier_max_accel_m_per_s2);
    m.finish();
  }
  {
    StrictMap m = root.sub("odometer");
    m.boolean("enabled", &c.odometer_enabled);
    m.vector3("lever_arm_m", &c.odometer.lever_b);
    if (m.has("nhc_lever_arm_m")) {
      Eigen::Vector3d l = c.odometer.nhc_lever_b.value_or(c.odometer.lever_b);
      m.vector3("nhc_lever_arm_m", &l);
      c.odometer.nhc_lever_b = l;
    }
    Eigen::Vector3d rpy = eulerFromRotation(c.odometer.R_b_v.transpose()) * kRadToDeg;
    if (m.has("mounting_rpy_deg")) {
      m.vector3("mounting_rpy_deg", &rpy);
      c.odometer.R_b_v = rotationFromEuler(rpy * kDegToRad).transpose();
    }
    m.vector3("velocity_noise_m_per_s_sqrt_hz", &c.odometer.velocity_noise);
    m.number("scale_prior_std", &c.odometer_scale_prior_std);
    m.number("scale_random_walk_per_sqrt_s", &c.odometer_scale_random_walk);
    m.number("max_age_s", &c.odometer_max_age_s);
    m.finish();
  }
  {
    StrictMap m = root.sub("init");
    m.number("min_speed_m_per_s", &c.init_min_speed_m_per_s);
    m.number("min_static_s", &c.init_min_static_s);
    m.integer("min_moving_epochs", &c.init_min_moving_epochs);
    m.number("zero_velocity_gyro_std_rad_per_s", &c.zero_velocity_gyro_std);
    m.number("zero_velocity_accel_std_m_per_s2", &c.zero_velocity_accel_std);
    m.scaled("heading_std_deg", &c.init_heading_std_rad, kDegToRad);
    m.boolean("at_last_static", &c.init_at_last_static);
    m.number("max_backtrack_s", &c.init_max_backtrack_s);
    m.scaled("accel_bias_std_mgal", &c.init_accel_bias_std_m_per_s2, kMilliGal);
    m.finish();
  }
  {
    StrictMap m = root.sub("zupt");
    m.boolean("enabled", &c.zupt_enabled);
    m.number("velocity_std_m_per_s", &c.zupt_velocity_std);
    m.number("still_speed_m_per_s", &c.zupt_still_speed);
    m.boolean("zero_rotation", &c.zupt_zero_rotation);
    m.scaled("rotation_std_deg", &c.zupt_rotation_std, kDegToRad);
    m.finish();
  }
  {
    StrictMap m = root.sub("bias_bound");
    m.scaled("gyro_deg_per_hr", &c.bias_bound_gyro_rad_per_s, kDegPerHour);
    m.scaled("accel_mgal", &c.bias_bound_accel_m_per_s2, kMilliGal);
    m.finish();
  }
  {
    StrictMap m = root.sub("output");
    m.integer("decimation", &c.output_decimation);
    m.finish();
  }
  {
    StrictMap m = root.sub("imu_checks");
    m.scaled("gyro_range_deg_per_s", &c.imu_gyro_range, kDegToRad);
    m.scaled("accel_range_g", &c.imu_accel_range, kStandardGravity);
    m.number("min_gap_specific_force_m_per_s2", &c.imu_gap_min_specific_force);
    m.number("max_gap_s", &c.imu_max_gap_s);
    m.number("gap_accel_std_m_per_s2", &c.imu_gap_accel_std);
    m.scaled("gap_gyro_std_deg_per_s", &c.imu_gap_gyro_std, kDegToRad);
    m.finish();
  }
  {
    StrictMap m = root.sub("reinit");
    m.boolean("enabled", &c.reinit_enabled);
    m.integer("fixes", &c.reinit_fixes);
    m.number("chi2_factor", &c.reinit_chi2_factor);
    m.number("min_error_m", &c.reinit_min_error_m);
    m.finish();
  }
  {
    StrictMap m = root.sub("visual");
    VisualConfig& v = c.visual;
    m.integer("window_keyframes", &v.window_keyframes);
    m.number("pixel_std_px", &v.pixel_std);
    m.number("huber_delta", &v.huber_delta);
    m.number("chi2_threshold", &v.chi2_threshold);
    m.number("min_depth_m", &v.min_depth_m);
    m.number("max_depth_m", &v.max_depth_m);
    m.number("max_observation_error_px", &v.max_observation_error_px);
    m.number("max_landmark_mean_error_px", &v.max_landmark_mean_error_px);
    m.boolean("estimate_extrinsic", &v.estimate_extrinsic);
    m.boolean("estimate_td", &v.estimate_td);
    m.number("extrinsic_prior_position_std_m", &v.extrinsic_prior_position_std_m);
    m.scaled("extrinsic_prior_rotation_std_deg", &v.extrinsic_prior_rotation_std_rad, kDegToRad);
    m.number("td_prior_std_s", &v.td_prior_std_s);
    m.number("extrinsic_max_jump_m", &v.extrinsic_max_jump_m);
    m.scaled("extrinsic_max_jump_deg", &v.extrinsic_max_jump_rad, kDegToRad);
    m.number("vins_gnss_s", &v.vins_gnss_s);
    m.finish();
  }
  root.finish();
  c.validate(source);
  return c;
}

}  // namespace

void GinsConfig::validate(const std::string& source) const {
  visual.validate(source);
  auto positive = [&](double v, const char* key) {
    if (!(v > 0.0) || !std::isfinite(v)) throw InputError(source, 0, key, "must be > 0");
  };
  positive(imu_noise.gyro_arw, "imu_noise.arw_deg_per_sqrt_hr");
  positive(imu_noise.accel_vrw, "imu_noise.vrw_m_per_s_per_sqrt_hr");
  positive(imu_noise.gyro_bias_std, "imu_noise.gyro_bias_std_deg_per_hr");
  positive(imu_noise.accel_bias_std, "imu_noise.accel_bias_std_mgal");
  positive(imu_noise.bias_corr_time, "imu_noise.corr_time_hr");
  if (!(imu_noise.gyro_scale_std >= 0.0) || !(imu_noise.gyro_misalignment_std >= 0.0))
    throw InputError(source, 0, "imu_noise.gyro_scale_ppm", "scale factor and misalignment σ must be >= 0");
  positive(imu_rate_hz, "imu_rate_hz");
  if (window_size < 2) throw InputError(source, 0, "window.size", "must be >= 2");
  if (first_pass_iterations < 1) throw InputError(source, 0, "window.first_pass_iterations", "must be >= 1");
  if (second_pass_iterations < 0) throw InputError(source, 0, "window.second_pass_iterations", "must be >= 0");
  positive(reintegration_sigmas, "window.reintegration_sigmas");
  positive(chi2_threshold, "chi2.threshold");
  positive(huber_delta, "chi2.huber_delta");
  positive(gnss_max_std_m, "gnss.max_std_m");
  if (!(gnss_snap_s >= 0.0 && gnss_snap_s < 0.5)) throw InputError(source, 0, "gnss.snap_s", "must be in [0, 0.5)");
  if (!(node_latency_s >= 0.0 && node_latency_s < 1.0))
    throw InputError(source, 0, "gnss.node_latency_s", "must be in [0, 1)");
  positive(gnss_min_std_m, "gnss.min_std_m");
  if (!(gnss_min_std_m < gnss_max_std_m))
    throw InputError(source, 0, "gnss.min_std_m", "must be below gnss.max_std_m");
  positive(gnss_outlier_chi2, "gnss.outlier_chi2");
  positive(gnss_outlier_prediction_std_m, "gnss.outlier_prediction_std_m");
  positive(gnss_outlier_max_accel_m_per_s2, "gnss.outlier_max_accel_m_per_s2");
  for (int i = 0; i < 3; ++i) positive(odometer.velocity_noise[i], "odometer.velocity_noise_m_per_s_sqrt_hz");
  positive(odometer_scale_prior_std, "odometer.scale_prior_std");
  positive(odometer_scale_random_walk, "odometer.scale_random_walk_per_sqrt_s");
  positive(odometer_max_age_s, "odometer.max_age_s");
  positive(init_min_speed_m_per_s, "init.min_speed_m_per_s");
  if (!(init_min_static_s >= 0.0)) throw InputError(source, 0, "init.min_static_s", "must be >= 0");
  if (init_min_moving_epochs < 1) throw InputError(source, 0, "init.min_moving_epochs", "must be >= 1");
  positive(zero_velocity_gyro_std, "init.zero_velocity_gyro_std_rad_per_s");
  positive(zero_velocity_accel_std, "init.zero_velocity_accel_std_m_per_s2");
  positive(init_heading_std_rad, "init.heading_std_deg");
  positive(init_max_backtrack_s, "init.max_backtrack_s");
  positive(init_accel_bias_std_m_per_s2, "init.accel_bias_std_mgal");
  positive(zupt_velocity_std, "zupt.velocity_std_m_per_s");
  positive(zupt_still_speed, "zupt.still_speed_m_per_s");
  positive(zupt_rotation_std, "zupt.rotation_std_deg");
  positive(bias_bound_gyro_rad_per_s, "bias_bound.gyro_deg_per_hr");
  positive(bias_bound_accel_m_per_s2, "bias_bound.accel_mgal");
  if (output_decimation < 1) throw InputError(source, 0, "output.decimation", "must be >= 1");
  positive(imu_gyro_range, "imu_checks.gyro_range_deg_per_s");
  positive(imu_accel_range, "imu_checks.accel_range_g");
  if (!(imu_gap_min_specific_force >= 0.0 && imu_gap_min_specific_force < 9.0))
    throw InputError(source, 0, "imu_checks.min_gap_specific_force_m_per_s2", "must be in [0, 9) (below g)");
  if (!(imu_max_gap_s > 1.5 / imu_rate_hz) || !std::isfinite(imu_max_gap_s))
    throw InputError(source, 0, "imu_checks.max_gap_s", "must be finite and longer than 1.5 IMU intervals");
  positive(imu_gap_accel_std, "imu_checks.gap_accel_std_m_per_s2");
  positive(imu_gap_gyro_std, "imu_checks.gap_gyro_std_deg_per_s");
  if (reinit_fixes < 1) throw InputError(source, 0, "reinit.fixes", "must be >= 1");
  positive(reinit_chi2_factor, "reinit.chi2_factor");
  if (!(reinit_min_error_m >= 0.0) || !std::isfinite(reinit_min_error_m))
    throw InputError(source, 0, "reinit.min_error_m", "must be >= 0");
}

GinsConfig parseGinsConfig(const std::string& yaml_text, const std::string& source, const GinsConfig& base) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(source, e.mark.is_null() ? 0 : e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  return parseRoot(root, source, base, "");
}

GinsConfig ginsConfigFromYaml(const YAML::Node& node, const std::string& source, const GinsConfig& base,
                              const std::string& key_prefix) {
  if (!node || node.IsNull()) return base;
  return parseRoot(node, source, base, key_prefix);
}

GinsConfig loadGinsConfig(const std::string& path, const GinsConfig& base) {
  // An ifstream opens a directory without error and reads nothing, which would silently give the defaults.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, 0, "", "is a directory, not an estimator configuration file");
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open the configuration file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseGinsConfig(ss.str(), path, base);
}

std::string ginsConfigToYaml(const GinsConfig& c) {
  std::ostringstream o;
  o.precision(17);
  auto v3 = [&](const Eigen::Vector3d& v) {
    std::ostringstream s;
    s.precision(17);
    s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
    return s.str();
  };
  const ImuNoiseModel& n = c.imu_noise;
  o << "# gvins estimator configuration (GNSS/INS), as used\n";
  o << "imu_noise:\n";
  o << "  arw_deg_per_sqrt_hr: " << n.gyro_arw / kDegPerSqrtHour << "\n";
  o << "  vrw_m_per_s_per_sqrt_hr: " << n.accel_vrw / kMPerSPerSqrtHour << "\n";
  o << "  gyro_bias_std_deg_per_hr: " << n.gyro_bias_std / kDegPerHour << "\n";
  o << "  accel_bias_std_mgal: " << n.accel_bias_std / kMilliGal << "\n";
  o << "  corr_time_hr: " << n.bias_corr_time / kHour << "\n";
  o << "  gyro_scale_ppm: " << n.gyro_scale_std / kPpm << "\n";
  o << "  gyro_misalignment_deg: " << n.gyro_misalignment_std * kRadToDeg << "\n";
  if (c.origin)
    o << "origin: {lat_deg: " << c.origin->lat * kRadToDeg << ", lon_deg: " << c.origin->lon * kRadToDeg
      << ", h_m: " << c.origin->h << "}\n";
  o << "imu_rate_hz: " << c.imu_rate_hz << "\n";
  o << "earth_rotation: " << (c.earth_rotation ? "true" : "false") << "\n";
  o << "window:\n  size: " << c.window_size << "\n  first_pass_iterations: " << c.first_pass_iterations
    << "\n  second_pass_iterations: " << c.second_pass_iterations
    << "\n  reintegration_sigmas: " << c.reintegration_sigmas << "\n";
  o << "chi2:\n  enabled: " << (c.chi2_enabled ? "true" : "false") << "\n  threshold: " << c.chi2_threshold
    << "\n  huber_delta: " << c.huber_delta << "\n";
  o << "gnss:\n  enabled: " << (c.gnss_enabled ? "true" : "false") << "\n  lever_arm_m: " << v3(c.gnss_lever_b) << "\n  max_std_m: " << c.gnss_max_std_m
    << "\n  snap_s: " << c.gnss_snap_s << "\n  node_latency_s: " << c.node_latency_s
    << "\n  min_std_m: " << c.gnss_min_std_m
    << "\n  outlier_rejection: " << (c.gnss_outlier_rejection ? "true" : "false")
    << "\n  outlier_chi2: " << c.gnss_outlier_chi2
    << "\n  outlier_prediction_std_m: " << c.gnss_outlier_prediction_std_m
    << "\n  outlier_max_accel_m_per_s2: " << c.gnss_outlier_max_accel_m_per_s2 << "\n";
  o << "odometer:\n  enabled: " << (c.odometer_enabled ? "true" : "false")
    << "\n  lever_arm_m: " << v3(c.odometer.lever_b)
    << (c.odometer.nhc_lever_b ? "\n  nhc_lever_arm_m: " + v3(*c.odometer.nhc_lever_b) : std::string())
    << "\n  mounting_rpy_deg: " << v3(eulerFromRotation(c.odometer.R_b_v.transpose()) * kRadToDeg)
    << "\n  velocity_noise_m_per_s_sqrt_hz: " << v3(c.odometer.velocity_noise)
    << "\n  scale_prior_std: " << c.odometer_scale_prior_std
    << "\n  scale_random_walk_per_sqrt_s: " << c.odometer_scale_random_walk << "\n  max_age_s: " << c.odometer_max_age_s << "\n";
  o << "init:\n  min_speed_m_per_s: " << c.init_min_speed_m_per_s << "\n  min_static_s: " << c.init_min_static_s
    << "\n  min_moving_epochs: " << c.init_min_moving_epochs
    << "\n  zero_velocity_gyro_std_rad_per_s: " << c.zero_velocity_gyro_std
    << "\n  zero_velocity_accel_std_m_per_s2: " << c.zero_velocity_accel_std
    << "\n  heading_std_deg: " << c.init_heading_std_rad / kDegToRad
    << "\n  at_last_static: " << (c.init_at_last_static ? "true" : "false")
    << "\n  max_backtrack_s: " << c.init_max_backtrack_s
    << "\n  accel_bias_std_mgal: " << c.init_accel_bias_std_m_per_s2 / kMilliGal << "\n";
  o << "zupt:\n  enabled: " << (c.zupt_enabled ? "true" : "false")
    << "\n  velocity_std_m_per_s: " << c.zupt_velocity_std
    << "\n  still_speed_m_per_s: " << c.zupt_still_speed
    << "\n  zero_rotation: " << (c.zupt_zero_rotation ? "true" : "false")
    << "\n  rotation_std_deg: " << c.zupt_rotation_std * kRadToDeg << "\n";
  o << "bias_bound:\n  gyro_deg_per_hr: " << c.bias_bound_gyro_rad_per_s / kDegPerHour
    << "\n  accel_mgal: " << c.bias_bound_accel_m_per_s2 / kMilliGal << "\n";
  o << "output:\n  decimation: " << c.output_decimation << "\n";
  o << "imu_checks:\n  gyro_range_deg_per_s: " << c.imu_gyro_range * kRadToDeg
    << "\n  accel_range_g: " << c.imu_accel_range / kStandardGravity
    << "\n  min_gap_specific_force_m_per_s2: " << c.imu_gap_min_specific_force
    << "\n  max_gap_s: " << c.imu_max_gap_s << "\n  gap_accel_std_m_per_s2: " << c.imu_gap_accel_std
    << "\n  gap_gyro_std_deg_per_s: " << c.imu_gap_gyro_std * kRadToDeg << "\n";
  o << "reinit:\n  enabled: " << (c.reinit_enabled ? "true" : "false") << "\n  fixes: " << c.reinit_fixes
    << "\n  chi2_factor: " << c.reinit_chi2_factor << "\n  min_error_m: " << c.reinit_min_error_m << "\n";
  const VisualConfig& v = c.visual;
  auto flag = [](bool b) { return b ? "true" : "false"; };
  o << "visual:\n  window_keyframes: " << v.window_keyframes << "\n  pixel_std_px: " << v.pixel_std
    << "\n  huber_delta: " << v.huber_delta << "\n  chi2_threshold: " << v.chi2_threshold
    << "\n  min_depth_m: " << v.min_depth_m << "\n  max_depth_m: " << v.max_depth_m
    << "\n  max_observation_error_px: " << v.max_observation_error_px
    << "\n  max_landmark_mean_error_px: " << v.max_landmark_mean_error_px
    << "\n  estimate_extrinsic: " << flag(v.estimate_extrinsic) << "\n  estimate_td: " << flag(v.estimate_td)
    << "\n  extrinsic_prior_position_std_m: " << v.extrinsic_prior_position_std_m
    << "\n  extrinsic_prior_rotation_std_deg: " << v.extrinsic_prior_rotation_std_rad / kDegToRad
    << "\n  td_prior_std_s: " << v.td_prior_std_s << "\n  extrinsic_max_jump_m: " << v.extrinsic_max_jump_m
    << "\n  extrinsic_max_jump_deg: " << v.extrinsic_max_jump_rad / kDegToRad << "\n  vins_gnss_s: " << v.vins_gnss_s << "\n";
  return o.str();
}

}  // namespace gvins
