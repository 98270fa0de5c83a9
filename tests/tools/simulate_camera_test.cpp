// `gvins simulate` with a camera: a shortened, low-resolution copy of scenarios/ci_camera.yaml (2 Hz, 320x256, 15 m at 1.5 m/s)
// writes cam0.txt and the PNGs, the sensors.yaml camera section states the scenario's assumed calibration
// (camera.assumed), manifest.yaml records the true and the assumed one and their difference, and the dataset
// reader reads the folder back with its images.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "gvins/common/error.h"
#include "gvins/common/io/dataset_reader.h"
#include "gvins/common/io/sensors_config.h"
#include "gvins/common/rotation.h"
#include "gvins/common/units.h"
#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/render/image_io.h"
#include "gvins/tools/subcommands.h"
#include "../simulator/short_camera_scenario.h"
#include "../scenario/require_gl.h"

namespace gvins::tools {
namespace {

namespace fs = std::filesystem;

// ci_camera.yaml, smaller, with the scene path absolute (the scenario is written to a temporary folder).
YAML::Node shortCameraScenario() {
  YAML::Node n = test::shortCameraScenarioYaml();
  n["scene"] = std::string(GVINS_SOURCE_DIR) + "/scenes/campus/scene.yaml";
  // An assumed calibration off the truth by 2 cm, 0.5 deg, 5 ms and 1 % in fx (the true td is 3 ms).
  n["sensors"]["camera"]["assumed"] =
      YAML::Load("{fx: 202, td_ms: 8, T_b_c: {translation: [0.12, 0.0, -1.2], rpy_deg: [90.5, 0, 90]}}");
  return n;
}

double pixelStd(const GrayImage& im) {
  double s = 0, s2 = 0;
  for (uint8_t p : im.pixels) {
    s += p;
    s2 += static_cast<double>(p) * p;
  }
  const double n = static_cast<double>(im.pixels.size());
  return std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n)));
}

TEST(SimulateCamera, WritesFramesCalibrationAndReadableDataset) {
  GVINS_REQUIRE_GL();
  const fs::path out = fs::temp_directory_path() / "gvins_simulate_camera_test";
  fs::remove_all(out);
  fs::create_directories(out);
  const YAML::Node scenario = shortCameraScenario();
  const fs::path scenario_file = out / "ci_camera_short.yaml";
  {
    YAML::Emitter e;
    e << scenario;
    std::ofstream(scenario_file) << e.c_str() << "\n";
  }
  const fs::path data = out / "data";
  ASSERT_EQ(runGvins({"simulate", scenario_file.string(), "--out", data.string(), "--quiet"}), kExitOk);

  // As many frames as the rate implies: stamps at multiples of 0.5 s over the whole run (integer start SOW).
  const double duration = YAML::LoadFile((data / "manifest.yaml").string())["duration_s"].as<double>();
  const size_t expected = static_cast<size_t>(std::floor(duration * 2.0 + 1e-9)) + 1;
  const DatasetReader reader(data.string(), DatasetReaderOptions{false, true});
  ASSERT_EQ(reader.images().size(), expected) << "duration " << duration << " s";
  EXPECT_GT(expected, 40u);

  // Every PNG has the configured size; the scene is visible (not a uniform image), first, middle and last frame.
  for (size_t k : {size_t{0}, expected / 2, expected - 1}) {
    const ImageFrame& f = reader.images()[k];
    const GrayImage im = sim::render::readGrayImage(f.path);
    EXPECT_EQ(im.width, 320);
    EXPECT_EQ(im.height, 256);
    EXPECT_GT(pixelStd(im), 15.0) << f.path;
  }
  // Consecutive stamps 0.5 s apart.
  for (size_t k = 1; k < reader.images().size(); ++k) {
    EXPECT_EQ(reader.images()[k].t - reader.images()[k - 1].t, kNsPerSecond / 2);
  }

  // sensors.yaml carries the scenario's assumed calibration, not the true one.
  const sim::render::CameraSimConfig cam =
      sim::render::loadCameraSimConfig(scenario["sensors"]["camera"], "test", "sensors.camera");
  ASSERT_TRUE(reader.sensors().camera.has_value());
  const CameraConfig& c = *reader.sensors().camera;
  EXPECT_EQ(c.intrinsics.width, 320);
  EXPECT_EQ(c.intrinsics.height, 256);
  EXPECT_DOUBLE_EQ(c.intrinsics.fx, 202.0);
  EXPECT_DOUBLE_EQ(c.intrinsics.fy, 200.0);
  EXPECT_DOUBLE_EQ(c.intrinsics.cx, cam.intrinsics.cx);
  EXPECT_DOUBLE_EQ(c.intrinsics.cy, cam.intrinsics.cy);
  EXPECT_DOUBLE_EQ(c.intrinsics.k1, -0.05);
  EXPECT_DOUBLE_EQ(c.intrinsics.k2, 0.01);
  EXPECT_DOUBLE_EQ(c.intrinsics.p1, 0.0);
  EXPECT_DOUBLE_EQ(c.intrinsics.p2, 0.0);
  EXPECT_NEAR(c.td, 0.008, 1e-12);
  EXPECT_NEAR((c.t_b_c - Eigen::Vector3d(0.12, 0.0, -1.2)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((c.q_b_c.toRotationMatrix() - cam.assumed.T_b_c.linear()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(so3Log(cam.T_b_c.linear().transpose() * c.q_b_c.toRotationMatrix()).norm(), 0.5 * kDegToRad, 1e-9);
  // A forward camera: its optical axis (z) is the body's x axis, tilted by the assumed 0.5 deg.
  EXPECT_NEAR(std::acos((c.q_b_c * Eigen::Vector3d::UnitZ()).dot(Eigen::Vector3d::UnitX())), 0.5 * kDegToRad, 1e-9);

  // manifest.yaml: the truth the frames were rendered with, the assumption, and assumed minus true.
  const YAML::Node m = YAML::LoadFile((data / "manifest.yaml").string());
  EXPECT_DOUBLE_EQ(m["camera_truth"]["fx"].as<double>(), 200.0);
  EXPECT_DOUBLE_EQ(m["camera_truth"]["td_ms"].as<double>(), 3.0);
  EXPECT_NEAR(m["camera_truth"]["T_b_c"]["rpy_deg"][0].as<double>(), 90.0, 1e-9);
  EXPECT_NEAR(m["camera_truth"]["T_b_c"]["translation"][0].as<double>(), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(m["camera_assumed"]["fx"].as<double>(), 202.0);
  EXPECT_DOUBLE_EQ(m["camera_assumed"]["td_ms"].as<double>(), 8.0);
  EXPECT_NEAR(m["camera_assumed"]["T_b_c"]["rpy_deg"][0].as<double>(), 90.5, 1e-9);
  EXPECT_NEAR(m["camera_assumed"]["T_b_c"]["translation"][0].as<double>(), 0.12, 1e-12);
  const YAML::Node d = m["camera_assumed_minus_truth"];
  EXPECT_NEAR(d["translation_m"][0].as<double>(), 0.02, 1e-12);
  EXPECT_NEAR(d["translation_norm_m"].as<double>(), 0.02, 1e-12);
  EXPECT_NEAR(d["rotation_angle_deg"].as<double>(), 0.5, 1e-9);
  // More roll in the ZYX angles is R_b_c Rx(0.5 deg): a right perturbation about the camera x axis.
  EXPECT_NEAR(d["rotation_deg"][0].as<double>(), 0.5, 1e-9);
  EXPECT_NEAR(d["td_ms"].as<double>(), 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(d["fx"].as<double>(), 2.0);
  EXPECT_DOUBLE_EQ(d["fy"].as<double>(), 0.0);

  fs::remove_all(out);
}

}  // namespace
}  // namespace gvins::tools
