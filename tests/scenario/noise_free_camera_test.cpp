// The whole camera chain without noise (issue #12 "Noise-free simulated camera run: errors at the numerical floor"):
// scenarios/ci_camera.yaml with an ideal IMU, GNSS fixes of 0.1 mm, no odometer, and perfect tracking (the
// front-end's tracked pixels replaced by the renderer's truth, tools/track_truth_oracle.h). What is left of the
// error is the chain's own: the renderer's camera geometry against the estimator's camera model, the frame and IMU
// time stamps, the preintegration, the observation-frame merges and the marginalization. Any inconsistency
// between the simulator and the estimator (a sign, a frame, a half-sample time shift) shows here as centimetres.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/gins_scenario.h"
#include "gvins/tools/track_truth_oracle.h"
#include "require_gl.h"

namespace gvins {
namespace {

sim::Scenario noiseFreeCiCamera() {
  sim::Scenario sc = sim::loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_camera.yaml", GVINS_SOURCE_DIR);
  sc.seed = 11;
  sc.imu.truth = sim::imuProfile("ideal");
  sc.gnss.fixed = {1e-4, 1e-4, 0.0, 0.0, 60.0};
  sc.odometer.enabled = false;
  return sc;
}

tools::GinsSeedFigures runPerfectlyTracked(const std::string& mode) {
  const sim::Scenario sc = noiseFreeCiCamera();
  const sim::Simulator simulator(sc);
  sim::render::CameraSimConfig camera = sim::scenarioCameraConfig(sc);
  camera.output_depth = true;
  sim::CameraMeasurementStream frames(simulator, camera);
  tools::TrackTruthOracle oracle(frames);
  tools::GinsSeedFigures f = tools::runGinsScenario(simulator, oracle, {}, 0.0, mode, std::nullopt, &oracle);
  EXPECT_GT(oracle.bornKnown(), 1000) << "the oracle knew too few features: nothing was tested";
  return f;
}

/// The error bounds of one noise-free run: ATE (m, after the mode's alignment), largest unaligned position error
/// (m), ARE (deg) and the final td error (ms).
void expectOnTheTruth(const tools::GinsSeedFigures& f, double ate_m, double max_m, double are_deg, double td_ms) {
  EXPECT_EQ(f.run.status, GinsStatus::kRunning);
  EXPECT_LT(f.ate_m, ate_m);
  EXPECT_LT(f.max_position_error_m, max_m);
  EXPECT_LT(f.are_deg, are_deg);
  ASSERT_FALSE(f.td_error_ms.empty());
  EXPECT_LT(std::abs(f.td_error_ms.back()), td_ms);
}

// Measured (seed 11): ATE 0.2 mm, largest error 1 mm, td 0.02 ms off.
TEST(NoiseFreeCameraRun, GvinsStaysOnTheTruthToTheMillimetre) {
  GVINS_REQUIRE_GL();
  const tools::GinsSeedFigures f = runPerfectlyTracked("gvins");
  expectOnTheTruth(f, 0.001, 0.003, 0.01, 0.2);
  ASSERT_FALSE(f.extrinsic_translation_error_m.empty());
  EXPECT_LT(f.extrinsic_translation_error_m.back(), 0.002);
}

// IC-VINS: GNSS for the first 5 s only, then the camera and the ideal IMU alone (scored after posyaw alignment).
// Measured (seed 11): ATE 6.1 mm, largest error 13 mm, ARE 0.003°, td 0.05 ms off; with the calibration held at the
// truth ATE 2.7 mm. Driving straight, an along-track shift of every camera is a td change plus a shift of the
// landmarks, which the free calibration takes up a little. Before the stillness test used a quantile
// (GinsConfig::zupt_still_quantile) a false zero-velocity update at the final deceleration moved this run by 20 cm
// (ATE 4.4 cm).
TEST(NoiseFreeCameraRun, VinsStaysOnTheTruthToTheCentimetre) {
  GVINS_REQUIRE_GL();
  expectOnTheTruth(runPerfectlyTracked("vins"), 0.01, 0.03, 0.01, 0.2);
}

}  // namespace
}  // namespace gvins
