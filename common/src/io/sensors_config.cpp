#include "gvins/common/io/sensors_config.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "gvins/common/error.h"
#include "gvins/common/io/yaml_strict.h"
#include "gvins/common/units.h"
#include "text_table.h"

namespace gvins {

namespace {

/// One YAML map being read: every accessor records its key; finish() rejects the keys nobody asked for.
class YamlMap {
 public:
  /// `lines` collects the line of every key read (key path -> 1-based line), for range errors found later.
  YamlMap(const YAML::Node& node, std::string path, const std::string& source, std::map<std::string, int>* lines)
      : node_(node), path_(std::move(path)), source_(source), lines_(lines) {
    if (!node_.IsMap()) fail(node_, "", "must be a map");
  }

  double number(const char* key) { return toNumber(required(key), key); }
  int integer(const char* key) {
    const YAML::Node n = required(key);
    return yaml_strict::as<int>(n, source_, keyPath(key), "an integer");
  }
  /// True if an optional key is present (it then counts as known for finish()).
  bool has(const char* key) {
    used_.insert(key);
    return static_cast<bool>(node_[key]);
  }
  /// A list of numbers with a length in [min_size, max_size].
  std::vector<double> list(const char* key, std::size_t min_size, std::size_t max_size) {
    const YAML::Node n = required(key);
    if (!n.IsSequence() || n.size() < min_size || n.size() > max_size) {
      fail(n, key, min_size == max_size ? "must be a list of " + std::to_string(min_size) + " numbers"
                                        : "must be a list of " + std::to_string(min_size) + " to " +
                                              std::to_string(max_size) + " numbers");
    }
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i) v.push_back(toNumber(n[i], key));
    return v;
  }
  Eigen::Vector3d vec3(const char* key) {
    const std::vector<double> v = list(key, 3, 3);
    return {v[0], v[1], v[2]};
  }
  YamlMap section(const char* key) { return YamlMap(required(key), keyPath(key), source_, lines_); }

  /// Rejects unknown, duplicate and non-scalar keys.
  void finish() const { yaml_strict::checkKeys(node_, source_, path_, used_); }

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& message) const {
    const int line = n.Mark().is_null() ? 0 : n.Mark().line + 1;
    throw InputError(source_, line, keyPath(key), message);
  }
  std::string keyPath(const std::string& key) const {
    if (key.empty()) return path_;
    return path_.empty() ? key : path_ + "." + key;
  }

 private:
  YAML::Node required(const char* key) {
    used_.insert(key);
    const YAML::Node n = node_[key];
    if (!n) yaml_strict::failMissing(node_, source_, path_, key, used_);
    if (!n.Mark().is_null()) (*lines_)[keyPath(key)] = n.Mark().line + 1;
    return n;
  }
  double toNumber(const YAML::Node& n, const char* key) const {
    return yaml_strict::as<double>(n, source_, keyPath(key), "a number");
  }

  YAML::Node node_;
  std::string path_;
  std::string source_;
  std::set<std::string> used_;
  std::map<std::string, int>* lines_;
};

/// Throws range errors with the line of the offending key when the values came from a file.
class Checker {
 public:
  Checker(const std::string& source, const std::map<std::string, int>* lines) : source_(source), lines_(lines) {}
  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    int line = 0;
    if (lines_ != nullptr) {
      const auto it = lines_->find(key);
      if (it != lines_->end()) line = it->second;
    }
    throw InputError(source_, line, key, message);
  }
  /// `to_key_unit` converts the SI value back to the unit the key names, for the message.
  void positive(double v, const char* key, double to_key_unit = 1.0) const {
    if (!(v > 0.0) || !std::isfinite(v)) fail(key, "must be > 0, got " + std::to_string(v * to_key_unit));
  }
  void nonNegative(double v, const char* key, double to_key_unit = 1.0) const {
    if (!(v >= 0.0) || !std::isfinite(v)) fail(key, "must be >= 0, got " + std::to_string(v * to_key_unit));
  }
  void finiteVec(const Eigen::Vector3d& v, double max_abs, const char* key) const {
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(v[i]) || std::abs(v[i]) > max_abs) {
        fail(key, "each component must be finite and within ±" + std::to_string(max_abs));
      }
    }
  }

 private:
  const std::string& source_;
  const std::map<std::string, int>* lines_;
};

void validateConfig(const SensorsConfig& c, const Checker& check);

SensorsConfig parseRoot(const YAML::Node& root_node, const std::string& source) {
  if (!root_node || root_node.IsNull()) throw InputError(source, 0, "", "empty file");
  std::map<std::string, int> lines;
  YamlMap root(root_node, "", source, &lines);
  SensorsConfig c;
  {
    YamlMap imu = root.section("imu");
    c.imu.rate_hz = imu.number("rate_hz");
    YamlMap noise = imu.section("noise");
    c.imu.noise.gyro_arw = noise.number("arw_deg_per_sqrt_hr") * kDegPerSqrtHour;
    c.imu.noise.accel_vrw = noise.number("vrw_m_per_s_per_sqrt_hr") * kMPerSPerSqrtHour;
    c.imu.noise.gyro_bias_std = noise.number("gyro_bias_std_deg_per_hr") * kDegPerHour;
    c.imu.noise.accel_bias_std = noise.number("accel_bias_std_mgal") * kMilliGal;
    c.imu.noise.bias_corr_time = noise.number("corr_time_hr") * kHour;
    // Optional (0 when absent): the gyro errors the estimator's states do not model.
    if (noise.has("gyro_scale_ppm")) c.imu.noise.gyro_scale_std = noise.number("gyro_scale_ppm") * kPpm;
    if (noise.has("gyro_misalignment_deg"))
      c.imu.noise.gyro_misalignment_std = noise.number("gyro_misalignment_deg") * kDegToRad;
    noise.finish();
    imu.finish();
  }
  if (root.has("gps_week")) c.gps_week = root.integer("gps_week");
  if (root.has("origin")) {
    YamlMap o = root.section("origin");
    c.origin = Geodetic{o.number("lat_deg") * kDegToRad, o.number("lon_deg") * kDegToRad, o.number("h_m")};
    o.finish();
  }
  if (root.has("camera")) {
    YamlMap cam = root.section("camera");
    CameraConfig k;
    CameraIntrinsics& in = k.intrinsics;
    in.width = cam.integer("width");
    in.height = cam.integer("height");
    in.fx = cam.number("fx");
    in.fy = cam.number("fy");
    in.cx = cam.number("cx");
    in.cy = cam.number("cy");
    const std::vector<double> d = cam.list("distortion", 4, 5);
    in.k1 = d[0];
    in.k2 = d[1];
    in.p1 = d[2];
    in.p2 = d[3];
    in.k3 = d.size() == 5 ? d[4] : 0.0;
    const std::vector<double> q = cam.list("q_b_c", 4, 4);
    const Eigen::Quaterniond q_raw(q[3], q[0], q[1], q[2]);
    // Hand-written quaternions carry few digits: accept them close to unit and normalize once here.
    if (std::abs(q_raw.norm() - 1.0) > 1e-3) {
      Checker(source, &lines).fail("camera.q_b_c", "must be a unit quaternion (x, y, z, w), norm is " +
                                                       std::to_string(q_raw.norm()));
    }
    k.q_b_c = q_raw.normalized();
    k.t_b_c = cam.vec3("t_b_c");
    k.td = cam.number("td");
    cam.finish();
    c.camera = k;
  }
  if (root.has("gnss")) {
    YamlMap g = root.section("gnss");
    c.gnss = GnssConfig{g.vec3("lever_arm")};
    g.finish();
  }
  if (root.has("odometer")) {
    YamlMap o = root.section("odometer");
    OdometerConfig oc;
    oc.lever_arm_b = o.vec3("lever_arm");
    oc.rpy_v_b = o.vec3("mounting_angles_deg") * kDegToRad;
    if (o.has("nhc_lever_arm")) oc.nhc_lever_arm_b = o.vec3("nhc_lever_arm");
    o.finish();
    c.odometer = oc;
  }
  root.finish();
  validateConfig(c, Checker(source, &lines));
  return c;
}

void validateConfig(const SensorsConfig& c, const Checker& check) {
  const ImuConfig& imu = c.imu;
  const std::optional<int>& gps_week = c.gps_week;
  const std::optional<CameraConfig>& camera = c.camera;
  const std::optional<GnssConfig>& gnss = c.gnss;
  const std::optional<OdometerConfig>& odometer = c.odometer;
  if (!(imu.rate_hz > 0.0) || imu.rate_hz > 1e5 || !std::isfinite(imu.rate_hz)) {
    check.fail("imu.rate_hz", "must be in (0, 100000] Hz, got " + std::to_string(imu.rate_hz));
  }
  check.positive(imu.noise.gyro_arw, "imu.noise.arw_deg_per_sqrt_hr", 1.0 / kDegPerSqrtHour);
  check.positive(imu.noise.accel_vrw, "imu.noise.vrw_m_per_s_per_sqrt_hr", 1.0 / kMPerSPerSqrtHour);
  check.nonNegative(imu.noise.gyro_bias_std, "imu.noise.gyro_bias_std_deg_per_hr", 1.0 / kDegPerHour);
  check.nonNegative(imu.noise.accel_bias_std, "imu.noise.accel_bias_std_mgal", 1.0 / kMilliGal);
  check.positive(imu.noise.bias_corr_time, "imu.noise.corr_time_hr", 1.0 / kHour);
  check.nonNegative(imu.noise.gyro_scale_std, "imu.noise.gyro_scale_ppm", 1.0 / kPpm);
  check.nonNegative(imu.noise.gyro_misalignment_std, "imu.noise.gyro_misalignment_deg", kRadToDeg);
  if (gps_week && (*gps_week < 0 || *gps_week > io_detail::kMaxGpsWeek)) {
    check.fail("gps_week", "must be in [0, 10000], got " + std::to_string(*gps_week));
  }
  if (camera) {
    const CameraIntrinsics& k = camera->intrinsics;
    if (k.width <= 0) check.fail("camera.width", "must be > 0, got " + std::to_string(k.width));
    if (k.height <= 0) check.fail("camera.height", "must be > 0, got " + std::to_string(k.height));
    check.positive(k.fx, "camera.fx");
    check.positive(k.fy, "camera.fy");
    if (!(k.cx >= 0.0 && k.cx <= k.width)) {
      check.fail("camera.cx", "must be within [0, width], got " + std::to_string(k.cx));
    }
    if (!(k.cy >= 0.0 && k.cy <= k.height)) {
      check.fail("camera.cy", "must be within [0, height], got " + std::to_string(k.cy));
    }
    for (double d : {k.k1, k.k2, k.p1, k.p2, k.k3}) {
      if (!std::isfinite(d)) check.fail("camera.distortion", "must be finite");
    }
    const Eigen::Quaterniond& q_b_c = camera->q_b_c;
    if (!q_b_c.coeffs().allFinite() || std::abs(q_b_c.norm() - 1.0) > 1e-6) {
      check.fail("camera.q_b_c", "must be a unit quaternion");
    }
    check.finiteVec(camera->t_b_c, 100.0, "camera.t_b_c");
    if (!std::isfinite(camera->td) || std::abs(camera->td) > 1.0) {
      check.fail("camera.td", "must be within [-1, 1] s, got " + std::to_string(camera->td));
    }
  }
  if (gnss) check.finiteVec(gnss->lever_arm_b, 100.0, "gnss.lever_arm");
  if (c.origin) {
    const Geodetic& o = *c.origin;
    if (!(std::abs(o.lat) <= kPi / 2)) check.fail("origin.lat_deg", "must be within [-90, 90]");
    if (!(std::abs(o.lon) <= kPi)) check.fail("origin.lon_deg", "must be within [-180, 180]");
    if (!(std::abs(o.h) <= 1e5)) check.fail("origin.h_m", "must be within ±100 km");
  }
  if (odometer) {
    check.finiteVec(odometer->lever_arm_b, 100.0, "odometer.lever_arm");
    if (odometer->nhc_lever_arm_b) check.finiteVec(*odometer->nhc_lever_arm_b, 100.0, "odometer.nhc_lever_arm");
    if (!odometer->rpy_v_b.allFinite() || odometer->rpy_v_b.cwiseAbs().maxCoeff() > kPi) {
      check.fail("odometer.mounting_angles_deg", "each angle must be finite and within ±180 deg");
    }
  }
}

}  // namespace

void SensorsConfig::validate(const std::string& source) const { validateConfig(*this, Checker(source, nullptr)); }

SensorsConfig parseSensorsConfig(const std::string& yaml_text, const std::string& source) {
  return parseRoot(yaml_strict::parse(yaml_text, source), source);
}

SensorsConfig loadSensorsConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseSensorsConfig(ss.str(), path);
}

std::string sensorsConfigToYaml(const SensorsConfig& c) {
  std::string s;
  char buf[512];
  auto line = [&](const char* fmt, auto... args) {
    std::snprintf(buf, sizeof buf, fmt, args...);
    s += buf;
  };
  auto vec = [&](const char* indent, const char* key, const Eigen::Vector3d& v) {
    line("%s%s: [%.17g, %.17g, %.17g]\n", indent, key, v.x(), v.y(), v.z());
  };
  s += "# sensors.yaml: dataset calibration (schema: doc/sensors_yaml.md)\n";
  s += "imu:\n";
  line("  rate_hz: %.17g\n", c.imu.rate_hz);
  s += "  noise:  # assumed noise, datasheet units\n";
  line("    arw_deg_per_sqrt_hr: %.17g\n", c.imu.noise.gyro_arw / kDegPerSqrtHour);
  line("    vrw_m_per_s_per_sqrt_hr: %.17g\n", c.imu.noise.accel_vrw / kMPerSPerSqrtHour);
  line("    gyro_bias_std_deg_per_hr: %.17g\n", c.imu.noise.gyro_bias_std / kDegPerHour);
  line("    accel_bias_std_mgal: %.17g\n", c.imu.noise.accel_bias_std / kMilliGal);
  line("    corr_time_hr: %.17g\n", c.imu.noise.bias_corr_time / kHour);
  line("    gyro_scale_ppm: %.17g\n", c.imu.noise.gyro_scale_std / kPpm);
  line("    gyro_misalignment_deg: %.17g\n", c.imu.noise.gyro_misalignment_std * kRadToDeg);
  if (c.gps_week) line("gps_week: %d\n", *c.gps_week);
  if (c.origin) {
    line("origin: {lat_deg: %.17g, lon_deg: %.17g, h_m: %.17g}  # w frame of the trajectories\n",
         c.origin->lat * kRadToDeg, c.origin->lon * kRadToDeg, c.origin->h);
  }
  if (c.camera) {
    const CameraIntrinsics& k = c.camera->intrinsics;
    const Eigen::Quaterniond& q = c.camera->q_b_c;
    s += "camera:\n";
    line("  width: %d\n  height: %d\n", k.width, k.height);
    line("  fx: %.17g\n  fy: %.17g\n  cx: %.17g\n  cy: %.17g\n", k.fx, k.fy, k.cx, k.cy);
    line("  distortion: [%.17g, %.17g, %.17g, %.17g, %.17g]  # k1 k2 p1 p2 k3\n", k.k1, k.k2, k.p1, k.p2, k.k3);
    line("  q_b_c: [%.17g, %.17g, %.17g, %.17g]  # x y z w, R_b_c\n", q.x(), q.y(), q.z(), q.w());
    vec("  ", "t_b_c", c.camera->t_b_c);
    line("  td: %.17g  # s, t_imu = t_cam + td\n", c.camera->td);
  }
  if (c.gnss) {
    s += "gnss:\n";
    vec("  ", "lever_arm", c.gnss->lever_arm_b);
  }
  if (c.odometer) {
    s += "odometer:\n";
    vec("  ", "lever_arm", c.odometer->lever_arm_b);
    vec("  ", "mounting_angles_deg", c.odometer->rpy_v_b * kRadToDeg);
    if (c.odometer->nhc_lever_arm_b) vec("  ", "nhc_lever_arm", *c.odometer->nhc_lever_arm_b);
  }
  return s;
}

void writeSensorsConfig(const std::string& path, const SensorsConfig& config) {
  config.validate(path);
  io_detail::TextFileWriter w(path);
  w.write(sensorsConfigToYaml(config));
  w.close();
}

}  // namespace gvins
