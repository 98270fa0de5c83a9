// CI scenario tests (label "scenario") of the INS-aided visual front-end on rendered scenarios: each
// simulates the scenario, runs the GNSS/INS estimator in-process on its IMU + GNSS, renders the frames and feeds
// them to the front-end with the INS pose prior at image time + td (tools/frontend_scenario.h). The bounds are the
// measured figures of gvins_frontend_figures (doc/frontend_figures.md) with a margin; where the measured figure
// falls short of the wanted one (paper Fig. 11: > 40 landmarks in every keyframe; 95 % of the features on moving
// objects rejected), the comment at the assertion says by how much and doc/frontend_figures.md gives the cause.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "gvins/common/error.h"
#include "gvins/simulator/scenario.h"
#include "require_gl.h"
#include "gvins/tools/frontend_scenario.h"

namespace gvins {
namespace {

sim::Scenario scenario(const std::string& name) {
  return sim::loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/" + name, GVINS_SOURCE_DIR);
}


tools::FrontendScenarioOptions aidedOnly() {
  tools::FrontendScenarioOptions o;
  o.variants = {tools::defaultFrontendVariants().front()};
  return o;
}

// --- Speed bumps (paper Fig. 11). Measured (seed 1): aided landmarks per keyframe min 34, mean 55.7 over 78
// keyframes, no reset; unaided min 24, mean 52.3; truth poses min 27, mean 61.6. INS prior RMS 0.023 m, 0.71 deg.
tools::FrontendScenarioFigures runBumps() {
  return tools::runFrontendScenario(scenario("bumps_camera.yaml"), {});
}

/// Landmarks in the latest keyframe: the q-quantile over the keyframes that count for landmarks_min.
int keyframeLandmarksPercentile(const tools::FrontendVariantFigures& v, double q) {
  // The same keyframes as landmarks_min: posed ones after the warm-up.
  const int warmup = tools::FrontendScenarioOptions{}.warmup_keyframes;
  std::vector<int> n;
  int posed = 0;
  for (const tools::FrontendFrameRecord& r : v.frames)
    if (r.keyframe && r.has_pose && ++posed > warmup) n.push_back(r.landmarks);
  if (n.empty()) return 0;
  std::sort(n.begin(), n.end());
  return n[static_cast<size_t>(q * static_cast<double>(n.size()))];
}

void printBumps(const tools::FrontendScenarioFigures& f) {
  for (const tools::FrontendVariantFigures& v : f.variants)
    std::printf("[bumps_camera] %-8s %d keyframes, landmarks per keyframe min %d p10 %d mean %.1f, resets %d\n",
                v.name.c_str(), v.landmark_keyframes, v.landmarks_min, keyframeLandmarksPercentile(v, 0.10),
                v.landmarks_mean, v.resets);
}

TEST(FrontendScenario, BumpsAidedKeepsLandmarks) {
  GVINS_REQUIRE_GL();
  const tools::FrontendScenarioFigures f = runBumps();
  printBumps(f);
  ASSERT_EQ(f.variants.size(), 2u);
  const tools::FrontendVariantFigures& aided = f.variants[0];
  EXPECT_GT(f.frames, 400);
  EXPECT_LT(f.prior_position_rms_m, 0.1);     // the pose prior is the real INS, not the truth
  EXPECT_LT(f.prior_attitude_rms_deg, 1.5);
  EXPECT_GT(aided.landmark_keyframes, 60);
  EXPECT_EQ(aided.resets, 0);
  // The minimum over ~70 keyframes is a noisy statistic: over seeds 1-5 it measured 29, 31, 26, 33, 22 (seed 1
  // gave 34 before the GNSS/INS started at the last static epoch), while the 10th percentile measured 43, 43, 41,
  // 40, 41 and the mean 55.7, 55.6, 56.4, 55.3, 53.8. This test runs seed 1. Paper Fig. 11 has > 40 in every
  // keyframe; not met here, doc/frontend_figures.md gives the cause (feature lifetime, not the prior).
  EXPECT_GE(aided.landmarks_min, 25);
  EXPECT_GE(keyframeLandmarksPercentile(aided, 0.10), 36);
  EXPECT_GT(aided.landmarks_mean, 50.0);      // measured 55.7
}

// --- Degenerated scenes: repetitive corridor, tunnel entry (dark, auto-exposure), 1 s of black frames inside the
// tunnel (no features: tracking must reset and recover), exit into the open. Measured (seed 1): resets 2 (the
// first black frame and the exit's over-exposed frames), 192 features at the first frame after the black ones and
// 49 landmarks 0.2 s later; tunnel (x 165..255 m, black frames left out) 133 features per frame; exit (x >= 270 m) 92.
TEST(FrontendScenario, TunnelResetsCleanlyAndRecovers) {
  GVINS_REQUIRE_GL();
  const tools::FrontendScenarioFigures f = tools::runFrontendScenario(scenario("tunnel_camera.yaml"), aidedOnly());
  ASSERT_EQ(f.variants.size(), 1u);
  const tools::FrontendVariantFigures& v = f.variants[0];
  EXPECT_GT(f.frames, 400);
  int black = 0, black_with_features = 0, posed_tunnel = 0, posed_exit = 0;
  double tunnel_features = 0.0, exit_features = 0.0;
  double black_end_s = -1.0;
  int after_black_features = -1, after_black_landmarks = 0;
  bool reset_at_black = false;
  for (const tools::FrontendFrameRecord& r : v.frames) {
    if (r.black) {
      ++black;
      black_with_features += r.features > 0;
      reset_at_black |= r.reset;
      black_end_s = r.time_s;
      continue;
    }
    if (black_end_s > 0.0 && after_black_features < 0) after_black_features = r.features;
    if (black_end_s > 0.0 && r.time_s <= black_end_s + 0.5)
      after_black_landmarks = std::max(after_black_landmarks, r.landmarks);
    if (!r.has_pose) continue;
    if (r.north_m >= 165.0 && r.north_m < 255.0) {
      ++posed_tunnel;
      tunnel_features += r.features;
    } else if (r.north_m >= 270.0) {
      ++posed_exit;
      exit_features += r.features;
    }
  }
  std::printf("[tunnel_camera] resets %d, black frames %d, features after them %d, landmarks within 0.5 s %d, "
              "features per frame in the tunnel %.1f, after the exit %.1f\n",
              v.resets, black, after_black_features, after_black_landmarks,
              tunnel_features / std::max(1, posed_tunnel), exit_features / std::max(1, posed_exit));
  EXPECT_EQ(black, 10);
  EXPECT_EQ(black_with_features, 0);
  EXPECT_TRUE(reset_at_black);
  EXPECT_GE(v.resets, 1);
  EXPECT_GT(after_black_features, 150);   // re-detected at once
  EXPECT_GT(after_black_landmarks, 30);   // and triangulated again within 0.5 s
  ASSERT_GT(posed_tunnel, 100);
  ASSERT_GT(posed_exit, 100);
  EXPECT_GT(tunnel_features / posed_tunnel, 100.0);
  EXPECT_GT(exit_features / posed_exit, 70.0);
}

// --- Moving objects in heavy traffic. Measured (seed 1): 125 features born on moving objects, 11 triangulated:
// 91.2 % rejected (short of 95 %); with truth poses 90.9 %. Static: 841 of 1044 candidates triangulated.
tools::FrontendScenarioFigures runTraffic() {
  return tools::runFrontendScenario(scenario("campus_traffic_camera.yaml"), aidedOnly());
}

double movingRejected(const tools::FrontendVariantFigures& v) {
  return 1.0 - static_cast<double>(v.moving_triangulated) / std::max(1, v.moving_born);
}

TEST(FrontendScenario, TrafficMovingObjectFeaturesRejected) {
  GVINS_REQUIRE_GL();
  const tools::FrontendScenarioFigures f = runTraffic();
  const tools::FrontendVariantFigures& v = f.variants.at(0);
  std::printf("[campus_traffic_camera] moving born %d, seen in >= 2 keyframes %d, triangulated %d: %.1f %% rejected; "
              "static triangulated %d of %d candidates\n",
              v.moving_born, v.moving_candidates, v.moving_triangulated, 100.0 * movingRejected(v),
              v.static_triangulated, v.static_candidates);
  EXPECT_GT(v.moving_born, 80);
  // Measured 0.904 (0.912 before the GNSS/INS start change), short of 0.95: the triangulated ones are on
  // vehicles moving along the camera's line of travel, which a monocular camera cannot tell from static points.
  EXPECT_GE(movingRejected(v), 0.88);
  EXPECT_GT(v.static_triangulated, 0.7 * v.static_candidates);
}

}  // namespace
}  // namespace gvins
