// The camera's assumed calibration (sensors.camera.assumed): the loader overrides only what the section names, is
// strict (file, line, key path), the frames are rendered with the true calibration (markers land where the true
// model, pose and td predict, far from where the assumed ones would), and Simulator's sensors() states the assumed one.
#include <gtest/gtest.h>

#include <string>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/simulator/render/camera_simulator.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "render_test_scene.h"
#include "../scenario/require_gl.h"

namespace gvins::sim::render {
namespace {

const char* kCamera =
    "{width: 320, height: 256, fx: 170, fy: 169, cx: 158.7, cy: 129.4, k1: -0.3, k2: 0.1, td_ms: 20,"
    " T_b_c: {translation: [0.1, 0, -1.2], rpy_deg: [90, 0, 90]}";

CameraSimConfig load(const std::string& assumed) {
  return loadCameraSimConfig(YAML::Load(std::string(kCamera) + (assumed.empty() ? "" : ", assumed: " + assumed) + "}"),
                             "scenario.yaml", "sensors.camera");
}

TEST(AssumedCameraCalibration, WithoutTheSectionTheAssumedEqualsTheTruth) {
  const CameraSimConfig c = load("");
  EXPECT_EQ(c.assumed.intrinsics.fx, 170.0);
  EXPECT_EQ(c.assumed.intrinsics.k2, 0.1);
  EXPECT_DOUBLE_EQ(c.assumed.td, 0.020);
  EXPECT_TRUE(c.assumed.T_b_c.isApprox(c.T_b_c, 0.0));
}

TEST(AssumedCameraCalibration, TheSectionOverridesOnlyWhatItNames) {
  const CameraSimConfig c = load("{fx: 172.5, k1: -0.29, td_ms: 25, T_b_c: {translation: [0.12, 0.01, -1.2]}}");
  // Truth unchanged.
  EXPECT_EQ(c.intrinsics.fx, 170.0);
  EXPECT_EQ(c.intrinsics.k1, -0.3);
  EXPECT_DOUBLE_EQ(c.td, 0.020);
  EXPECT_NEAR((c.T_b_c.translation() - Eigen::Vector3d(0.1, 0, -1.2)).norm(), 0.0, 1e-15);
  // Assumed: the named values, the rest from the truth (the rotation kept when only the translation is named).
  EXPECT_EQ(c.assumed.intrinsics.fx, 172.5);
  EXPECT_EQ(c.assumed.intrinsics.fy, 169.0);
  EXPECT_EQ(c.assumed.intrinsics.k1, -0.29);
  EXPECT_EQ(c.assumed.intrinsics.k2, 0.1);
  EXPECT_EQ(c.assumed.intrinsics.width, 320);
  EXPECT_DOUBLE_EQ(c.assumed.td, 0.025);
  EXPECT_NEAR((c.assumed.T_b_c.translation() - Eigen::Vector3d(0.12, 0.01, -1.2)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(c.assumed.T_b_c.linear().isApprox(c.T_b_c.linear(), 0.0));
  // Rotation alone: 0.5 deg more roll.
  const CameraSimConfig r = load("{T_b_c: {rpy_deg: [90.5, 0, 90]}}");
  EXPECT_NEAR(so3Log(r.T_b_c.linear().transpose() * r.assumed.T_b_c.linear()).norm(), 0.5 * kDegToRad, 1e-12);
  EXPECT_TRUE(r.assumed.T_b_c.translation().isApprox(r.T_b_c.translation(), 0.0));
}

void expectError(const std::string& yaml, const std::string& key, int line) {
  try {
    loadCameraSimConfig(YAML::Load(yaml), "scenario.yaml", "sensors.camera");
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(key), std::string::npos) << what;
    EXPECT_NE(what.find("scenario.yaml:" + std::to_string(line)), std::string::npos) << what;
  }
}

TEST(AssumedCameraCalibration, BadKeysAndValuesNameFileLineAndKey) {
  const std::string base = "width: 320\nheight: 256\nfx: 170\nfy: 169\ncx: 158\ncy: 129\n";
  expectError(base + "assumed:\n  fz: 3\n", "sensors.camera.assumed.fz", 8);
  expectError(base + "assumed:\n  width: 640\n", "sensors.camera.assumed.width", 8);  // resolution is a fact
  expectError(base + "assumed:\n  fx: -1\n", "sensors.camera.assumed.fx", 8);
  expectError(base + "assumed:\n  td_ms: 2000\n", "sensors.camera.assumed.td_ms", 8);
  expectError(base + "assumed:\n  T_b_c: {translation: [1, 2]}\n", "sensors.camera.assumed.T_b_c.translation", 8);
  expectError(base + "assumed:\n  T_b_c: {rpy: [1, 2, 3]}\n", "sensors.camera.assumed.T_b_c.rpy", 8);
  expectError(base + "assumed: 3\n", "sensors.camera.assumed", 7);
}


// The body moves east at 10 m/s: the true td (20 ms) puts the camera 0.2 m east of where td = 0 would. The
// assumed calibration differs in focal length, principal point, extrinsic (5 cm, 2 deg) and td (0 ms); the
// markers must sit where the true calibration predicts.
TEST(AssumedCameraCalibration, FramesAreRenderedWithTheTrueCalibration) {
  GVINS_REQUIRE_GL();
  const auto dir = testing::freshDir("assumed_calibration");
  auto scene = std::make_shared<Scene>(loadScene(testing::writeMarkerScene(dir).string()));
  CameraSimConfig c =
      load("{fx: 180, cx: 165, td_ms: 0, T_b_c: {translation: [0.15, 0.0, -1.2], rpy_deg: [92, 0, 90]}}");
  c.photometric.noise = false;
  c.photometric.vignetting = 0.0;
  c.photometric.responsivity = 30.0;
  CameraSimulator sim(scene, c, 1, 0);
  // T_w_b(t) such that at t = td the camera is at lookNorth(0): T_w_c = T_w_b T_b_c.
  const Eigen::Isometry3d T_w_c0 = testing::lookNorth({0, 0, 0});
  const Eigen::Vector3d v_w(0.0, 10.0, 0.0);
  const PoseFunction T_w_b = [&](TimeNs t) {
    Eigen::Isometry3d T = T_w_c0 * c.T_b_c.inverse();
    T.pretranslate(v_w * (nsToSeconds(t) - c.td));
    return T;
  };
  const std::optional<CameraFrame> frame = sim.render(0, T_w_b);
  ASSERT_TRUE(frame.has_value());
  const CameraModel truth_model(c.intrinsics), assumed_model(c.assumed.intrinsics);
  const Eigen::Isometry3d T_w_c_assumed = T_w_b(secondsToNs(c.assumed.td)) * c.assumed.T_b_c;
  int checked = 0;
  for (const Eigen::Vector3d& m : testing::markerCentres()) {
    Eigen::Vector2d uv, uv_assumed;
    if (!truth_model.project(T_w_c0.inverse() * m, &uv) || !truth_model.inImage(uv, 8.0)) continue;
    ASSERT_TRUE(assumed_model.project(T_w_c_assumed.inverse() * m, &uv_assumed));
    const Eigen::Vector2d measured = testing::centroid(*frame->image, uv, 7, 30.0);
    EXPECT_LT((measured - uv).norm(), 0.5) << "marker " << m.transpose() << " predicted " << uv.transpose();
    EXPECT_GT((measured - uv_assumed).norm(), 5.0) << "marker " << m.transpose();
    ++checked;
  }
  EXPECT_GE(checked, 15);
  EXPECT_TRUE(frame->T_w_c.isApprox(T_w_c0, 1e-9));
}

// Simulator::sensorsConfigOf (sensors.yaml and the in-process route) states the assumed calibration.
TEST(AssumedCameraCalibration, SensorsConfigStatesTheAssumedCalibration) {
  const std::string yaml = std::string(R"(
name: t
origin: {lat_deg: 30.0, lon_deg: 114.0, h_m: 10.0}
start_time: {gps_week: 2200, sow_s: 1000}
route:
  type: segments
  segments:
    - {type: straight, length_m: 20, speed_mps: 1.5}
scene: scenes/campus/scene.yaml
sensors:
  imu: {truth: {profile: adis16465}}
  camera: )") + kCamera + ", assumed: {fy: 171, cy: 131, p1: 0.001, td_ms: 15, T_b_c: {rpy_deg: [90, 1, 90]}}}\n";
  const Scenario sc = parseScenario(yaml, "t.yaml", GVINS_SOURCE_DIR);
  const SensorsConfig s = sensorsConfigOf(sc);
  ASSERT_TRUE(s.camera.has_value());
  EXPECT_EQ(s.camera->intrinsics.fx, 170.0);
  EXPECT_EQ(s.camera->intrinsics.fy, 171.0);
  EXPECT_EQ(s.camera->intrinsics.cy, 131.0);
  EXPECT_EQ(s.camera->intrinsics.p1, 0.001);
  EXPECT_DOUBLE_EQ(s.camera->td, 0.015);
  EXPECT_NEAR((s.camera->t_b_c - Eigen::Vector3d(0.1, 0, -1.2)).norm(), 0.0, 1e-15);
  const Eigen::Matrix3d R_true = rotationFromEuler(Eigen::Vector3d(90, 0, 90) * kDegToRad);
  EXPECT_NEAR(so3Log(R_true.transpose() * s.camera->q_b_c.toRotationMatrix()).norm(), 1.0 * kDegToRad, 1e-9);
}

}  // namespace
}  // namespace gvins::sim::render
