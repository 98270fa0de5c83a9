// The report's σ bands come from GinsConfig::compute_covariance, which `gvins scenario --out` switches on: the
// covariance must be a pure read-out of the window, leaving the estimate bit for bit as it is without it.
// GVINS_SIGMA_SCENARIO=scenarios/default.yaml (and GVINS_SIGMA_MODE=gvins for a camera scenario) runs the same check
// on another scenario, by hand.
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "gvins/simulator/scenario.h"
#include "gvins/tools/gins_scenario.h"

namespace gvins::tools {
namespace {

bool sameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::memcmp(a.data(), b.data(), 24) == 0; }
bool sameBits(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::memcmp(a.coeffs().data(), b.coeffs().data(), 32) == 0;
}

TEST(ReportSigma, CovarianceLeavesTheEstimateBitForBitUnchanged) {
  const char* env = std::getenv("GVINS_SIGMA_SCENARIO");
  const std::string file = std::string(GVINS_SOURCE_DIR) + "/" + (env && *env ? env : "scenarios/ci_gins.yaml");
  const sim::Scenario sc = sim::loadScenario(file, GVINS_SOURCE_DIR);
  const char* mode_env = std::getenv("GVINS_SIGMA_MODE");
  const std::optional<std::string> mode = mode_env && *mode_env ? std::optional<std::string>(mode_env) : std::nullopt;
  const GinsSeedFigures with = runGinsScenario(
      sc, [](RunConfig& rc) { rc.estimator.compute_covariance = true; }, 0.0, mode);
  const GinsSeedFigures without = runGinsScenario(
      sc, [](RunConfig& rc) { rc.estimator.compute_covariance = false; }, 0.0, mode);

  // The covariance was really computed in one run and not in the other.
  std::size_t with_cov = 0, without_cov = 0;
  for (const OptimizationStats& s : with.run.stats) with_cov += s.newest_pose_covariance.has_value();
  for (const OptimizationStats& s : without.run.stats) without_cov += s.newest_pose_covariance.has_value();
  EXPECT_GT(with_cov, with.run.stats.size() * 9 / 10);
  EXPECT_EQ(without_cov, 0u);

  ASSERT_GT(with.run.trajectory.size(), 100u);
  ASSERT_EQ(with.run.trajectory.size(), without.run.trajectory.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < with.run.trajectory.size(); ++i) {
    const StampedPose& a = with.run.trajectory[i];
    const StampedPose& b = without.run.trajectory[i];
    if (a.t != b.t || !sameBits(a.p, b.p) || !sameBits(a.q, b.q)) ++differing;
  }
  EXPECT_EQ(differing, 0u) << "poses differ with and without the covariance in " << file;
  ASSERT_EQ(with.run.node_states.size(), without.run.node_states.size());
  for (std::size_t i = 0; i < with.run.node_states.size(); ++i) {
    const NavState& a = with.run.node_states[i];
    const NavState& b = without.run.node_states[i];
    EXPECT_TRUE(sameBits(a.p_w_b, b.p_w_b) && sameBits(a.v_w_b, b.v_w_b) && sameBits(a.q_w_b, b.q_w_b)) << "node " << i;
  }
}

}  // namespace
}  // namespace gvins::tools
