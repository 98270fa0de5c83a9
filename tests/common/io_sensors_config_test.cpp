// sensors.yaml: load with unit conversion, write/load round trip, optional sections, strict key checks.

#include "gvins/common/io/sensors_config.h"

#include <gtest/gtest.h>

#include "gvins/common/rotation.h"
#include "io_test_util.h"

namespace gvins {
namespace {

using test::expectInputError;

const char* kFull = R"(# a complete file
imu:
  rate_hz: 200
  noise:
    arw_deg_per_sqrt_hr: 0.1
    vrw_m_per_s_per_sqrt_hr: 0.1
    gyro_bias_std_deg_per_hr: 25
    accel_bias_std_mgal: 200
    corr_time_hr: 1
gps_week: 2100
camera:
  width: 752
  height: 480
  fx: 458.654
  fy: 457.296
  cx: 367.215
  cy: 248.375
  distortion: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]
  q_b_c: [0.5, 0.5, 0.5, 0.5]
  t_b_c: [0.1, -0.05, 0.02]
  td: 0.005
gnss:
  lever_arm: [-0.073, 0.302, 0.087]
odometer:
  lever_arm: [-0.64, -0.628, 2.122]
  mounting_angles_deg: [0, -0.30, -1.09]
)";

const char* kMinimal = R"(imu:
  rate_hz: 100
  noise: {arw_deg_per_sqrt_hr: 0.24, vrw_m_per_s_per_sqrt_hr: 0.24, gyro_bias_std_deg_per_hr: 50,
          accel_bias_std_mgal: 250, corr_time_hr: 1}
)";

TEST(SensorsConfig, LoadsAndConvertsToSi) {
  const SensorsConfig c = parseSensorsConfig(kFull);
  EXPECT_EQ(c.imu.rate_hz, 200.0);
  EXPECT_NEAR(c.imu.noise.gyro_arw, 0.1 * kDegToRad / 60.0, 1e-18);     // rad/√s
  EXPECT_NEAR(c.imu.noise.accel_vrw, 0.1 / 60.0, 1e-18);                 // m/s/√s
  EXPECT_NEAR(c.imu.noise.gyro_bias_std, 25.0 * kDegToRad / 3600.0, 1e-18);
  EXPECT_NEAR(c.imu.noise.accel_bias_std, 200e-5, 1e-18);
  EXPECT_EQ(c.imu.noise.bias_corr_time, 3600.0);
  ASSERT_TRUE(c.gps_week.has_value());
  EXPECT_EQ(*c.gps_week, 2100);
  ASSERT_TRUE(c.camera.has_value());
  EXPECT_EQ(c.camera->intrinsics.width, 752);
  EXPECT_EQ(c.camera->intrinsics.fx, 458.654);
  EXPECT_EQ(c.camera->intrinsics.p2, 1.76187114e-05);
  EXPECT_EQ(c.camera->intrinsics.k3, 0.0);
  // (x, y, z, w) = (0.5, 0.5, 0.5, 0.5): 120° about (1,1,1), maps camera z (forward) to body x.
  const Eigen::Vector3d z_in_b = c.camera->q_b_c * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR((z_in_b - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-15);
  EXPECT_EQ(c.camera->t_b_c, Eigen::Vector3d(0.1, -0.05, 0.02));
  EXPECT_EQ(c.camera->td, 0.005);
  ASSERT_TRUE(c.gnss.has_value());
  EXPECT_EQ(c.gnss->lever_arm_b, Eigen::Vector3d(-0.073, 0.302, 0.087));
  ASSERT_TRUE(c.odometer.has_value());
  EXPECT_NEAR(c.odometer->rpy_v_b.y(), -0.30 * kDegToRad, 1e-18);
}

TEST(SensorsConfig, OptionalSectionsMayBeAbsent) {
  const SensorsConfig c = parseSensorsConfig(kMinimal);
  EXPECT_EQ(c.imu.rate_hz, 100.0);
  EXPECT_FALSE(c.gps_week.has_value());
  EXPECT_FALSE(c.camera.has_value());
  EXPECT_FALSE(c.gnss.has_value());
  EXPECT_FALSE(c.odometer.has_value());
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

TEST(SensorsConfig, WriteLoadRoundTrip) {
  SensorsConfig c = parseSensorsConfig(kFull);
  c.camera->intrinsics.k3 = 1e-3;
  c.camera->q_b_c = quaternionFromEuler(Eigen::Vector3d(0.1, -0.2, 1.7));
  const std::string path = test::freshDir("sensors_rt") + "/sensors.yaml";
  writeSensorsConfig(path, c);
  const SensorsConfig d = loadSensorsConfig(path);
  EXPECT_EQ(d.imu.rate_hz, c.imu.rate_hz);
  // Converted keys too: the writer writes the shortest text that loads back to the same double.
  EXPECT_EQ(d.imu.noise.gyro_arw, c.imu.noise.gyro_arw);
  EXPECT_EQ(d.imu.noise.accel_vrw, c.imu.noise.accel_vrw);
  EXPECT_EQ(d.imu.noise.gyro_bias_std, c.imu.noise.gyro_bias_std);
  EXPECT_EQ(d.imu.noise.accel_bias_std, c.imu.noise.accel_bias_std);
  EXPECT_EQ(d.imu.noise.bias_corr_time, c.imu.noise.bias_corr_time);
  EXPECT_EQ(d.gps_week, c.gps_week);
  EXPECT_EQ(d.camera->intrinsics.width, c.camera->intrinsics.width);
  EXPECT_EQ(d.camera->intrinsics.height, c.camera->intrinsics.height);
  EXPECT_EQ(d.camera->intrinsics.fx, c.camera->intrinsics.fx);
  EXPECT_EQ(d.camera->intrinsics.cy, c.camera->intrinsics.cy);
  EXPECT_EQ(d.camera->intrinsics.k1, c.camera->intrinsics.k1);
  EXPECT_EQ(d.camera->intrinsics.k3, c.camera->intrinsics.k3);
  EXPECT_NEAR(rotationAngleBetween(d.camera->q_b_c, c.camera->q_b_c), 0.0, 1e-15);
  EXPECT_EQ(d.camera->t_b_c, c.camera->t_b_c);
  EXPECT_EQ(d.camera->td, c.camera->td);
  EXPECT_EQ(d.gnss->lever_arm_b, c.gnss->lever_arm_b);
  EXPECT_EQ(d.odometer->lever_arm_b, c.odometer->lever_arm_b);
  EXPECT_EQ(d.odometer->rpy_v_b, c.odometer->rpy_v_b);
  EXPECT_FALSE(d.origin.has_value());
  EXPECT_FALSE(d.odometer->nhc_lever_arm_b.has_value());
}

/// Every value of a configuration with every optional part set, in a fixed order (a field missing here is missing
/// from the round-trip test below).
std::vector<double> allValues(const SensorsConfig& c) {
  const ImuNoiseModel& n = c.imu.noise;
  const CameraIntrinsics& k = c.camera->intrinsics;
  const Eigen::Quaterniond& q = c.camera->q_b_c;
  std::vector<double> v = {c.imu.rate_hz, n.gyro_arw, n.accel_vrw, n.gyro_bias_std, n.accel_bias_std,
                           n.bias_corr_time, n.gyro_scale_std, n.gyro_misalignment_std,
                           static_cast<double>(*c.gps_week), c.origin->lat, c.origin->lon, c.origin->h,
                           static_cast<double>(k.width), static_cast<double>(k.height), k.fx, k.fy, k.cx, k.cy,
                           k.k1, k.k2, k.p1, k.p2, k.k3, q.x(), q.y(), q.z(), q.w(), c.camera->td};
  for (const Eigen::Vector3d& x : {c.camera->t_b_c, c.gnss->lever_arm_b, c.odometer->lever_arm_b,
                                   c.odometer->rpy_v_b, *c.odometer->nhc_lever_arm_b})
    v.insert(v.end(), x.data(), x.data() + 3);
  return v;
}

TEST(SensorsConfig, EveryFieldRoundTripsExactly) {
  SensorsConfig c;
  ImuNoiseModel& n = c.imu.noise;
  c.imu.rate_hz = 125.5;
  // Datasheet values as a simulator scenario gives them (decimal × unit): the file holds the decimal.
  n.gyro_arw = 0.37 * kDegPerSqrtHour;
  n.accel_vrw = 0.029 * kMPerSPerSqrtHour;
  n.gyro_bias_std = 3.3 * kDegPerHour;
  n.accel_bias_std = 71.5 * kMilliGal;
  n.bias_corr_time = 0.7 * kHour;
  n.gyro_scale_std = 35.0 * kPpm;
  n.gyro_misalignment_std = 0.013 * kDegToRad;
  c.gps_week = 2231;
  c.origin = Geodetic{30.5276 * kDegToRad, -114.3556 * kDegToRad, 31.0 / 3.0};
  CameraConfig cam;
  cam.intrinsics = CameraIntrinsics{.width = 1280, .height = 720, .fx = 800.0 / 3.0, .fy = 801.25, .cx = 640.1,
                                    .cy = 359.9, .k1 = -0.1 / 3.0, .k2 = 1e-3, .p1 = -2e-5, .p2 = 3e-5, .k3 = 1e-4};
  // A quaternion of exact unit norm, which the loader's normalization leaves as it is.
  cam.q_b_c = Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5);
  cam.t_b_c = Eigen::Vector3d(0.1, -1.0 / 3.0, 2e-3);
  cam.td = -0.0125;
  c.camera = cam;
  c.gnss = GnssConfig{Eigen::Vector3d(-0.073, 0.302, 1.0 / 7.0)};
  OdometerConfig odo;
  odo.lever_arm_b = Eigen::Vector3d(-0.64, -0.628, 2.122);
  odo.rpy_v_b = Eigen::Vector3d(0.2, -0.3, -1.09) * kDegToRad;
  odo.nhc_lever_arm_b = Eigen::Vector3d(0.5, 1e-9, -0.25);
  c.odometer = odo;

  // Every field differs from the defaults (a default would round-trip without its key being written).
  SensorsConfig d;
  d.gps_week = 0;
  d.origin = Geodetic{};
  d.camera = CameraConfig{};
  d.gnss = GnssConfig{};
  d.odometer = OdometerConfig{};
  d.odometer->nhc_lever_arm_b = Eigen::Vector3d::Zero();
  const std::vector<double> written = allValues(c), defaults = allValues(d);
  ASSERT_EQ(written.size(), defaults.size());
  for (std::size_t i = 0; i < written.size(); ++i) EXPECT_NE(written[i], defaults[i]) << "value " << i;

  const std::string text = sensorsConfigToYaml(c);
  const SensorsConfig back = parseSensorsConfig(text);
  ASSERT_TRUE(back.gps_week && back.origin && back.camera && back.gnss && back.odometer &&
              back.odometer->nhc_lever_arm_b)
      << text;
  const std::vector<double> read = allValues(back);
  for (std::size_t i = 0; i < written.size(); ++i) EXPECT_EQ(read[i], written[i]) << "value " << i << "\n" << text;
  // Written again, the same text: a dataset written from a read-back configuration reads back the same.
  EXPECT_EQ(sensorsConfigToYaml(back), text);
}

TEST(SensorsConfig, WriterWritesTheDatasheetNumbers) {
  const std::string text = sensorsConfigToYaml(parseSensorsConfig(kMinimal));
  // 250 mGal is 250.00000000000003 after × 1e-5 ÷ 1e-5; the shortest exact text is "250", not "2.5e+02".
  for (const char* line : {"    arw_deg_per_sqrt_hr: 0.24\n", "    accel_bias_std_mgal: 250\n", "    corr_time_hr: 1\n",
                           "  rate_hz: 100\n"})
    EXPECT_NE(text.find(line), std::string::npos) << line << " not in\n" << text;
  EXPECT_EQ(text.find("gnss"), std::string::npos) << text;  // absent sections stay absent
}

TEST(SensorsConfig, OriginAndNonHolonomicPointRoundTrip) {
  SensorsConfig c = parseSensorsConfig(kFull);
  c.origin = Geodetic{30.5276 * kDegToRad, 114.3556 * kDegToRad, 30.25};
  c.odometer->nhc_lever_arm_b = Eigen::Vector3d(0.1, -0.2, 0.3);
  const std::string path = test::freshDir("sensors_origin") + "/sensors.yaml";
  writeSensorsConfig(path, c);
  const SensorsConfig d = loadSensorsConfig(path);
  ASSERT_TRUE(d.origin.has_value());
  EXPECT_EQ(d.origin->lat, c.origin->lat);
  EXPECT_EQ(d.origin->lon, c.origin->lon);
  EXPECT_EQ(d.origin->h, c.origin->h);
  ASSERT_TRUE(d.odometer->nhc_lever_arm_b.has_value());
  EXPECT_EQ(*d.odometer->nhc_lever_arm_b, *c.odometer->nhc_lever_arm_b);
  // Optional GNSS key: absent is white (0); given, it round-trips.
  EXPECT_EQ(parseSensorsConfig(kFull).gnss->correlated_variance_fraction, 0.0);
  c.gnss->correlated_variance_fraction = 0.5;
  writeSensorsConfig(path, c);
  EXPECT_EQ(loadSensorsConfig(path).gnss->correlated_variance_fraction, 0.5);

  const std::string text = replaced(sensorsConfigToYaml(c), "lat_deg: 30.", "lat_deg: 130.");
  const std::string msg = test::inputErrorOf([&] { parseSensorsConfig(text); });
  EXPECT_NE(msg.find("origin.lat_deg"), std::string::npos) << msg;
  const std::string missing = replaced(sensorsConfigToYaml(c), ", h_m: 30.25", "");
  const std::string msg2 = test::inputErrorOf([&] { parseSensorsConfig(missing); });
  EXPECT_NE(msg2.find("origin.h_m"), std::string::npos) << msg2;
}

TEST(SensorsConfig, BadInputNamesFileLineAndKey) {
  struct Case {
    std::string text;
    std::vector<const char*> parts;
  };
  const std::string full = kFull;
  const Case cases[] = {
      {replaced(full, "  fx: 458.654", "  fx: -458.654"), {"sensors.yaml:14:", "camera.fx", "must be > 0"}},
      {replaced(full, "accel_bias_std_mgal: 200", "accel_bias_std_mgal: -200"),
       {"sensors.yaml:8:", "imu.noise.accel_bias_std_mgal", "must be >= 0, got -200.0"}},
      {replaced(full, "[0, -0.30, -1.09]", "[0, -0.30, 190]"), {"sensors.yaml:26:", "mounting_angles_deg", "180 deg"}},
      {replaced(full, "  fx: 458.654", "  fx: abc"), {"sensors.yaml:14:", "camera.fx", "must be a number"}},
      {replaced(full, "  fx: 458.654", "  fx: .nan"), {"sensors.yaml:14:", "camera.fx", "finite"}},
      {replaced(full, "  fx: 458.654\n", ""), {"sensors.yaml", "camera.fx", "missing required key"}},
      {replaced(full, "  rate_hz: 200", "  rate_hz: 200\n  rate: 100"), {"sensors.yaml:4:", "imu.rate", "unknown key"}},
      {replaced(full, "gps_week: 2100", "gps_week: 2100\nlidar: 1"), {"sensors.yaml:11:", "lidar", "unknown key"}},
      {replaced(full, "    corr_time_hr: 1\n", ""), {"imu.noise.corr_time_hr", "missing required key"}},
      {replaced(full, "corr_time_hr: 1", "corr_time_hr: 0"),
       {"sensors.yaml:9:", "imu.noise.corr_time_hr", "must be > 0"}},
      {replaced(full, "arw_deg_per_sqrt_hr: 0.1", "arw: 0.1"),
       {"imu.noise.arw_deg_per_sqrt_hr", "missing required key"}},
      {replaced(full, "[0.5, 0.5, 0.5, 0.5]", "[0.5, 0.5, 0.5, 0.7]"),
       {"sensors.yaml:19:", "camera.q_b_c", "unit quaternion"}},
      {replaced(full, "[0.5, 0.5, 0.5, 0.5]", "[0.5, 0.5, 0.5]"), {"sensors.yaml:19:", "camera.q_b_c", "list of 4"}},
      {replaced(full, "  width: 752", "  width: 752.5"), {"sensors.yaml:12:", "camera.width", "integer"}},
      {replaced(full, "  cx: 367.215", "  cx: 800"), {"sensors.yaml:16:", "camera.cx", "[0, width]"}},
      {replaced(full, "  td: 0.005", "  td: 3"), {"sensors.yaml:21:", "camera.td", "[-1, 1]"}},
      {replaced(full, "gps_week: 2100", "gps_week: -3"), {"sensors.yaml:10:", "gps_week", "[0, 10000]"}},
      {replaced(full, "[-0.073, 0.302, 0.087]", "[-0.073, 0.302]"), {"gnss.lever_arm", "list of 3"}},
      {replaced(full, "[-0.073, 0.302, 0.087]\n", "[-0.073, 0.302, 0.087]\n  correlated_variance_fraction: 1.5\n"),
       {"sensors.yaml:24:", "gnss.correlated_variance_fraction", "[0, 1)"}},
      {replaced(full, "imu:\n  rate_hz: 200", "imu:\n  rate_hz: [200"), {"sensors.yaml", "YAML syntax error"}},
      {"camera: {}\n", {"sensors.yaml", "imu", "missing required key"}},
      {"", {"sensors.yaml", "empty file"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const std::string msg = test::inputErrorOf([&] { parseSensorsConfig(c.text); });
    for (const char* part : c.parts) EXPECT_NE(msg.find(part), std::string::npos) << msg << " lacks " << part;
  }
  expectInputError([] { loadSensorsConfig("/nonexistent/sensors.yaml"); },
                   {"/nonexistent/sensors.yaml", "cannot open"});
}

TEST(SensorsConfig, ValidateRejectsBadStructValues) {
  SensorsConfig c;
  c.validate();  // in-class defaults are valid
  c.imu.noise.gyro_arw = -1.0;
  expectInputError([&] { c.validate("cfg"); }, {"cfg", "imu.noise.arw_deg_per_sqrt_hr", "must be > 0"});
  c = SensorsConfig{};
  c.camera = CameraConfig{};  // zero intrinsics
  expectInputError([&] { c.validate(); }, {"camera.width", "must be > 0"});
}

}  // namespace
}  // namespace gvins
