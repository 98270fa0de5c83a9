#pragma once
/// The one route from a dataset to the configuration of a run. `gvins run` (a dataset folder), `gvins scenario`,
/// the scenario tests and the figure programs (a simulator in-process) all call runConfigForDataset with what
/// the dataset says, a SensorsConfig: read from sensors.yaml, or sim::Simulator::sensors(), which is by
/// construction the configuration the simulator's sensors.yaml holds. Same data, same configuration, same
/// result by both routes (tests/scenario/route_equivalence_test.cpp).

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "gvins/common/camera_model.h"
#include "gvins/common/io/dataset_reader.h"
#include "gvins/common/io/sensors_config.h"
#include "gvins/estimator/frontend/frontend_config.h"
#include "gvins/estimator/gins_config.h"

namespace gvins::tools {

/// The dataset's camera as the estimator takes it (sensors.yaml `camera`).
struct RunCamera {
  CameraModel model;
  Eigen::Isometry3d T_b_c = Eigen::Isometry3d::Identity();  ///< camera to body
  double td_s = 0.0;                                        ///< t_imu = t_cam + td
};

/// Everything a run is configured with: the estimator and the visual front-end. One YAML file holds both, as
/// the sections `estimator:` (keys of doc/gins_estimator.md) and `frontend:` (doc/visual_frontend.md); both
/// are optional, any other top-level key is an error. config.yaml beside the results is written in the same
/// form and loads back to the same configuration.
struct RunConfig {
  GinsConfig estimator;
  FrontendConfig frontend;
  /// The dataset's camera (absent: none); fused in modes vins and gvins (estimator.mode).
  std::optional<RunCamera> camera;
  /// The user's file set estimator.odometer.enabled: mode vins then keeps that choice (see applyMode).
  bool odometer_set_by_file = false;
};

/// The configuration of a run on a dataset: built-in defaults, then what the dataset says (`sensors`: IMU rate,
/// assumed IMU noise, lever arms, odometer mounting, w-frame origin, and which sensors it has), then the user's
/// YAML `config_file` when given (its keys override). A sensor is used when the dataset has it (its section in
/// sensors.yaml: `gnss`, `odometer`) unless the file switches it off (`estimator.gnss.enabled: false`,
/// `estimator.odometer.enabled: false`); switching on a sensor the dataset does not have is an error.
/// Throws InputError "file:line: key: message" for a bad file.
RunConfig runConfigForDataset(const SensorsConfig& sensors, const std::optional<std::string>& config_file = std::nullopt);

/// The same for a dataset folder: its sensors.yaml, after checking that every sensor with data in the folder
/// (gnss.pos, odometer.txt or imu.txt's odometer column) has its section in sensors.yaml (InputError otherwise:
/// without it the data would be silently unused).
RunConfig runConfigForDataset(const DatasetReader& reader, const std::optional<std::string>& config_file);

/// Sets the mode of a run (`--mode`): `mode_text` ("gvins", "vins", "gins"; InputError otherwise), or when absent
/// gvins if the dataset has a camera and frames (`has_frames`), else gins. Mode vins is visual-inertial after its
/// initial GNSS period, so it also leaves the odometer out, unless the user's file set
/// estimator.odometer.enabled (RunConfig::odometer_set_by_file): IC-VINS with the wheel odometer, as the paper
/// allows for wheeled robots. (Whether the front-end triangulates with the back-end's poses,
/// frontend.keyframe.use_backend_poses, and refines its tracks, frontend.refine.enabled, is the estimator's to
/// resolve by its mode: GinsEstimator::enableCamera.)
void applyMode(RunConfig* config, const std::optional<std::string>& mode_text, bool has_frames);

/// The YAML text of a configuration (both sections), as written to config.yaml.
std::string runConfigToYaml(const RunConfig& config);

}  // namespace gvins::tools
