// Speed variation on the straights of a segments route (route.speed_variation, RouteSpeedVariation): the speed
// varies by about the configured fraction within the route's limits, while the distance, the end time and the path
// stay those of the constant-speed route; the variation is fixed by the world seed; bad values are named errors.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "gvins/common/error.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/truth_trajectory.h"

namespace gvins::sim {
namespace {

// 300 m straight at 1.5 m/s, a 90° arc, 100 m straight: 270 s of driving.
std::string routeText(const std::string& variation, int seed) {
  return "name: t\n"
         "origin: {lat_deg: 30.0, lon_deg: 114.0, h_m: 10.0}\n"
         "start_time: {gps_week: 2200, sow_s: 1000}\n"
         "seeds: {scenario: " + std::to_string(seed) + "}\n"
         "route:\n"
         "  type: segments\n"
         "  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5}\n" +
         variation +
         "  segments:\n"
         "    - {type: straight, length_m: 300, speed_mps: 1.5}\n"
         "    - {type: arc, radius_m: 10, angle_deg: 90, speed_mps: 1.5}\n"
         "    - {type: straight, length_m: 100, speed_mps: 1.5}\n"
         "sensors:\n"
         "  imu: {truth: {profile: adis16465}}\n";
}

Scenario route(const std::string& variation, int seed = 1) {
  return parseScenario(routeText(variation, seed), "route.yaml");
}

constexpr const char* kTenPercent = "  speed_variation: {fraction: 0.1, period_s: 20}\n";

TEST(RouteSpeedVariation, SpeedVariesWithinTheLimitsWhileDistanceEndAndPathStay) {
  const TruthTrajectory constant(route(""));
  const TruthTrajectory varied(route(kTenPercent));
  // No cycle adds distance: the same length, the same end time, the same end point.
  EXPECT_NEAR(varied.totalDistance(), constant.totalDistance(), 1e-6);
  EXPECT_NEAR(varied.duration(), constant.duration(), 1e-9);
  const TruthState end_c = constant.at(constant.duration());
  const TruthState end_v = varied.at(varied.duration());
  EXPECT_LT((end_v.p_w - end_c.p_w).norm(), 1e-5);
  // Along the first straight's cruise (after the start's rise to 1.5 m/s), the speed varies by about the fraction
  // (amplitudes uniform in [5, 10] %, a square-like wave: relative std 4-10 %) and stays within the limits.
  double sum = 0.0, sum2 = 0.0, max_accel = 0.0, max_dev = 0.0;
  int n = 0;
  for (double t = 40.0; t < 220.0; t += 0.05) {
    const TruthState c = constant.at(t, true);
    const TruthState v = varied.at(t, true);
    if (std::abs(c.v_w.norm() - 1.5) > 1e-9) continue;  // cruise of the constant route only
    const double speed = v.v_w.norm();
    sum += speed;
    sum2 += speed * speed;
    ++n;
    max_accel = std::max(max_accel, v.a_w.head<2>().norm());
    max_dev = std::max(max_dev, std::abs(speed / 1.5 - 1.0));
  }
  ASSERT_GT(n, 1000);
  const double mean = sum / n;
  const double rel_std = std::sqrt(std::max(0.0, sum2 / n - mean * mean)) / 1.5;
  EXPECT_GT(rel_std, 0.04);
  EXPECT_LT(rel_std, 0.10);
  EXPECT_LE(max_dev, 0.1 + 1e-9);
  EXPECT_LE(max_accel, 0.5 + 1e-6);
  // Where the constant route holds its speed, it is still at 1.5 m/s: the variation is opt-in.
  EXPECT_NEAR(constant.at(100.0).v_w.norm(), 1.5, 1e-9);
}

TEST(RouteSpeedVariation, TheWorldSeedFixesIt) {
  const TruthTrajectory a(route(kTenPercent, 1));
  const TruthTrajectory b(route(kTenPercent, 1));
  const TruthTrajectory c(route(kTenPercent, 2));
  double max_ab = 0.0, max_ac = 0.0;
  for (double t = 40.0; t < 220.0; t += 0.5) {
    max_ab = std::max(max_ab, std::abs(a.at(t).v_w.norm() - b.at(t).v_w.norm()));
    max_ac = std::max(max_ac, std::abs(a.at(t).v_w.norm() - c.at(t).v_w.norm()));
  }
  EXPECT_EQ(max_ab, 0.0);
  EXPECT_GT(max_ac, 0.01);
}

TEST(RouteSpeedVariation, BadValuesAreNamedErrors) {
  for (const auto& [variation, key] :
       {std::pair<std::string, std::string>{"  speed_variation: {fraction: 0.8}\n", "route.speed_variation.fraction"},
        {"  speed_variation: {fraction: 0.1, period_s: 1}\n", "route.speed_variation.period_s"},
        {"  speed_variation: {fraction: 0.1, wobble: 2}\n", "wobble"}}) {
    try {
      parseScenario(routeText(variation, 1), "bad.yaml");
      ADD_FAILURE() << "no error for " << variation;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace gvins::sim
