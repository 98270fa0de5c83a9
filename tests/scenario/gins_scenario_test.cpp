// CI scenario test (label "scenario"): scenarios/ci_gins.yaml (96 s, static start, RTK fixed, ADIS16465-class
// IMU, wheel odometer) through the GNSS/INS estimator in-process, configured by the one route
// (runConfigForDataset on the simulator's sensors.yaml, so the odometer is used) and scored by the metrics library
// of `gvins eval`. The bounds are the stored distribution scenarios/bounds/ci_gins.gins.yaml (seeds 1..10, worst
// seed × 1.5; tools/regenerate_bounds.sh); the test runs seeds outside it.
#include <gtest/gtest.h>

#include "gvins/simulator/scenario.h"
#include "gvins/tools/gins_scenario.h"
#include "stored_bounds.h"

namespace gvins {
namespace {

sim::Scenario ciScenario(uint64_t seed) {
  sim::Scenario sc = sim::loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml", GVINS_SOURCE_DIR);
  sc.seed = seed;
  return sc;
}

class GinsCiScenario : public ::testing::TestWithParam<int> {};

TEST_P(GinsCiScenario, MeetsBoundsFromSeedDistribution) {
  const sim::Scenario sc = ciScenario(static_cast<uint64_t>(GetParam()));
  const tools::GinsSeedFigures f = tools::runGinsScenario(sc);
  EXPECT_EQ(f.run.status, GinsStatus::kRunning);
  EXPECT_GT(f.run.trajectory.size(), 1000u);
  testing_bounds::expectWithinStoredBounds(f, "ci_gins.yaml", "gins");
}

INSTANTIATE_TEST_SUITE_P(Seeds, GinsCiScenario, ::testing::Values(11, 12, 13));

TEST(GinsCiScenarioDeterminism, SameSeedGivesBitIdenticalOutput) {
  const sim::Scenario sc = ciScenario(21);
  const tools::GinsSeedFigures a = tools::runGinsScenario(sc);
  const tools::GinsSeedFigures b = tools::runGinsScenario(sc);
  ASSERT_EQ(a.run.trajectory.size(), b.run.trajectory.size());
  for (size_t i = 0; i < a.run.trajectory.size(); ++i) {
    ASSERT_EQ(a.run.trajectory[i].t, b.run.trajectory[i].t);
    ASSERT_EQ(a.run.trajectory[i].p, b.run.trajectory[i].p) << i;
    ASSERT_EQ(a.run.trajectory[i].q.coeffs(), b.run.trajectory[i].q.coeffs()) << i;
  }
}

}  // namespace
}  // namespace gvins
