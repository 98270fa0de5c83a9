// Estimator YAML: datasheet units converted once, unknown keys and bad values are errors naming the key,
// the written config.yaml loads back to the same configuration.
#include "gvins/estimator/gins_config.h"

#include <gtest/gtest.h>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"

namespace gvins {
namespace {

TEST(GinsConfig, ParsesDatasheetUnitsAndOverridesOnlyGivenKeys) {
  const GinsConfig c = parseGinsConfig(
      "imu_noise: {arw_deg_per_sqrt_hr: 0.2, vrw_m_per_s_per_sqrt_hr: 0.3, gyro_bias_std_deg_per_hr: 10,\n"
      "            accel_bias_std_mgal: 100, corr_time_hr: 2}\n"
      "window: {size: 20}\nchi2: {enabled: false}\nodometer: {enabled: true}\nearth_rotation: false\n"
      "origin: {lat_deg: 30.5, lon_deg: 114.3, h_m: 20}\n",
      "test.yaml");
  EXPECT_NEAR(c.imu_noise.gyro_arw, 0.2 * kDegToRad / 60.0, 1e-15);
  EXPECT_NEAR(c.imu_noise.accel_vrw, 0.3 / 60.0, 1e-15);
  EXPECT_NEAR(c.imu_noise.gyro_bias_std, 10.0 * kDegToRad / 3600.0, 1e-15);
  EXPECT_NEAR(c.imu_noise.accel_bias_std, 100e-5, 1e-15);
  EXPECT_NEAR(c.imu_noise.bias_corr_time, 7200.0, 1e-9);
  EXPECT_EQ(c.window_size, 20);
  EXPECT_FALSE(c.chi2_enabled);
  EXPECT_TRUE(c.odometer_enabled);
  EXPECT_FALSE(c.earth_rotation);
  ASSERT_TRUE(c.origin.has_value());
  EXPECT_NEAR(c.origin->lat, 30.5 * kDegToRad, 1e-15);
  EXPECT_EQ(c.second_pass_iterations, GinsConfig{}.second_pass_iterations);
}

TEST(GinsConfig, UnknownKeysAndBadValuesNameTheKey) {
  try {
    parseGinsConfig("window: {size: 20, sise: 3}\n", "test.yaml");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("window.sise"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.yaml:1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseGinsConfig("window: {size: 1}\n", "t.yaml"), InputError);
  EXPECT_THROW(parseGinsConfig("chi2: {threshold: -1}\n", "t.yaml"), InputError);
  EXPECT_THROW(parseGinsConfig("earth_rotation: maybe\n", "t.yaml"), InputError);
  EXPECT_THROW(parseGinsConfig("bogus: 1\n", "t.yaml"), InputError);
  EXPECT_THROW(parseGinsConfig("init: {max_backtrack_s: 0}\n", "t.yaml"), InputError);
  EXPECT_THROW(parseGinsConfig("init: {accel_bias_std_mgal: -5}\n", "t.yaml"), InputError);
  EXPECT_THROW(parseGinsConfig("imu_noise: {gyro_scale_ppm: -1}\n", "t.yaml"), InputError);
}

TEST(GinsConfig, EstimatingGyroErrorsNeedsTheirPriorSigma) {
  // Without σ the K block would have an infinitely tight (or no) prior: refused, naming the key.
  try {
    parseGinsConfig("imu_noise: {estimate_gyro_errors: true, gyro_scale_ppm: 300}\n", "t.yaml");
    FAIL() << "accepted without a misalignment σ";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("imu_noise.estimate_gyro_errors"), std::string::npos) << e.what();
  }
  const GinsConfig c =
      parseGinsConfig("imu_noise: {estimate_gyro_errors: true, gyro_scale_ppm: 300, gyro_misalignment_deg: 0.02}\n",
                      "t.yaml");
  EXPECT_TRUE(c.estimate_gyro_errors);
  EXPECT_NEAR(c.imu_noise.gyro_scale_std, 300e-6, 1e-15);
}

TEST(GinsConfig, WrittenYamlLoadsBack) {
  GinsConfig c;
  c.window_size = 17;
  c.odometer_enabled = true;
  c.odometer.lever_b = Eigen::Vector3d(-1.3, 0.1, 0.3);
  c.odometer.R_b_v = rotationFromEuler(Eigen::Vector3d(0.0, -0.3, -1.09) * kDegToRad).transpose();
  c.gnss_lever_b = Eigen::Vector3d(-0.37, 0.008, 0.353);
  c.origin = Geodetic{0.5, 2.0, 23.0};
  c.imu_noise.gyro_scale_std = 300e-6;
  c.imu_noise.gyro_misalignment_std = 0.02 * kDegToRad;
  c.init_at_last_static = false;
  c.init_max_backtrack_s = 7.0;
  c.init_accel_bias_std_m_per_s2 = 500.0 * kMilliGal;
  c.zupt_enabled = false;
  c.zupt_zero_rotation = true;
  c.zupt_still_speed = 0.03;
  c.zupt_rotation_std = 2e-4;
  c.gnss_enabled = false;
  const GinsConfig d = parseGinsConfig(ginsConfigToYaml(c), "config.yaml");
  EXPECT_EQ(d.window_size, 17);
  EXPECT_TRUE(d.odometer_enabled);
  EXPECT_FALSE(d.gnss_enabled);
  EXPECT_LT((d.odometer.lever_b - c.odometer.lever_b).norm(), 1e-12);
  EXPECT_LT((d.odometer.R_b_v - c.odometer.R_b_v).norm(), 1e-12);
  EXPECT_LT((d.gnss_lever_b - c.gnss_lever_b).norm(), 1e-12);
  EXPECT_NEAR(d.imu_noise.gyro_arw, c.imu_noise.gyro_arw, 1e-15);
  ASSERT_TRUE(d.origin.has_value());
  EXPECT_NEAR(d.origin->lat, 0.5, 1e-12);
  EXPECT_NEAR(d.imu_noise.gyro_scale_std, 300e-6, 1e-15);
  EXPECT_NEAR(d.imu_noise.gyro_misalignment_std, 0.02 * kDegToRad, 1e-15);
  EXPECT_FALSE(d.init_at_last_static);
  EXPECT_EQ(d.init_max_backtrack_s, 7.0);
  EXPECT_EQ(d.init_accel_bias_std_m_per_s2, 500.0 * kMilliGal);
  EXPECT_FALSE(d.zupt_enabled);
  EXPECT_TRUE(d.zupt_zero_rotation);
  EXPECT_EQ(d.zupt_still_speed, 0.03);
  EXPECT_NEAR(d.zupt_rotation_std, 2e-4, 1e-15);
}

// Re-anchoring is left to the mode unless the file gives it: off in vins (the IC-GVINS way, where the marginalized
// tracks hold the scale), on otherwise; written back only when set, and read back as set.
TEST(GinsConfig, ReanchoringFollowsTheModeUnlessTheFileSetsIt) {
  EXPECT_FALSE(GinsConfig{}.visual.reanchor_landmarks.has_value());
  for (const EstimatorMode mode : {EstimatorMode::kGins, EstimatorMode::kVins, EstimatorMode::kGvins}) {
    GinsConfig c;
    c.mode = mode;
    EXPECT_EQ(c.visual.reanchorLandmarks(mode), mode != EstimatorMode::kVins) << toString(mode);
    for (const bool asked : {false, true}) {
      const GinsConfig d =
          parseGinsConfig(std::string("visual: {reanchor_landmarks: ") + (asked ? "true" : "false") + "}\n", "test.yaml");
      EXPECT_EQ(d.visual.reanchorLandmarks(mode), asked) << toString(mode);
      EXPECT_EQ(parseGinsConfig(ginsConfigToYaml(d), "config.yaml").visual.reanchor_landmarks, std::optional<bool>(asked));
    }
    EXPECT_FALSE(parseGinsConfig(ginsConfigToYaml(c), "config.yaml").visual.reanchor_landmarks.has_value());
  }
}

}  // namespace
}  // namespace gvins
