// The one route to a run's configuration (tools/run_config.h): which sensors are used follows from the dataset
// and the user's file can switch them off; the assumed IMU noise reaches the estimator whole (gyro scale factor
// and misalignment included); the file has the sections estimator and frontend, and config.yaml loads back.
#include <filesystem>
#include <functional>
#include <fstream>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "gvins/common/error.h"
#include "gvins/common/io/dataset_writer.h"
#include "gvins/common/rotation.h"
#include "gvins/estimator/gins_estimator.h"
#include "gvins/tools/run_config.h"

namespace gvins::tools {
namespace {

SensorsConfig sensorsWith(bool gnss, bool odometer) {
  SensorsConfig s;
  s.imu.rate_hz = 200.0;
  s.imu.noise = ImuNoiseModel::fromDatasheet(0.1, 0.1, 50.0, 50.0, 1.0);
  s.imu.noise.gyro_scale_std = 300e-6;
  s.imu.noise.gyro_misalignment_std = 0.02 * kDegToRad;
  if (gnss) s.gnss = GnssConfig{Eigen::Vector3d(-0.37, 0.008, -0.353)};
  if (odometer) {
    OdometerConfig o;
    o.lever_arm_b = Eigen::Vector3d(-0.3, 0.0, 0.2);
    s.odometer = o;
  }
  return s;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gvins_run_config_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

/// Runs f and returns the InputError message ("" if none was thrown).
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunConfig, SensorsAreUsedWhenTheDatasetHasThem) {
  const RunConfig both = runConfigForDataset(sensorsWith(true, true));
  EXPECT_TRUE(both.estimator.gnss_enabled);
  EXPECT_TRUE(both.estimator.odometer_enabled);
  EXPECT_EQ(both.estimator.odometer.lever_b, Eigen::Vector3d(-0.3, 0.0, 0.2));
  EXPECT_EQ(both.estimator.gnss_lever_b, Eigen::Vector3d(-0.37, 0.008, -0.353));
  const RunConfig none = runConfigForDataset(sensorsWith(false, false));
  EXPECT_FALSE(none.estimator.gnss_enabled);
  EXPECT_FALSE(none.estimator.odometer_enabled);
}

TEST(RunConfig, TheFileSwitchesSensorsOffButNotOn) {
  const std::string off = writeFile("off.yaml", "estimator:\n  odometer: {enabled: false}\n  gnss: {enabled: false}\n");
  const RunConfig c = runConfigForDataset(sensorsWith(true, true), off);
  EXPECT_FALSE(c.estimator.odometer_enabled);
  EXPECT_FALSE(c.estimator.gnss_enabled);
  const std::string on = writeFile("on.yaml", "estimator:\n  odometer: {enabled: true}\n");
  const std::string e = errorOf([&] { runConfigForDataset(sensorsWith(true, false), on); });
  EXPECT_NE(e.find("on.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("estimator.odometer.enabled"), std::string::npos) << e;
  EXPECT_NE(e.find("no odometer"), std::string::npos) << e;
}

TEST(RunConfig, ModeVinsLeavesTheOdometerOutUnlessTheFileAsksForIt) {
  RunConfig plain = runConfigForDataset(sensorsWith(true, true));
  applyMode(&plain, "vins", true);
  EXPECT_FALSE(plain.estimator.odometer_enabled);  // IC-VINS: visual-inertial
  RunConfig asked = runConfigForDataset(sensorsWith(true, true), writeFile("vins_odo.yaml",
                                                                           "estimator:\n  odometer: {enabled: true}\n"));
  applyMode(&asked, "vins", true);
  EXPECT_TRUE(asked.estimator.odometer_enabled);   // IC-VINS with the wheel odometer
  RunConfig gvins = runConfigForDataset(sensorsWith(true, true));
  applyMode(&gvins, "gvins", true);
  EXPECT_TRUE(gvins.estimator.odometer_enabled);
}

// A dataset with a camera (the front-end flags below only matter when one is fused).
SensorsConfig sensorsWithCamera() {
  SensorsConfig s = sensorsWith(true, true);
  CameraConfig camera;
  camera.intrinsics = CameraIntrinsics{.width = 640, .height = 512, .fx = 400.0, .fy = 400.0, .cx = 320.0, .cy = 256.0};
  s.camera = camera;
  return s;
}

// What the estimator's front-end ends up with: the estimator resolves the unset flags by its mode, so a run and a
// program that builds the estimator itself get the same.
FrontendConfig resolvedFrontend(const RunConfig& c) {
  GVINS_ASSERT(c.camera.has_value(), "the run config has no camera");
  GinsEstimator est(c.estimator);
  est.enableCamera(c.camera->model, c.camera->T_b_c, c.camera->td_s, c.frontend);
  return est.frontend()->config();
}

// The front-end flags left to the mode: triangulating with the back-end's poses (keyframe.use_backend_poses) and
// refining the tracks (refine.enabled), both on in mode vins only unless the file says otherwise.
TEST(RunConfig, OnlyModeVinsTriangulatesWithTheBackEndsPosesAndRefinesItsTracksUnlessTheFileSaysSo) {
  struct Flag {
    const char* section;
    const char* key;
    std::function<std::optional<bool>(const FrontendConfig&)> of;
  };
  const std::vector<Flag> flags = {
      {"keyframe", "use_backend_poses", [](const FrontendConfig& f) { return f.keyframe.use_backend_poses; }},
      {"refine", "enabled", [](const FrontendConfig& f) { return f.refine.enabled; }}};
  for (const Flag& flag : flags) {
    const std::string name = std::string(flag.section) + "." + flag.key;
    EXPECT_FALSE(flag.of(FrontendConfig{}).has_value()) << name;  // the library's default, without a run config
    for (const char* mode : {"vins", "gvins"}) {
      RunConfig plain = runConfigForDataset(sensorsWithCamera());
      applyMode(&plain, mode, true);
      EXPECT_FALSE(flag.of(plain.frontend).has_value()) << name << " " << mode;  // config.yaml leaves it out
      EXPECT_EQ(flag.of(resolvedFrontend(plain)), std::string(mode) == "vins") << name << " " << mode;
      for (const bool asked : {false, true}) {
        const std::string value = asked ? "true" : "false";
        RunConfig c = runConfigForDataset(
            sensorsWithCamera(),
            writeFile("flag.yaml", std::string("frontend:\n  ") + flag.section + ": {" + flag.key + ": " + value + "}\n"));
        applyMode(&c, mode, true);
        EXPECT_EQ(flag.of(c.frontend), asked) << name << " " << mode;
        EXPECT_EQ(flag.of(resolvedFrontend(c)), asked) << name << " " << mode;
        // Written back and read again: the same choice (an optional key round-trips).
        const RunConfig back = runConfigForDataset(sensorsWithCamera(), writeFile("back.yaml", runConfigToYaml(c)));
        EXPECT_EQ(flag.of(back.frontend), asked) << name << " " << mode;
      }
    }
  }
  EXPECT_FALSE(FrontendConfig{}.refine.on());  // a front-end built without the estimator does not refine
}

TEST(RunConfig, AssumedImuNoiseReachesTheEstimatorWhole) {
  const SensorsConfig s = sensorsWith(true, false);
  // Through sensors.yaml: the same struct, field for field.
  const SensorsConfig read = parseSensorsConfig(sensorsConfigToYaml(s));
  for (const SensorsConfig* x : {&s, &read}) {
    const GinsConfig g = runConfigForDataset(*x).estimator;
    EXPECT_EQ(g.imu_noise.gyro_arw, x->imu.noise.gyro_arw);
    EXPECT_EQ(g.imu_noise.bias_corr_time, x->imu.noise.bias_corr_time);
    EXPECT_EQ(g.imu_noise.gyro_scale_std, x->imu.noise.gyro_scale_std);
    EXPECT_EQ(g.imu_noise.gyro_misalignment_std, x->imu.noise.gyro_misalignment_std);
    EXPECT_EQ(g.imu_rate_hz, 200.0);
  }
  EXPECT_NEAR(read.imu.noise.gyro_scale_std, 300e-6, 1e-18);
  EXPECT_NEAR(read.imu.noise.gyro_misalignment_std, 0.02 * kDegToRad, 1e-18);
}

TEST(RunConfig, OneFileWithEstimatorAndFrontendSections) {
  const std::string file = writeFile("both.yaml",
                                     "estimator:\n  window: {size: 12}\n"
                                     "frontend:\n  refine: {window_px: 11}\n  detector: {grid_cell_px: 150}\n");
  const RunConfig c = runConfigForDataset(sensorsWith(true, true), file);
  EXPECT_EQ(c.estimator.window_size, 12);
  EXPECT_EQ(c.frontend.refine.window_px, 11);
  EXPECT_EQ(c.frontend.detector.grid_cell_px, 150);
  // config.yaml (both sections) loads back to the same configuration.
  const std::string written = runConfigToYaml(c);
  EXPECT_NE(written.find("estimator:\n"), std::string::npos);
  EXPECT_NE(written.find("frontend:\n"), std::string::npos);
  const RunConfig back = runConfigForDataset(sensorsWith(true, true), writeFile("back.yaml", written));
  EXPECT_EQ(back.estimator.window_size, 12);
  EXPECT_EQ(back.frontend.refine.window_px, 11);
  EXPECT_EQ(back.frontend.detector.grid_cell_px, 150);
  EXPECT_TRUE(back.estimator.odometer_enabled);
  EXPECT_EQ(back.estimator.odometer.lever_b, c.estimator.odometer.lever_b);  // SI keys: exact
  EXPECT_NEAR(back.estimator.imu_noise.gyro_arw, c.estimator.imu_noise.gyro_arw, 1e-16 * c.estimator.imu_noise.gyro_arw);
  // The frontend section (SI values, 17 digits) comes back exactly.
  EXPECT_EQ(YAML::Dump(toYaml(back.frontend)), YAML::Dump(toYaml(c.frontend)));
}

TEST(RunConfig, UnknownSectionsAndKeysAreErrorsWithFileLineAndKey) {
  // An estimator key at the top level (the flat form) is an unknown section.
  const std::string flat = writeFile("flat.yaml", "# comment\nwindow: {size: 12}\n");
  std::string e = errorOf([&] { runConfigForDataset(sensorsWith(true, true), flat); });
  EXPECT_NE(e.find("flat.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("window"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown section"), std::string::npos) << e;
  const std::string typo = writeFile("typo.yaml", "estimator:\n  window: {sise: 12}\n");
  e = errorOf([&] { runConfigForDataset(sensorsWith(true, true), typo); });
  EXPECT_NE(e.find("typo.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("estimator.window.sise"), std::string::npos) << e;
  const std::string fe = writeFile("fe.yaml", "frontend:\n  refine: {windw_px: 11}\n");
  e = errorOf([&] { runConfigForDataset(sensorsWith(true, true), fe); });
  EXPECT_NE(e.find("frontend.refine.windw_px"), std::string::npos) << e;
}

TEST(RunConfig, DatasetDataWithoutItsSensorsYamlSectionIsAnError) {
  DatasetContents d;
  d.sensors = sensorsWith(false, false);
  const TimeNs t0 = fromWeekSow(2200, 1000.0);
  for (int i = 1; i <= 400; ++i) {
    ImuSample s;
    s.t = t0 + i * 5'000'000LL;
    s.dt = 0.005;
    d.imu.push_back(s);
  }
  GnssFix f;
  f.t = t0 + kNsPerSecond;
  f.position = Geodetic{0.5, 2.0, 20.0};
  f.std_ned = Eigen::Vector3d(0.01, 0.01, 0.02);
  d.gnss.push_back(f);
  const std::string dir = (std::filesystem::temp_directory_path() / "gvins_run_config_test" / "no_gnss_section").string();
  std::filesystem::remove_all(dir);
  writeDataset(dir, d);
  const std::string e = errorOf([&] { runConfigForDataset(DatasetReader(dir), std::nullopt); });
  EXPECT_NE(e.find("sensors.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("gnss"), std::string::npos) << e;
  d.sensors.gnss = GnssConfig{};
  writeDataset(dir, d);
  EXPECT_TRUE(runConfigForDataset(DatasetReader(dir), std::nullopt).estimator.gnss_enabled);
}

}  // namespace
}  // namespace gvins::tools
