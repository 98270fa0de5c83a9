// The consecutive-fix test (gnss_consistency.h) and the GNSS configuration keys that drive it.
#include "gvins/estimator/gnss_consistency.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "gvins/common/error.h"
#include "gvins/estimator/gins_config.h"
#include "../common/scratch_dir.h"

namespace gvins {
namespace {

GnssPoint at(double t_s, const Eigen::Vector3d& p, double sigma = 0.01) {
  return GnssPoint{secondsToNs(t_s), p, Eigen::Vector3d::Constant(sigma)};
}

TEST(GnssConsistency, AccelerationWithinTheBoundPassesAndAJumpFails) {
  // p(t) = ½ a t² along x with a = 5 m/s²: the extrapolation from t = 0, 1 to t = 2 misses by a·(2)(1)/2 = 5 m,
  // exactly the dead zone for max_accel = 5.
  const double a = 5.0;
  auto p = [&](double t) { return Eigen::Vector3d(0.5 * a * t * t, 0.0, 0.0); };
  const std::deque<GnssPoint> prev = {at(0.0, p(0.0)), at(1.0, p(1.0))};
  const std::optional<double> ok = consecutiveFixChi2(prev, at(2.0, p(2.0)), a);
  ASSERT_TRUE(ok.has_value());
  EXPECT_NEAR(*ok, 0.0, 1e-12);
  // 10 cm beyond the dead zone with σ 1 cm on each fix: (0.1)² / (σ²(1 + 4 + 1)) = 16.7.
  const std::optional<double> beyond = consecutiveFixChi2(prev, at(2.0, p(2.0) + Eigen::Vector3d(0.1, 0, 0)), a);
  ASSERT_TRUE(beyond.has_value());
  EXPECT_NEAR(*beyond, 0.01 / (6.0 * 1e-4), 1e-9);
  // A 555 m wrong fix.
  EXPECT_GT(*consecutiveFixChi2(prev, at(2.0, p(2.0) + Eigen::Vector3d(0, 555.0, 0)), a), 1e6);
}

TEST(GnssConsistency, NeedsTwoRecentNeighbours) {
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  EXPECT_FALSE(consecutiveFixChi2({}, at(1.0, z), 5.0).has_value());
  EXPECT_FALSE(consecutiveFixChi2({at(0.0, z)}, at(1.0, z), 5.0).has_value());
  // Spanning more than kGnssNeighbourMaxSpanS: the acceleration bound says nothing any more.
  EXPECT_FALSE(consecutiveFixChi2({at(0.0, z), at(1.0, z)}, at(1.0 + kGnssNeighbourMaxSpanS, z), 5.0).has_value());
  // Gaps between the neighbours scale the extrapolation: p1 + (p1 − p0)·(t − t1)/(t1 − t0).
  const std::deque<GnssPoint> prev = {at(0.0, Eigen::Vector3d(0, 0, 0)), at(2.0, Eigen::Vector3d(4, 0, 0))};
  EXPECT_NEAR(*consecutiveFixChi2(prev, at(3.0, Eigen::Vector3d(6, 0, 0)), 0.0), 0.0, 1e-12);
}

TEST(GnssConsistency, PredictionChi2WhitensByBothSigmas) {
  const GnssPoint f = at(0.0, Eigen::Vector3d(3.0, 0.0, 0.0), 0.0);
  EXPECT_NEAR(predictionChi2(f, Eigen::Vector3d::Zero(), 1.0), 9.0, 1e-12);
}

TEST(GnssConfigKeys, RoundTripAndValidation) {
  GinsConfig c;
  c.gnss_min_std_m = 0.002;
  c.gnss_outlier_rejection = false;
  c.gnss_outlier_chi2 = 11.3;
  c.gnss_outlier_prediction_std_m = 2.5;
  c.gnss_outlier_max_accel_m_per_s2 = 3.0;
  c.init_min_moving_epochs = 5;
  const GinsConfig d = parseGinsConfig(ginsConfigToYaml(c), "config.yaml");
  EXPECT_EQ(d.gnss_min_std_m, 0.002);
  EXPECT_FALSE(d.gnss_outlier_rejection);
  EXPECT_EQ(d.gnss_outlier_chi2, 11.3);
  EXPECT_EQ(d.gnss_outlier_prediction_std_m, 2.5);
  EXPECT_EQ(d.gnss_outlier_max_accel_m_per_s2, 3.0);
  EXPECT_EQ(d.init_min_moving_epochs, 5);
  for (const char* bad : {"gnss: {min_std_m: 0}", "gnss: {min_std_m: 30}", "gnss: {outlier_chi2: -1}",
                          "init: {min_moving_epochs: 0}", "gnss: {outlier_max_accel_m_per_s2: 0}"}) {
    EXPECT_THROW(parseGinsConfig(bad, "cfg.yaml"), InputError) << bad;
  }
}

TEST(GnssConfigKeys, ConfigurationPathNamingAFolderIsAnError) {
  const std::string dir = test::freshScratchDir("config_is_a_folder");
  std::filesystem::create_directories(dir);
  try {
    loadGinsConfig(dir);
    FAIL() << "a folder loaded as the built-in defaults";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gvins
