// CI scenario tests (label "scenario") of the camera modes vins and gvins on scenarios/ci_camera.yaml (60 s: 20 s
// static, 45 m along the rendered campus avenue at up to 3 m/s, 12 s static; RTK fixed, ADIS16465-class IMU,
// 10 Hz 640x512 camera): simulated and rendered in-process, configured by the one route (runConfigForDataset +
// applyMode), scored by the metrics library (tools::runGinsScenario). Bounds: the worst of seeds 1..10 measured
// with `gvins_gins_figures scenarios/ci_camera.yaml --seeds 1:10 --mode gvins` (doc/visual_estimator.md) × 1.5.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "gvins/common/error.h"
#include "gvins/common/measurement_stream.h"
#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "require_gl.h"
#include "gvins/tools/gins_scenario.h"

namespace gvins {
namespace {

sim::Scenario ciCamera(uint64_t seed) {
  sim::Scenario sc = sim::loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_camera.yaml", GVINS_SOURCE_DIR);
  sc.seed = seed;
  return sc;
}

/// ci_camera seed 11, simulated and rendered once for every test of this file (the modes differ in the estimator).
struct Rendered {
  std::unique_ptr<sim::Simulator> sim;
  std::vector<Measurement> measurements;
};

const Rendered& rendered() {
  static const Rendered r = [] {
    Rendered x;
    x.sim = std::make_unique<sim::Simulator>(ciCamera(11));
    sim::CameraMeasurementStream stream(*x.sim);
    x.measurements = drainStream(stream);
    return x;
  }();
  return r;
}

tools::GinsSeedFigures runMode(const std::string& mode) {
  VectorStream stream(rendered().measurements);
  return tools::runGinsScenario(*rendered().sim, stream, {}, 0.0, mode);
}

/// The run covers the data and the camera took part: keyframes became nodes, landmarks and reprojection factors
/// reached the window, and the chi-square step removed a minority of them (a rendered scene with parked cars and
/// depth edges, not a majority).
void expectRunningWithTheCamera(const tools::GinsSeedFigures& f) {
  EXPECT_EQ(f.run.status, GinsStatus::kRunning);
  EXPECT_GT(f.run.trajectory.size(), 600u);
  EXPECT_GT(f.run.counters.keyframes, 20);
  int max_landmarks = 0, factors = 0, rejected = 0;
  for (const OptimizationStats& s : f.run.stats) {
    max_landmarks = std::max(max_landmarks, s.landmarks);
    factors += s.visual_factors;
    rejected += s.visual_rejected_chi2;
  }
  EXPECT_GT(max_landmarks, 40);
  EXPECT_GT(factors, 1000);
  EXPECT_LT(rejected, factors / 5);
}

// Seeds 1..10, mode gvins: horizontal RMS 0.0079..0.0142 m (median 0.0094), roll/pitch RMS 0.011..0.068 deg, yaw
// RMS 0.062..0.190 deg (median 0.125; mode gins on the same seeds before the camera: 0.104..0.387, median 0.190).
constexpr double kHorizBound = 0.022;      // m
constexpr double kRollPitchBound = 0.105;  // deg
constexpr double kYawBound = 0.29;         // deg

TEST(CameraCiScenario, GvinsFusesTheCameraAndMeetsBoundsFromSeedDistribution) {
  GVINS_REQUIRE_GL();
  const tools::GinsSeedFigures f = runMode("gvins");
  expectRunningWithTheCamera(f);
  EXPECT_LT(f.horiz_rms_m, kHorizBound);
  EXPECT_LT(f.roll_rms_deg, kRollPitchBound);
  EXPECT_LT(f.pitch_rms_deg, kRollPitchBound);
  EXPECT_LT(f.yaw_rms_deg, kYawBound);
}

// Seeds 1..10, mode vins (GNSS for the first 5 s after initialization, then camera + IMU; scored after a position
// + yaw alignment, as the paper scores IC-VINS): ATE 0.068..0.928 m (median 0.397), ARE 0.220..0.361 deg (median
// 0.309), unaligned horizontal RMS 0.31..1.65 m (median 0.68) over 45 m. Wide: on this straight route the online
// extrinsic and td estimation absorbs drift (held at sensors.yaml: ATE 0.18..0.57 m, median 0.26;
// doc/visual_estimator.md).
constexpr double kVinsAteBound = 1.39;    // m, posyaw-aligned
constexpr double kVinsAreBound = 0.54;    // deg
constexpr double kVinsHorizBound = 2.5;   // m, unaligned (the w frame and heading from the first 5 s of GNSS)

TEST(CameraCiScenario, VinsLeavesGnssAfterFiveSecondsAndMeetsBoundsFromSeedDistribution) {
  GVINS_REQUIRE_GL();
  const tools::GinsSeedFigures f = runMode("vins");
  expectRunningWithTheCamera(f);
  // GNSS only at the start: the fixes after the first 5 s reached the estimator and were left out.
  EXPECT_GT(f.run.counters.gnss_unused_vins, 20);
  EXPECT_LT(f.run.counters.gnss_used, 20);
  EXPECT_LT(f.ate_m, kVinsAteBound);
  EXPECT_LT(f.are_deg, kVinsAreBound);
  EXPECT_LT(f.horiz_rms_m, kVinsHorizBound);
}

}  // namespace
}  // namespace gvins
