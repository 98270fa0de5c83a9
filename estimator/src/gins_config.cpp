#include "gvins/estimator/gins_config.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gvins/common/error.h"
#include "gvins/common/io/yaml_strict.h"
#include "gvins/common/rotation.h"
#include "gvins/common/units.h"

namespace gvins {

namespace {

using config_fields::atLeast;
using config_fields::inRange;
using config_fields::positive;
using config_fields::Table;

/// The odometer mounting as the YAML gives it, roll, pitch, yaw of R_v_b (rad), over the stored R_b_v.
config_fields::Vector3View mountingAngles(Eigen::Matrix3d* R_b_v) {
  return {[R_b_v] { return Eigen::Vector3d(eulerFromRotation(R_b_v->transpose())); },
          [R_b_v](const Eigen::Vector3d& rpy) { *R_b_v = rotationFromEuler(rpy).transpose(); }};
}

/// Every key but the visual section's, in the order config.yaml lists them. Cross-field conditions are in
/// GinsConfig::validate.
Table ownFields(GinsConfig& c) {
  ImuNoiseModel& n = c.imu_noise;
  OdometerParams& o = c.odometer;
  return {
      {"imu_noise.arw_deg_per_sqrt_hr", &n.gyro_arw, kDegPerSqrtHour, positive()},
      {"imu_noise.vrw_m_per_s_per_sqrt_hr", &n.accel_vrw, kMPerSPerSqrtHour, positive()},
      {"imu_noise.gyro_bias_std_deg_per_hr", &n.gyro_bias_std, kDegPerHour, positive()},
      {"imu_noise.accel_bias_std_mgal", &n.accel_bias_std, kMilliGal, positive()},
      {"imu_noise.corr_time_hr", &n.bias_corr_time, kHour, positive()},
      {"imu_noise.gyro_scale_ppm", &n.gyro_scale_std, kPpm},
      {"imu_noise.gyro_misalignment_deg", &n.gyro_misalignment_std, kDegToRad},
      {"imu_noise.estimate_gyro_errors", &c.estimate_gyro_errors},
      {"imu_rate_hz", &c.imu_rate_hz, 1.0, positive()},
      {"earth_rotation", &c.earth_rotation},
      {"window.size", &c.window_size, 1.0, atLeast(2)},
      {"window.first_pass_iterations", &c.first_pass_iterations, 1.0, atLeast(1)},
      {"window.second_pass_iterations", &c.second_pass_iterations, 1.0, atLeast(0)},
      {"window.reintegration_sigmas", &c.reintegration_sigmas, 1.0, positive()},
      {"window.first_estimate_jacobians", &c.first_estimate_jacobians},
      {"chi2.enabled", &c.chi2_enabled},
      {"chi2.threshold", &c.chi2_threshold, 1.0, positive()},
      {"chi2.huber_delta", &c.huber_delta, 1.0, positive()},
      {"gnss.enabled", &c.gnss_enabled},
      {"gnss.lever_arm_m", &c.gnss_lever_b},
      {"gnss.max_std_m", &c.gnss_max_std_m, 1.0, positive()},
      {"gnss.snap_s", &c.gnss_snap_s, 1.0, inRange(0.0, 0.5)},
      {"gnss.node_latency_s", &c.node_latency_s, 1.0, inRange(0.0, 1.0)},
      {"gnss.node_min_spacing_s", &c.node_min_spacing_s, 1.0, inRange(0.0, 0.5)},
      {"gnss.min_std_m", &c.gnss_min_std_m, 1.0, positive()},
      {"gnss.correlated_variance_fraction", &c.gnss_correlated_variance_fraction, 1.0, inRange(0.0, 1.0)},
      {"gnss.outlier_rejection", &c.gnss_outlier_rejection},
      {"gnss.outlier_chi2", &c.gnss_outlier_chi2, 1.0, positive()},
      {"gnss.outlier_prediction_std_m", &c.gnss_outlier_prediction_std_m, 1.0, positive()},
      {"gnss.outlier_max_accel_m_per_s2", &c.gnss_outlier_max_accel_m_per_s2, 1.0, positive()},
      {"odometer.enabled", &c.odometer_enabled},
      {"odometer.lever_arm_m", &o.lever_b},
      {"odometer.nhc_lever_arm_m", &o.nhc_lever_b},
      {"odometer.mounting_rpy_deg", mountingAngles(&o.R_b_v), kDegToRad},
      {"odometer.velocity_noise_m_per_s_sqrt_hz", &o.velocity_noise, 1.0, positive()},
      {"odometer.scale_prior_std", &c.odometer_scale_prior_std, 1.0, positive()},
      {"odometer.scale_random_walk_per_sqrt_s", &c.odometer_scale_random_walk, 1.0, positive()},
      {"odometer.max_age_s", &c.odometer_max_age_s, 1.0, positive()},
      {"odometer.max_speed_m_per_s", &c.odometer_max_speed, 1.0, positive()},
      {"init.min_speed_m_per_s", &c.init_min_speed_m_per_s, 1.0, positive()},
      {"init.min_static_s", &c.init_min_static_s, 1.0, atLeast(0.0)},
      {"init.min_moving_epochs", &c.init_min_moving_epochs, 1.0, atLeast(1)},
      {"init.zero_velocity_gyro_std_rad_per_s", &c.zero_velocity_gyro_std, 1.0, positive()},
      {"init.zero_velocity_accel_std_m_per_s2", &c.zero_velocity_accel_std, 1.0, positive()},
      {"init.heading_std_deg", &c.init_heading_std_rad, kDegToRad, positive()},
      {"init.at_last_static", &c.init_at_last_static},
      {"init.max_backtrack_s", &c.init_max_backtrack_s, 1.0, positive()},
      {"init.accel_bias_std_mgal", &c.init_accel_bias_std_m_per_s2, kMilliGal, positive()},
      {"zupt.enabled", &c.zupt_enabled},
      {"zupt.velocity_std_m_per_s", &c.zupt_velocity_std, 1.0, positive()},
      {"zupt.still_speed_m_per_s", &c.zupt_still_speed, 1.0, positive()},
      {"zupt.still_pixels", &c.zupt_still_pixels, 1.0, positive()},
      {"zupt.still_quantile", &c.zupt_still_quantile, 1.0, inRange(0.5, 1.0, "at least the median; below 1, so that one moving feature cannot veto every stop")},
      {"zupt.zero_rotation", &c.zupt_zero_rotation},
      {"zupt.rotation_std_deg", &c.zupt_rotation_std, kDegToRad, positive()},
      {"bias_bound.gyro_deg_per_hr", &c.bias_bound_gyro_rad_per_s, kDegPerHour, positive()},
      {"bias_bound.accel_mgal", &c.bias_bound_accel_m_per_s2, kMilliGal, positive()},
      {"output.decimation", &c.output_decimation, 1.0, atLeast(1)},
      {"imu_checks.gyro_range_deg_per_s", &c.imu_gyro_range, kDegToRad, positive()},
      {"imu_checks.accel_range_g", &c.imu_accel_range, kStandardGravity, positive()},
      {"imu_checks.min_gap_specific_force_m_per_s2", &c.imu_gap_min_specific_force, 1.0, inRange(0.0, 9.0, "below g")},
      {"imu_checks.max_gap_s", &c.imu_max_gap_s},
      {"imu_checks.gap_accel_std_m_per_s2", &c.imu_gap_accel_std, 1.0, positive()},
      {"imu_checks.gap_gyro_std_deg_per_s", &c.imu_gap_gyro_std, kDegToRad, positive()},
      {"reinit.enabled", &c.reinit_enabled},
      {"reinit.fixes", &c.reinit_fixes, 1.0, atLeast(1)},
      {"reinit.chi2_factor", &c.reinit_chi2_factor, 1.0, positive()},
      {"reinit.min_error_m", &c.reinit_min_error_m, 1.0, atLeast(0.0)},
  };
}

/// `origin: {lat_deg, lon_deg, h_m}`, by hand: it is optional as a whole but needs all three keys, and replaces the
/// base's origin (the dataset's) entirely.
void loadOrigin(const YAML::Node& root, const std::string& source, const std::string& path, GinsConfig* c) {
  if (!root.IsMap()) return;
  const YAML::Node node = root["origin"];
  if (!node.IsDefined()) return;
  const double nan = std::nan("");
  Geodetic g{nan, nan, nan};
  const std::string origin_path = yaml_strict::keyPath(path, "origin");
  config_fields::loadFields(config_fields::geodeticFields(g), node, source, origin_path);
  if (!std::isfinite(g.lat) || !std::isfinite(g.lon) || !std::isfinite(g.h))
    throw InputError(source, 0, origin_path, "needs lat_deg, lon_deg and h_m");
  c->origin = g;
}

GinsConfig parseRoot(const YAML::Node& root, const std::string& source, const GinsConfig& base,
                     const std::string& path) {
  GinsConfig c = base;
  config_fields::loadFields(ginsConfigFields(c), root, source, path, {"origin"});
  loadOrigin(root, source, path, &c);
  c.validate(source);
  return c;
}

}  // namespace

config_fields::Table ginsConfigFields(GinsConfig& c) {
  Table t = ownFields(c);
  Table visual = config_fields::withPrefix("visual", visualConfigFields(c.visual));
  t.insert(t.end(), visual.begin(), visual.end());
  return t;
}

void GinsConfig::validate(const std::string& source) const {
  visual.validate(source);
  GinsConfig copy = *this;  // the table points into a mutable configuration; validation only reads
  config_fields::validateFields(ownFields(copy), source);
  if (!(imu_noise.gyro_scale_std >= 0.0) || !(imu_noise.gyro_misalignment_std >= 0.0))
    throw InputError(source, 0, "imu_noise.gyro_scale_ppm", "scale factor and misalignment σ must be >= 0");
  if (estimate_gyro_errors && !(imu_noise.gyro_scale_std > 0.0 && imu_noise.gyro_misalignment_std > 0.0))
    throw InputError(source, 0, "imu_noise.estimate_gyro_errors",
                     "needs the prior σ of both: imu_noise.gyro_scale_ppm and imu_noise.gyro_misalignment_deg > 0");
  if (!(gnss_min_std_m < gnss_max_std_m))
    throw InputError(source, 0, "gnss.min_std_m", "must be below gnss.max_std_m");
  if (!(imu_max_gap_s > 1.5 / imu_rate_hz) || !std::isfinite(imu_max_gap_s))
    throw InputError(source, 0, "imu_checks.max_gap_s", "must be finite and longer than 1.5 IMU intervals");
}

GinsConfig ginsConfigFromSensors(const SensorsConfig& sensors) {
  GinsConfig c;
  c.imu_rate_hz = sensors.imu.rate_hz;
  c.imu_noise = sensors.imu.noise;
  c.gnss_enabled = sensors.gnss.has_value();
  if (sensors.gnss) {
    c.gnss_lever_b = sensors.gnss->lever_arm_b;
    c.gnss_correlated_variance_fraction = sensors.gnss->correlated_variance_fraction;
  }
  c.odometer_enabled = sensors.odometer.has_value();
  if (sensors.odometer) {
    c.odometer.lever_b = sensors.odometer->lever_arm_b;
    c.odometer.R_b_v = rotationFromEuler(sensors.odometer->rpy_v_b).transpose();
    if (sensors.odometer->nhc_lever_arm_b) c.odometer.nhc_lever_b = *sensors.odometer->nhc_lever_arm_b;
  }
  // The dataset's w frame (its truth trajectories) becomes ours, unless an estimator YAML sets another one.
  c.origin = sensors.origin;
  return c;
}

GinsConfig parseGinsConfig(const std::string& yaml_text, const std::string& source, const GinsConfig& base) {
  YAML::Node root = yaml_strict::parse(yaml_text, source);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  return parseRoot(root, source, base, "");
}

GinsConfig ginsConfigFromYaml(const YAML::Node& node, const std::string& source, const GinsConfig& base,
                              const std::string& section) {
  if (!node || node.IsNull()) return base;
  return parseRoot(node, source, base, section);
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

YAML::Node toYaml(const GinsConfig& config) {
  GinsConfig c = config;  // the tables point into a mutable configuration; writing only reads
  YAML::Node root(YAML::NodeType::Map);
  if (c.origin) {
    YAML::Node origin(YAML::NodeType::Map);
    config_fields::writeFields(config_fields::geodeticFields(*c.origin), &origin);
    origin.SetStyle(YAML::EmitterStyle::Flow);
    root["origin"] = origin;
  }
  config_fields::writeFields(ginsConfigFields(c), &root);
  return root;
}

std::string ginsConfigToYaml(const GinsConfig& config) {
  return "# gvins estimator configuration (GNSS/INS), as used\n" + YAML::Dump(toYaml(config)) + "\n";
}

}  // namespace gvins
