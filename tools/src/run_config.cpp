#include "gvins/tools/run_config.h"

#include <algorithm>

#include <yaml-cpp/yaml.h>

#include "gvins/common/error.h"

namespace gvins::tools {

namespace {

YAML::Node loadYamlFile(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, 0, "", "cannot open the configuration file");
  } catch (const YAML::Exception& e) {
    throw InputError(path, e.mark.is_null() ? 0 : e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
}

/// The sections of the user's file over `base`.
RunConfig loadRunConfig(const std::string& path, const RunConfig& base) {
  const YAML::Node root = loadYamlFile(path);
  RunConfig c = base;
  if (!root || root.IsNull()) return c;
  if (!root.IsMap()) throw InputError(path, root.Mark().line + 1, "", "must be a map with the sections estimator, frontend");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "estimator" && key != "frontend")
      throw InputError(path, kv.first.Mark().line + 1, key, "unknown section (known: estimator, frontend)");
  }
  if (root["estimator"]) {
    c.estimator = ginsConfigFromYaml(root["estimator"], path, base.estimator, "estimator");
    const YAML::Node odometer = root["estimator"]["odometer"];
    c.odometer_set_by_file = odometer && odometer.IsMap() && odometer["enabled"];
  }
  if (root["frontend"]) {
    c.frontend = loadFrontendConfig(root["frontend"], path);
  }
  return c;
}

}  // namespace

RunConfig runConfigForDataset(const SensorsConfig& sensors, const std::optional<std::string>& config_file) {
  RunConfig c;
  c.estimator = ginsConfigFromSensors(sensors);
  if (config_file) c = loadRunConfig(*config_file, c);
  const std::string source = config_file.value_or("config");
  if (c.estimator.gnss_enabled && !sensors.gnss)
    throw InputError(source, 0, "estimator.gnss.enabled", "the dataset has no GNSS (no gnss section in sensors.yaml)");
  if (c.estimator.odometer_enabled && !sensors.odometer)
    throw InputError(source, 0, "estimator.odometer.enabled",
                     "the dataset has no odometer (no odometer section in sensors.yaml)");
  if (sensors.camera) {
    const CameraConfig& k = *sensors.camera;
    RunCamera cam;
    cam.model = CameraModel(k.intrinsics);
    cam.T_b_c.linear() = k.q_b_c.normalized().toRotationMatrix();
    cam.T_b_c.translation() = k.t_b_c;
    cam.td_s = k.td;
    c.camera = cam;
  }
  c.estimator.validate(source);
  c.frontend.validate(source + ": frontend");
  return c;
}

RunConfig runConfigForDataset(const DatasetReader& reader, const std::optional<std::string>& config_file) {
  const SensorsConfig& s = reader.sensors();
  const std::string yaml = reader.directory() + "/sensors.yaml";
  if (reader.gnssSummary().count > 0 && !s.gnss)
    throw InputError(yaml, 0, "gnss",
                     "gnss.pos has fixes but sensors.yaml has no gnss section (give the antenna lever_arm, "
                     "[0, 0, 0] if unknown)");
  if ((reader.odometerSummary().count > 0 || reader.imuSummary().any_odometer_speed) && !s.odometer)
    throw InputError(yaml, 0, "odometer", "the dataset has odometer data but sensors.yaml has no odometer section");
  return runConfigForDataset(s, config_file);
}

void applyMode(RunConfig* config, const std::optional<std::string>& mode_text, bool has_frames) {
  config->estimator.mode = mode_text ? parseEstimatorMode(*mode_text, "--mode")
                                     : config->camera && has_frames ? EstimatorMode::kGvins : EstimatorMode::kGins;
  // IC-VINS is visual-inertial: the odometer stays out unless the user's file asks for it. At constant speed on a
  // straight line a monocular camera and an IMU do not observe the speed (the accelerometer sees no change of
  // it), so a wheeled robot without the odometer drifts along track (doc/visual_estimator.md).
  if (config->estimator.mode == EstimatorMode::kVins && !config->odometer_set_by_file)
    config->estimator.odometer_enabled = false;
  // frontend.keyframe.use_backend_poses and frontend.refine.enabled, unset unless the file sets them, are resolved by the estimator's mode
  // (GinsEstimator::enableCamera), for a run and for a program that builds the estimator itself alike.
}

std::string runConfigToYaml(const RunConfig& config) {
  YAML::Node root(YAML::NodeType::Map);
  root["estimator"] = toYaml(config.estimator);
  root["frontend"] = toYaml(config.frontend);
  return "# gvins run configuration, as used (sections: estimator, frontend)\n" + YAML::Dump(root) + "\n";
}

}  // namespace gvins::tools
