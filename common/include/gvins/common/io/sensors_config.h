#pragma once
/// `sensors.yaml`: the calibration of a dataset (DESIGN §4) — IMU rate and the ASSUMED IMU noise (what the
/// estimator is told, not necessarily what the sensor does), optional GPS week, camera intrinsics, distortion,
/// resolution, extrinsic T_b_c and time offset td, GNSS antenna lever arm, odometer lever arm and mounting
/// angles. Schema and units: doc/sensors_yaml.md. The struct holds SI values; the loader converts the
/// datasheet units named in the keys (deg/√h, deg/h, mGal, hours, deg) once.
///
/// Loading is strict: unknown keys, missing required keys, wrong types, NaN/Inf and out-of-range values
/// throw InputError naming the file, the line and the key path (e.g. "sensors.yaml:7: camera.fx: must be > 0").

#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gvins/common/camera_model.h"
#include "gvins/common/earth.h"
#include "gvins/common/imu_noise_model.h"

namespace gvins {

/// IMU section.
struct ImuConfig {
  double rate_hz = 200.0;  ///< nominal sample rate (Hz)
  /// Assumed noise (what the estimator is told). Default: the OB_GINS template values (MEMS grade: 0.24 deg/√h,
  /// 0.24 m/s/√h, 50 deg/h, 250 mGal, 1 h); a file must give every noise key.
  ImuNoiseModel noise = ImuNoiseModel::fromDatasheet(0.24, 0.24, 50.0, 250.0, 1.0);
};

/// Camera section: the camera model's intrinsics, its mounting and its time offset.
struct CameraConfig {
  /// Pinhole + radial-tangential distortion (camera_model.h; k3 optional in the file, 0 if absent). All zero by
  /// default, not CameraModel's example camera: a camera section gives every intrinsic.
  CameraIntrinsics intrinsics{.width = 0, .height = 0, .fx = 0.0, .fy = 0.0, .cx = 0.0, .cy = 0.0};
  Eigen::Quaterniond q_b_c = Eigen::Quaterniond::Identity();  ///< R_b_c (camera to body), unit
  Eigen::Vector3d t_b_c = Eigen::Vector3d::Zero();            ///< camera centre in body FRD (m)
  double td = 0.0;   ///< time offset (s): a frame stamped t_cam was exposed at IMU time t_cam + td
};

/// GNSS section.
struct GnssConfig {
  Eigen::Vector3d lever_arm_b = Eigen::Vector3d::Zero();  ///< antenna phase centre in body FRD (m)
  /// Share of a fix's reported variance that is correlated over longer than the estimator's window (optional,
  /// [0, 1), default 0: white). YAML: `correlated_variance_fraction`.
  double correlated_variance_fraction = 0.0;
};

/// Wheel-odometer section.
struct OdometerConfig {
  Eigen::Vector3d lever_arm_b = Eigen::Vector3d::Zero();  ///< wheel contact point / odometer origin in body FRD (m)
  /// Mounting angles (rad): roll, pitch, yaw (ZYX, rotation.h) of R_v_b, body to vehicle frame (the i2Nav
  /// "bodyangle" C_b^v); the odometer measures speed along the vehicle x axis.
  Eigen::Vector3d rpy_v_b = Eigen::Vector3d::Zero();
  /// The point of the vehicle whose velocity has no lateral or vertical part (non-holonomic constraint), in
  /// body FRD (m). Absent: the odometer point (a rear-axle wheel odometer on a car). YAML: `nhc_lever_arm`.
  std::optional<Eigen::Vector3d> nhc_lever_arm_b;
};

/// The whole sensors.yaml. A sensor section (gnss, odometer, camera) present means the dataset has that sensor:
/// the estimator uses it unless its own configuration switches it off.
struct SensorsConfig {
  ImuConfig imu;                          ///< required
  std::optional<int> gps_week;            ///< GPS week of the data's first record; absent: unknown (0 used)
  /// Origin of the w frame the dataset's trajectories (truth.txt) are expressed in. The estimator takes it as
  /// its own origin, so its trajectory.txt compares with truth.txt without alignment. Absent: the estimator
  /// uses its first accepted GNSS fix. YAML: `origin: {lat_deg, lon_deg, h_m}`.
  std::optional<Geodetic> origin;
  std::optional<CameraConfig> camera;     ///< absent: no camera
  std::optional<GnssConfig> gnss;         ///< absent: no GNSS receiver
  std::optional<OdometerConfig> odometer; ///< absent: no wheel odometer

  /// Throws InputError "source: key.path: message" for a value that is non-finite or out of range.
  void validate(const std::string& source = "sensors.yaml") const;
};

/// Loads and validates a sensors.yaml file. Throws InputError (I/O, YAML syntax, keys, values).
SensorsConfig loadSensorsConfig(const std::string& path);
/// Parses YAML text; `source` names it in errors.
SensorsConfig parseSensorsConfig(const std::string& yaml_text, const std::string& source = "sensors.yaml");

/// The YAML text of a configuration: each number the shortest decimal that loads back to the same double, so the
/// values load back bit for bit, datasheet units included (17 digits in the rare case that no shorter decimal
/// does; q_b_c is normalized again on loading). parseSensorsConfig(sensorsConfigToYaml(c)) is "c as sensors.yaml
/// stores it": what a reader of the written file gets.
std::string sensorsConfigToYaml(const SensorsConfig& config);
/// Writes sensorsConfigToYaml(config) to a file. Validates first; throws InputError on bad values or I/O failure.
void writeSensorsConfig(const std::string& path, const SensorsConfig& config);

}  // namespace gvins
