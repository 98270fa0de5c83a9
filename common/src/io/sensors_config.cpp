#include "gvins/common/io/sensors_config.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "gvins/common/error.h"
#include "gvins/common/io/config_fields.h"
#include "gvins/common/io/yaml_strict.h"
#include "gvins/common/units.h"
#include "text_table.h"

namespace gvins {

namespace {

using config_fields::Check;
using config_fields::Custom;
using config_fields::Field;
using config_fields::Table;

/// A row of a key the file must give (when its section is given).
Field required(std::string key, config_fields::Target target, double to_si = 1.0, Check check = {}) {
  return {std::move(key), std::move(target), to_si, config_fields::Bounds(), config_fields::Need::required,
          std::move(check)};
}
/// A row of a key the file may leave out (the field keeps its value).
Field optional(std::string key, config_fields::Target target, double to_si = 1.0, Check check = {}) {
  return {std::move(key), std::move(target), to_si, config_fields::Bounds(), config_fields::Need::optional,
          std::move(check)};
}

// The checks of sensors.yaml's values. They test the SI value, and name the value in the key's unit.

/// > 0 and finite.
Check positive() {
  return [](double si, double v) {
    return si > 0.0 && std::isfinite(si) ? "" : "must be > 0, got " + std::to_string(v);
  };
}
/// >= 0 and finite.
Check nonNegative() {
  return [](double si, double v) {
    return si >= 0.0 && std::isfinite(si) ? "" : "must be >= 0, got " + std::to_string(v);
  };
}
/// An integer > 0.
Check positiveInteger() {
  return [](double si, double) { return si > 0.0 ? "" : "must be > 0, got " + std::to_string(static_cast<int>(si)); };
}
/// Finite and |si| <= max_abs; `message` otherwise.
Check withinAbs(double max_abs, std::string message) {
  return [max_abs, message](double si, double) { return std::abs(si) <= max_abs ? "" : message; };
}
/// A lever arm or camera offset component (m).
Check offset() { return withinAbs(100.0, "each component must be finite and within ±" + std::to_string(100.0)); }

Table imuFields(ImuConfig& imu) {
  ImuNoiseModel& n = imu.noise;
  const Check rate = [](double si, double) {
    return si > 0.0 && si <= 1e5 && std::isfinite(si) ? "" : "must be in (0, 100000] Hz, got " + std::to_string(si);
  };
  return {
      required("rate_hz", &imu.rate_hz, 1.0, rate),
      required("noise.arw_deg_per_sqrt_hr", &n.gyro_arw, kDegPerSqrtHour, positive()),
      required("noise.vrw_m_per_s_per_sqrt_hr", &n.accel_vrw, kMPerSPerSqrtHour, positive()),
      required("noise.gyro_bias_std_deg_per_hr", &n.gyro_bias_std, kDegPerHour, nonNegative()),
      required("noise.accel_bias_std_mgal", &n.accel_bias_std, kMilliGal, nonNegative()),
      required("noise.corr_time_hr", &n.bias_corr_time, kHour, positive()),
      // Optional (0 when absent): the gyro errors the estimator's states do not model.
      optional("noise.gyro_scale_ppm", &n.gyro_scale_std, kPpm, nonNegative()),
      optional("noise.gyro_misalignment_deg", &n.gyro_misalignment_std, kDegToRad, nonNegative()),
  };
}

Table originFields(Geodetic& o) {
  return {required("lat_deg", &o.lat, kDegToRad, withinAbs(kPi / 2, "must be within [-90, 90]")),
          required("lon_deg", &o.lon, kDegToRad, withinAbs(kPi, "must be within [-180, 180]")),
          required("h_m", &o.h, 1.0, withinAbs(1e5, "must be within ±100 km"))};
}

/// `distortion: [k1, k2, p1, p2]` or `[k1, k2, p1, p2, k3]` (k3 = 0 when absent); all five written.
Custom distortion(CameraIntrinsics& in) {
  CameraIntrinsics* k = &in;
  return {[k](const YAML::Node& node, const std::string& source, const std::string& key_path, config_fields::Lines*) {
            const std::vector<double> d = config_fields::readNumbers(node, source, key_path, 4, 5);
            k->k1 = d[0];
            k->k2 = d[1];
            k->p1 = d[2];
            k->p2 = d[3];
            k->k3 = d.size() == 5 ? d[4] : 0.0;
          },
          [k] { return config_fields::numberList({k->k1, k->k2, k->p1, k->p2, k->k3}); },
          [k](const std::string& source, const std::string& key_path, const config_fields::Lines* lines) {
            for (double d : {k->k1, k->k2, k->p1, k->p2, k->k3}) {
              if (!std::isfinite(d))
                throw InputError(source, config_fields::lineOf(lines, key_path), key_path, "must be finite");
            }
          }};
}

/// `q_b_c: [x, y, z, w]`. Hand-written quaternions carry few digits: accepted within 1e-3 of unit and normalized
/// once here.
Custom quaternionXyzw(Eigen::Quaterniond& target) {
  Eigen::Quaterniond* q = &target;
  return {[q](const YAML::Node& node, const std::string& source, const std::string& key_path, config_fields::Lines*) {
            const std::vector<double> v = config_fields::readNumbers(node, source, key_path, 4, 4);
            const Eigen::Quaterniond q_raw(v[3], v[0], v[1], v[2]);
            if (std::abs(q_raw.norm() - 1.0) > 1e-3) {
              throw InputError(source, yaml_strict::lineOf(node), key_path,
                               "must be a unit quaternion (x, y, z, w), norm is " + std::to_string(q_raw.norm()));
            }
            *q = q_raw.normalized();
          },
          [q] { return config_fields::numberList({q->x(), q->y(), q->z(), q->w()}); },
          [q](const std::string& source, const std::string& key_path, const config_fields::Lines* lines) {
            if (!q->coeffs().allFinite() || std::abs(q->norm() - 1.0) > 1e-6)
              throw InputError(source, config_fields::lineOf(lines, key_path), key_path, "must be a unit quaternion");
          }};
}

Table cameraFields(CameraConfig& c) {
  CameraIntrinsics& in = c.intrinsics;
  const int* width = &in.width;
  const int* height = &in.height;
  const Check td = [](double si, double) {
    return std::abs(si) <= 1.0 ? "" : "must be within [-1, 1] s, got " + std::to_string(si);
  };
  return {
      required("width", &in.width, 1.0, positiveInteger()),
      required("height", &in.height, 1.0, positiveInteger()),
      required("fx", &in.fx, 1.0, positive()),
      required("fy", &in.fy, 1.0, positive()),
      required("cx", &in.cx, 1.0,
               [width](double si, double) {
                 return si >= 0.0 && si <= *width ? "" : "must be within [0, width], got " + std::to_string(si);
               }),
      required("cy", &in.cy, 1.0,
               [height](double si, double) {
                 return si >= 0.0 && si <= *height ? "" : "must be within [0, height], got " + std::to_string(si);
               }),
      required("distortion", distortion(in)),
      required("q_b_c", quaternionXyzw(c.q_b_c)),
      required("t_b_c", &c.t_b_c, 1.0, offset()),
      required("td", &c.td, 1.0, td),
  };
}

Table gnssFields(GnssConfig& g) {
  const Check fraction = [](double si, double) {
    return si >= 0.0 && si < 1.0 ? "" : "must be within [0, 1), got " + std::to_string(si);
  };
  return {required("lever_arm", &g.lever_arm_b, 1.0, offset()),
          optional("correlated_variance_fraction", &g.correlated_variance_fraction, 1.0, fraction)};
}

Table odometerFields(OdometerConfig& o) {
  return {required("lever_arm", &o.lever_arm_b, 1.0, offset()),
          required("mounting_angles_deg", &o.rpy_v_b, kDegToRad,
                   withinAbs(kPi, "each angle must be finite and within ±180 deg")),
          optional("nhc_lever_arm", &o.nhc_lever_arm_b, 1.0, offset())};
}

/// Every key of sensors.yaml, in the order the file lists them: parse, validation and write-back.
Table sensorsFields(SensorsConfig& c) {
  const Check gps_week = [](double si, double) {
    const int week = static_cast<int>(si);
    return week >= 0 && week <= io_detail::kMaxGpsWeek ? "" : "must be in [0, 10000], got " + std::to_string(week);
  };
  Table t = config_fields::withPrefix("imu", imuFields(c.imu));
  const Table rest = {
      optional("gps_week", &c.gps_week, 1.0, gps_week),
      optional("origin", config_fields::optionalSection(&c.origin, originFields)),
      optional("camera", config_fields::optionalSection(&c.camera, cameraFields)),
      optional("gnss", config_fields::optionalSection(&c.gnss, gnssFields)),
      optional("odometer", config_fields::optionalSection(&c.odometer, odometerFields)),
  };
  t.insert(t.end(), rest.begin(), rest.end());
  return t;
}

SensorsConfig parseRoot(const YAML::Node& root, const std::string& source) {
  if (!root || root.IsNull()) throw InputError(source, 0, "", "empty file");
  if (!root.IsMap()) throw InputError(source, yaml_strict::lineOf(root), "", "must be a map");
  SensorsConfig c;
  const Table table = sensorsFields(c);
  config_fields::Lines lines;
  config_fields::loadFields(table, root, source, "", {}, &lines);
  config_fields::validateFields(table, source, &lines);
  return c;
}

}  // namespace

void SensorsConfig::validate(const std::string& source) const {
  SensorsConfig copy = *this;  // the table points into a mutable configuration; validation only reads
  config_fields::validateFields(sensorsFields(copy), source);
}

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

std::string sensorsConfigToYaml(const SensorsConfig& config) {
  SensorsConfig c = config;  // the table points into a mutable configuration; writing only reads
  YAML::Node root(YAML::NodeType::Map);
  config_fields::writeFields(sensorsFields(c), &root);
  // The origin on one line, `origin: {lat_deg: .., lon_deg: .., h_m: ..}`, as doc/sensors_yaml.md shows it.
  if (c.origin) root["origin"].SetStyle(YAML::EmitterStyle::Flow);
  return "# sensors.yaml: dataset calibration (schema and units: doc/sensors_yaml.md). distortion: k1 k2 p1 p2 k3;\n"
         "# q_b_c: x y z w of R_b_c; td (s): t_imu = t_cam + td\n" +
         YAML::Dump(root) + "\n";
}

void writeSensorsConfig(const std::string& path, const SensorsConfig& config) {
  config.validate(path);
  io_detail::TextFileWriter w(path);
  w.write(sensorsConfigToYaml(config));
  w.close();
}

}  // namespace gvins
