// CI scenario test (label "scenario") of the online camera calibration: scenarios/ci_camera_calibration.yaml is
// ci_camera with sensors.yaml off the true calibration (the one the frames are rendered with) by 2 cm, 0.5 deg and
// 5 ms (sensors.camera.assumed). Modes gvins and vins, seed 11 (outside the stored distributions' seeds 1..10). The
// estimator starts from the assumed values, holds them until the window is full, then estimates T_b_c and td; the final
// calibration errors (extrinsic_translation_error_m, extrinsic_rotation_error_deg, td_abs_error_ms) are metrics of
// the stored distribution (scenarios/bounds/ci_camera_calibration.MODE.yaml) and bounded by it like the accuracy.
// What the distribution says about discovery (doc/visual_estimator.md, "Online calibration"): the rotation error
// shrinks; on this straight route at constant heading the translation is not observable and td is not either.
#include <gtest/gtest.h>

#include <string>

#include "gvins/common/rotation.h"
#include "gvins/common/units.h"
#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/scenario.h"
#include "gvins/tools/gins_scenario.h"
#include "require_gl.h"
#include "stored_bounds.h"

namespace gvins {
namespace {

constexpr const char* kFile = "ci_camera_calibration.yaml";

void expectCalibrationDiscovered(const std::string& mode) {
  sim::Scenario sc = sim::loadScenario(testing_bounds::scenarioPath(kFile), GVINS_SOURCE_DIR);
  sc.seed = 11;
  const sim::render::CameraSimConfig cam = sim::render::loadCameraSimConfig(sc.camera, sc.file, "sensors.camera");
  // The injected error, from the scenario (assumed minus true).
  const double injected_t = (cam.assumed.T_b_c.translation() - cam.T_b_c.translation()).norm();
  const double injected_r = so3Log(cam.T_b_c.linear().transpose() * cam.assumed.T_b_c.linear()).norm() / kDegToRad;
  const double injected_td = (cam.assumed.td - cam.td) / kMilliSecond;
  ASSERT_GT(injected_t, 0.019);
  ASSERT_GT(injected_r, 0.49);
  ASSERT_NEAR(injected_td, 5.0, 1e-9);

  const tools::GinsSeedFigures f = tools::runGinsScenario(sc, {}, 0.0, mode);
  ASSERT_TRUE(f.run.failure.empty()) << f.run.failure;
  EXPECT_EQ(f.run.status, GinsStatus::kRunning);
  ASSERT_FALSE(f.calibration_time_s.empty());
  // Until the release the estimator holds what sensors.yaml states: the scoring sees exactly the injected error.
  size_t held = 0;
  while (held < f.calibration_estimated.size() && !f.calibration_estimated[held]) ++held;
  ASSERT_GT(held, 0u);
  ASSERT_LT(held, f.calibration_estimated.size()) << "the calibration was never released";
  for (size_t i = 0; i < held; ++i) {
    EXPECT_NEAR(f.extrinsic_translation_error_m[i], injected_t, 1e-9);
    EXPECT_NEAR(f.extrinsic_rotation_error_deg[i], injected_r, 1e-7);
    EXPECT_NEAR(f.td_error_ms[i], injected_td, 1e-6);
  }
  // The stored distribution bounds the final calibration errors too (worst of seeds 1..10 x 1.5). The rotation is
  // discovered: its final error lies below the injected one on every stored seed, and on this one.
  const tools::StoredBounds b = testing_bounds::storedBounds(kFile, mode);
  ASSERT_EQ(b.values.count("extrinsic_rotation_error_deg"), 1u);
  for (double v : b.values.at("extrinsic_rotation_error_deg")) EXPECT_LT(v, injected_r);
  EXPECT_LT(f.extrinsic_rotation_error_deg.back(), injected_r);
  testing_bounds::expectWithinStoredBounds(f, kFile, mode);
}

TEST(CameraCalibrationScenario, StartsFromTheAssumedCalibrationAndMeetsTheStoredBounds) {
  GVINS_REQUIRE_GL();
  expectCalibrationDiscovered("gvins");
}

// Without GNSS after its first 5 s the window has to find the calibration from the camera and the IMU alone (none
// of seeds 1..10 diverges since session 18; one did before).
TEST(CameraCalibrationScenario, VinsStartsFromTheAssumedCalibrationAndMeetsTheStoredBounds) {
  GVINS_REQUIRE_GL();
  expectCalibrationDiscovered("vins");
}

}  // namespace
}  // namespace gvins
