// CI scenario test (label "scenario"): scenarios/ci_gins.yaml (96 s, static start, RTK fixed, ADIS16465-class
// IMU, wheel odometer) through the GNSS/INS estimator in-process, configured by the one route
// (runConfigForDataset on the simulator's sensors.yaml, so the odometer is used) and scored by the metrics library
// of `gvins eval`. The bounds are the stored distribution scenarios/bounds/ci_gins.gins.yaml (seeds 1..10, worst
// seed × 1.5; tools/regenerate_bounds.sh); the test runs seeds outside it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "gvins/common/units.h"
#include "gvins/estimator/preintegration.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/sensor_models.h"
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

namespace gvins {
namespace {

// Gyro scale factors and misalignment estimated (imu_noise.estimate_gyro_errors) against the truth: ci_gins with
// a consumer-class gyro error matrix (3000 ppm scale, 0.1 deg misalignment σ, the icm20602 profile's), the
// estimator told those σ. Unmodelled (the σ only inflate each interval's rotation noise) they bend the attitude
// in every turn; estimated, the attitude error shrinks and the yaw-axis scale, which the 360 deg of turns and the
// GNSS track observe, comes out near the truth.
struct GyroErrorRun {
  double yaw_rms_deg = 0.0, roll_pitch_rms_deg = 0.0, mean_attitude_nees = 0.0;
  std::optional<GyroErrors> k;
};

GyroErrorRun runWithGyroErrors(uint64_t seed, bool estimate, Eigen::Matrix3d* truth_k) {
  sim::Scenario sc = ciScenario(seed);
  sc.imu.truth.noise.gyro_scale_std = 3000e-6;
  sc.imu.truth.noise.gyro_misalignment_std = 0.1 * kDegToRad;
  *truth_k = sim::ImuErrorModel(sc.imu.truth, 1.0 / sc.imu.rate, sc.seed).gyroMatrix() -
             Eigen::Matrix3d::Identity();
  const tools::GinsSeedFigures f = tools::runGinsScenario(sc, [&](tools::RunConfig& rc) {
    rc.estimator.imu_noise.gyro_scale_std = sc.imu.truth.noise.gyro_scale_std;
    rc.estimator.imu_noise.gyro_misalignment_std = sc.imu.truth.noise.gyro_misalignment_std;
    rc.estimator.estimate_gyro_errors = estimate;
    rc.estimator.compute_covariance = true;
  });
  EXPECT_EQ(f.run.status, GinsStatus::kRunning);
  GyroErrorRun r;
  r.yaw_rms_deg = f.yaw_rms_deg;
  r.roll_pitch_rms_deg = std::hypot(f.roll_rms_deg, f.pitch_rms_deg);
  double sum = 0.0;
  for (double n : f.nees_att) sum += n;
  r.mean_attitude_nees = f.nees_att.empty() ? 0.0 : sum / static_cast<double>(f.nees_att.size());
  if (!f.run.stats.empty()) r.k = f.run.stats.back().gyro_errors;
  return r;
}

TEST(GinsGyroErrors, EstimatedMatrixShrinksTheAttitudeErrorAndFindsTheYawScale) {
  // Seeds 11..15 measured (on 2026-12-24): K_zz error RMS 585 ppm against a truth RMS of 3040 ppm (ratio 0.19);
  // yaw RMS over the seeds 0.253 deg unmodelled, 0.169 estimated (0.67); mean attitude NEES 2.81 -> 1.45 (the
  // unmodelled run is over-confident in the seeds with a large K: 4.3 and 5.4). Bounds: 0.5, 0.85 and 3 (the
  // ideal mean of a 3-DoF NEES).
  double k_err2 = 0.0, k_truth2 = 0.0, yaw_off2 = 0.0, yaw_on2 = 0.0, nees_off = 0.0, nees_on = 0.0;
  const std::vector<uint64_t> seeds = {11, 12, 13, 14, 15};
  for (const uint64_t seed : seeds) {
    Eigen::Matrix3d truth_k;
    const GyroErrorRun off = runWithGyroErrors(seed, false, &truth_k);
    const GyroErrorRun on = runWithGyroErrors(seed, true, &truth_k);
    ASSERT_FALSE(off.k.has_value());
    ASSERT_TRUE(on.k.has_value());
    const Eigen::Matrix3d k = gyroErrorMatrix(*on.k);
    std::printf("seed %d: yaw RMS %.4f -> %.4f deg, roll/pitch RMS %.4f -> %.4f deg, attitude NEES %.2f -> %.2f; "
                "K_zz truth %.0f ppm, estimate %.0f ppm\n",
                static_cast<int>(seed), off.yaw_rms_deg, on.yaw_rms_deg, off.roll_pitch_rms_deg,
                on.roll_pitch_rms_deg, off.mean_attitude_nees, on.mean_attitude_nees, 1e6 * truth_k(2, 2),
                1e6 * k(2, 2));
    k_err2 += std::pow(k(2, 2) - truth_k(2, 2), 2);
    k_truth2 += std::pow(truth_k(2, 2), 2);
    yaw_off2 += off.yaw_rms_deg * off.yaw_rms_deg;
    yaw_on2 += on.yaw_rms_deg * on.yaw_rms_deg;
    nees_off += off.mean_attitude_nees / static_cast<double>(seeds.size());
    nees_on += on.mean_attitude_nees / static_cast<double>(seeds.size());
  }
  EXPECT_LT(std::sqrt(k_err2), 0.5 * std::sqrt(k_truth2));
  EXPECT_LT(std::sqrt(yaw_on2), 0.85 * std::sqrt(yaw_off2));
  EXPECT_LT(nees_on, nees_off);
  EXPECT_LT(nees_on, 3.0);
}

}  // namespace
}  // namespace gvins
