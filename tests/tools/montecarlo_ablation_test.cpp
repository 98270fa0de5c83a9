// Ablations of a Monte Carlo study change exactly what they name, in the scenario or in the run configuration.
#include <string>

#include <gtest/gtest.h>

#include "gvins/common/error.h"
#include "gvins/simulator/scenario.h"
#include "gvins/tools/montecarlo/ablation.h"

namespace gvins::tools {
namespace {

using montecarlo::StudyAblation;

const std::string kScenario = std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_outage.yaml";

TEST(MontecarloAblation, DefaultsChangeNothing) {
  const sim::Scenario original = sim::loadScenario(kScenario);
  sim::Scenario sc = original;
  montecarlo::applyAblation(StudyAblation{}, &sc);
  ASSERT_EQ(sc.gnss.outages.size(), original.gnss.outages.size());
  EXPECT_EQ(sc.imu.truth.noise.gyro_arw, original.imu.truth.noise.gyro_arw);
  EXPECT_EQ(sc.imu.assumed.noise.accel_vrw, original.imu.assumed.noise.accel_vrw);
  EXPECT_EQ(montecarlo::describeAblation(StudyAblation{}), "none");
}

TEST(MontecarloAblation, OutageScheduleReplacesTheScenarios) {
  sim::Scenario sc = sim::loadScenario(kScenario);
  ASSERT_FALSE(sc.gnss.outages.empty());
  StudyAblation a;
  a.outages = "none";
  montecarlo::applyAblation(a, &sc);
  EXPECT_TRUE(sc.gnss.outages.empty());
  a.outages = "30:10:0";
  montecarlo::applyAblation(a, &sc);
  ASSERT_EQ(sc.gnss.outages.size(), 1u);
  EXPECT_EQ(sc.gnss.outages[0].start, 30.0);
  EXPECT_EQ(sc.gnss.outages[0].length, 10.0);
  a.outages = "30:10:40";
  montecarlo::applyAblation(a, &sc);
  ASSERT_GT(sc.gnss.outages.size(), 3u);
  EXPECT_EQ(sc.gnss.outages[2].start, 110.0);
  for (const char* bad : {"30:10", "30:0:0", "30:10:5", "-1:10:0", "x", "30:10:0:1"}) {
    a.outages = bad;
    EXPECT_THROW(montecarlo::validateAblation(a, "cli"), InputError) << bad;
  }
}

TEST(MontecarloAblation, NoiseScalesTheTruthAndOptionallyTheAssumed) {
  const sim::Scenario original = sim::loadScenario(kScenario);
  sim::Scenario sc = original;
  StudyAblation a;
  a.noise_scale = 2.0;
  a.truth_noise_scale = 3.0;
  montecarlo::applyAblation(a, &sc);
  EXPECT_DOUBLE_EQ(sc.imu.truth.noise.gyro_arw, 6.0 * original.imu.truth.noise.gyro_arw);
  EXPECT_DOUBLE_EQ(sc.imu.truth.gyro_bias_rw, 6.0 * original.imu.truth.gyro_bias_rw);
  EXPECT_DOUBLE_EQ(sc.imu.truth.accel_turn_on, 6.0 * original.imu.truth.accel_turn_on);
  EXPECT_DOUBLE_EQ(sc.imu.assumed.noise.gyro_arw, 2.0 * original.imu.assumed.noise.gyro_arw);
  EXPECT_DOUBLE_EQ(sc.imu.assumed.noise.accel_bias_std, 2.0 * original.imu.assumed.noise.accel_bias_std);
  EXPECT_GT(original.imu.truth.noise.gyro_arw, 0.0);  // the checks above compared something
  a.noise_scale = 0.0;
  EXPECT_THROW(montecarlo::validateAblation(a, "cli"), InputError);
}

TEST(MontecarloAblation, ConfigurationSwitches) {
  RunConfig rc;
  rc.estimator.odometer_enabled = true;
  StudyAblation a;
  a.odometer = false;
  a.earth_rotation = false;
  a.ins_aiding = false;
  montecarlo::applyAblation(a, &rc);
  EXPECT_FALSE(rc.estimator.odometer_enabled);
  EXPECT_FALSE(rc.estimator.earth_rotation);
  EXPECT_FALSE(rc.frontend.tracker.use_ins_prediction);
  EXPECT_EQ(montecarlo::describeAblation(a), "odometer off, Earth rotation off, INS aiding of tracking off");
  // Odometer on needs one in the scenario.
  sim::Scenario sc = sim::loadScenario(kScenario);
  sc.odometer.enabled = false;
  a.odometer = true;
  EXPECT_THROW(montecarlo::applyAblation(a, &sc), InputError);
}

}  // namespace
}  // namespace gvins::tools
