// CI scenario tests (label "scenario") of the camera modes vins and gvins on scenarios/ci_camera.yaml (60 s: 20 s
// static, 45 m along the rendered campus avenue at up to 3 m/s, 12 s static; RTK fixed, ADIS16465-class IMU,
// 10 Hz 640x512 camera): simulated and rendered in-process, configured by the one route (runConfigForDataset +
// applyMode), scored by the metrics library (tools::runGinsScenario). Bounds: the stored distributions
// scenarios/bounds/ci_camera.gvins.yaml and ci_camera.vins.yaml (seeds 1..10, worst × 1.5; this test runs seed 11).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "gvins/common/error.h"
#include "gvins/common/measurement_stream.h"
#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "require_gl.h"
#include "stored_bounds.h"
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

/// The rendered run without the measurements of type M stamped within (from_s, to_s) after the first one.
template <typename M>
std::vector<Measurement> withoutWithin(double from_s, double to_s) {
  const TimeNs t_start = measurementTime(rendered().measurements.front());
  std::vector<Measurement> kept;
  for (const Measurement& m : rendered().measurements) {
    const double t = nsToSeconds(measurementTime(m) - t_start);
    if (std::holds_alternative<M>(m) && t > from_s && t < to_s) continue;
    kept.push_back(m);
  }
  return kept;
}

tools::GinsSeedFigures runMode(const std::string& mode, const tools::GinsConfigAdjust& adjust = {},
                               const std::vector<Measurement>* measurements = nullptr) {
  VectorStream stream(measurements != nullptr ? *measurements : rendered().measurements);
  return tools::runGinsScenario(*rendered().sim, stream, adjust, 0.0, mode);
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

TEST(CameraCiScenario, GvinsFusesTheCameraAndMeetsBoundsFromSeedDistribution) {
  GVINS_REQUIRE_GL();
  const tools::GinsSeedFigures f = runMode("gvins");
  expectRunningWithTheCamera(f);
  testing_bounds::expectWithinStoredBounds(f, "ci_camera.yaml", "gvins");
}

// A fix within gnss.node_min_spacing_s (25 ms) of a keyframe goes to that keyframe, moved along the velocity (σ ×
// 1.2), as IC-GVINS attaches it, instead of a node of its own milliseconds from the keyframe (a near-rigid pair
// whose marginalization loses the weak directions to rounding). The frames lie on the 0.1 s grid, so with td near
// 0 a keyframe often falls on a second: before, it found the second's node there and was dropped (1 on this seed).
TEST(CameraCiScenario, GvinsAttachesAFixToAKeyframeWithinTheSpacingInsteadOfANodeMillisecondsAway) {
  GVINS_REQUIRE_GL();
  const tools::GinsSeedFigures f = runMode("gvins");
  EXPECT_EQ(f.run.counters.keyframes_dropped, 0);
  EXPECT_GT(f.run.counters.gnss_attached, 0);
  const TimeNs spacing = secondsToNs(0.025);
  int attached = 0, seconds = 0;
  for (size_t i = 0; i < f.run.stats.size(); ++i) {
    const OptimizationStats& s = f.run.stats[i];
    if (!s.gnss_second) continue;
    ++seconds;
    EXPECT_EQ(*s.gnss_second % kNsPerSecond, 0) << "optimization " << i;  // the epoch is an integer second
    if (s.t == *s.gnss_second) continue;  // the second's own node
    ++attached;
    EXPECT_LT(std::abs(s.t - *s.gnss_second), spacing) << "optimization " << i;
  }
  // The counter also holds fixes given to a keyframe exactly at their second.
  EXPECT_GT(attached, 0);
  EXPECT_LE(attached, f.run.counters.gnss_attached);
  // Every second of the output has its optimization, with or without a fix.
  ASSERT_FALSE(f.run.trajectory.empty());
  const double span_s = nsToSeconds(f.run.trajectory.back().t - f.run.trajectory.front().t);
  EXPECT_GE(seconds, static_cast<int>(span_s) - 1);
}

// The first fix after seconds without one can carry a large correction, so it does not wait the 25 ms for a
// keyframe to attach to: it goes at once, to a keyframe just before its second or to a node at the second, and no
// camera node follows within the spacing (it would make the near-rigid pair). Here the five fixes before 43 s
// (moving) are taken out of the same run: 13 ms after that second comes a frame that became a node before (a 13 ms
// pair; with the look-ahead as well), now dropped.
TEST(CameraCiScenario, GvinsTheFirstFixAfterAGapIsUsedAtOnceAndNoNodeFollowsWithinTheSpacing) {
  GVINS_REQUIRE_GL();
  const std::vector<Measurement> gap = withoutWithin<GnssFix>(37.5, 42.5);
  const tools::GinsSeedFigures f = runMode("gvins", {}, &gap);
  const TimeNs t_start = measurementTime(rendered().measurements.front());
  EXPECT_EQ(f.run.status, GinsStatus::kRunning);
  // t_start is the first IMU sample, just after the scenario's start second: the first fix after the gap.
  const TimeNs first_after = (t_start / kNsPerSecond + 43) * kNsPerSecond;
  const TimeNs spacing = secondsToNs(0.025);
  bool found = false;
  for (size_t i = 0; i < f.run.stats.size(); ++i) {
    const OptimizationStats& s = f.run.stats[i];
    if (!s.gnss_second || *s.gnss_second != first_after) continue;
    found = true;
    EXPECT_LE(s.t, first_after);  // at the second or at a keyframe before it: not looked ahead for
    EXPECT_GT(s.t, first_after - spacing);
    ASSERT_LT(i + 1, f.run.stats.size());
    EXPECT_GE(f.run.stats[i + 1].t - s.t, spacing);  // the next node is not milliseconds after it
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(f.run.counters.keyframes_dropped, 1);
}

// Mode vins: GNSS for the first 5 s after initialization, then camera + IMU; scored after a position + yaw
// alignment, as the paper scores IC-VINS. Wide on this straight 45 m route: the online extrinsic and td estimation
// absorbs drift (doc/visual_estimator.md).
TEST(CameraCiScenario, VinsLeavesGnssAfterFiveSecondsAndMeetsBoundsFromSeedDistribution) {
  GVINS_REQUIRE_GL();
  const tools::GinsSeedFigures f = runMode("vins");
  expectRunningWithTheCamera(f);
  // GNSS only at the start: the fixes after the first 5 s reached the estimator and were left out.
  EXPECT_GT(f.run.counters.gnss_unused_vins, 20);
  EXPECT_LT(f.run.counters.gnss_used, 20);
  // Those 5 s run from the initialization (the epoch that gave the heading, where the output starts), not from
  // the window's first node: from rest that node is the last static epoch, seconds earlier, and the period
  // then ended before the vehicle had moved far enough to pin the heading. The newest fix used is the last
  // optimization that brought one more GNSS factor into the window.
  ASSERT_FALSE(f.run.trajectory.empty());
  TimeNs last_fix = 0;
  for (size_t i = 1; i < f.run.stats.size(); ++i)
    if (f.run.stats[i].gnss_factors > f.run.stats[i - 1].gnss_factors) last_fix = f.run.stats[i].t;
  EXPECT_GE(nsToSeconds(last_fix - f.run.trajectory.front().t), 4.5);
  testing_bounds::expectWithinStoredBounds(f, "ci_camera.yaml", "vins");
}

// Mode vins's covariance covers its error (issue #12, consistency): without GNSS the window has unobservable
// directions, and a GNSS second without a fix a few milliseconds from a keyframe (frames on the 0.1 s grid, td
// a few ms) made the marginalization invent information along them (rounding against the near-rigid 4 ms
// preintegration): this seed's mean position NEES was 41.9, its σ 5x too small. Such seconds get no node
// (gnss.node_min_spacing_s; 25 ms in session 17: mean NEES 1.13, ideal 3).
TEST(CameraCiScenario, VinsCovarianceCoversItsErrorWithoutNodesCrowdingTheKeyframes) {
  GVINS_REQUIRE_GL();
  const tools::GinsSeedFigures f =
      runMode("vins", [](tools::RunConfig& rc) { rc.estimator.compute_covariance = true; });
  EXPECT_GT(f.run.counters.second_nodes_skipped, 0);  // a second next to a camera node went without a node
  ASSERT_GT(f.nees_pos.size(), 50u);
  double sum = 0.0;
  for (double n : f.nees_pos) sum += n;
  // The upper 95 % bound of the mean of 10 runs' χ²(3) (1.68..4.70) taken for this one run's mean over its nodes.
  EXPECT_LT(sum / static_cast<double>(f.nees_pos.size()), 4.70);
}

// With gnss.node_min_spacing_s at 0.49 s (opt-in; doc/visual_estimator.md "Seconds the camera covers") the
// camera's keyframes and observation frames (at most ~0.5 s apart) cover every second while frames arrive: a second
// without a fix (here every one after mode vins's 5 s of GNSS) gets no node of its own, and the window holds camera
// nodes only (with the default 25 ms, 23 such nodes are made on this seed). When the frames stop, the seconds get
// their nodes again, so the IMU intervals stay bounded through a camera outage.
TEST(CameraCiScenario, VinsSecondsGetNodesOnlyWhereTheCameraGivesNoneWithTheWideSpacing) {
  GVINS_REQUIRE_GL();
  const tools::GinsConfigAdjust wide = [](tools::RunConfig& rc) { rc.estimator.node_min_spacing_s = 0.49; };
  const tools::GinsSeedFigures covered = runMode("vins", wide);
  EXPECT_EQ(covered.run.counters.nodes_without_gnss, 0);
  EXPECT_GT(covered.run.counters.second_nodes_skipped, 20);
  // The same run with the frames of 35..41 s (moving, after the GNSS period) taken out.
  const std::vector<Measurement> outage = withoutWithin<ImageFrame>(35.0, 41.0);
  const tools::GinsSeedFigures dark = runMode("vins", wide, &outage);
  EXPECT_EQ(dark.run.status, GinsStatus::kRunning);
  EXPECT_GE(dark.run.counters.nodes_without_gnss, 4);  // the seconds 36..40 at least, minus the edges
  EXPECT_LE(dark.run.counters.nodes_without_gnss, 7);
}

}  // namespace
}  // namespace gvins
