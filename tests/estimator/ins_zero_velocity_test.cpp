// Zero-velocity detector: static vs moving, roll/pitch and gyro bias on exact data, and detection under
// ADIS16465-like noise.
#include "gvins/estimator/zero_velocity_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gvins/common/earth.h"
#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "ins_test_trajectory.h"

namespace gvins {
namespace {

constexpr TimeNs kDtNs = 5'000'000;
constexpr double kDt = 0.005;
constexpr double kLat = 30.0 * kDegToRad;
const Eigen::Vector3d kRpy(2.0 * kDegToRad, -3.0 * kDegToRad, 40.0 * kDegToRad);
const Eigen::Vector3d kGyroBias(3e-5, -2e-5, 1e-5);  // ~6, -4, 2 deg/h

// One second of a static IMU at kRpy: rates are the bias plus the Earth rate in body, specific force -R^T g.
// arw (rad/√s) and vrw (m/s/√s) add white noise with the given seed.
std::vector<ImuSample> staticWindow(double arw, double vrw, uint64_t seed, int n = 200) {
  const Eigen::Matrix3d R = rotationFromEuler(kRpy);
  const Eigen::Vector3d w = R.transpose() * earthRateNed(kLat) + kGyroBias;
  const Eigen::Vector3d f = -R.transpose() * Eigen::Vector3d(0.0, 0.0, normalGravity(kLat, 20.0));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  std::vector<ImuSample> out;
  for (int k = 1; k <= n; ++k) {
    ImuSample s;
    s.t = k * kDtNs;
    s.dt = kDt;
    // White rate noise of PSD arw² integrated over dt: increment σ = arw √dt.
    s.dtheta = w * kDt + arw * std::sqrt(kDt) * Eigen::Vector3d(nd(rng), nd(rng), nd(rng));
    s.dvel = f * kDt + vrw * std::sqrt(kDt) * Eigen::Vector3d(nd(rng), nd(rng), nd(rng));
    out.push_back(s);
  }
  return out;
}

TEST(ZeroVelocity, ExactStaticRecoversRollPitchAndBias) {
  const std::vector<ImuSample> win = staticWindow(0.0, 0.0, 1);
  const ZeroVelocityResult full = detectZeroVelocity(win, {}, kLat, kRpy.z());
  ASSERT_TRUE(full.is_static);
  EXPECT_LT(std::abs(full.roll - kRpy.x()), 1e-6);
  EXPECT_LT(std::abs(full.pitch - kRpy.y()), 1e-6);
  EXPECT_LT(std::abs(full.roll - kRpy.x()), 1e-14);  // in fact exact to rounding
  EXPECT_LT(std::abs(full.pitch - kRpy.y()), 1e-14);
  EXPECT_EQ(full.earth_rate_removal, EarthRateRemoval::kFull);
  EXPECT_LT((full.gyro_bias - kGyroBias).norm(), 1e-15);

  // Without heading only the vertical Earth rate goes; the north component ω cos φ stays in the bias estimate.
  const ZeroVelocityResult vert = detectZeroVelocity(win, {}, kLat);
  EXPECT_EQ(vert.earth_rate_removal, EarthRateRemoval::kVerticalOnly);
  const Eigen::Matrix3d R = rotationFromEuler(kRpy);
  const Eigen::Vector3d north_b = R.transpose() * Eigen::Vector3d(wgs84::kOmegaIe * std::cos(kLat), 0.0, 0.0);
  EXPECT_LT((vert.gyro_bias - kGyroBias - north_b).norm(), 1e-15);
  // The caller can finish the job once heading is known.
  const Eigen::Vector3d vertical_b = R.transpose() * Eigen::Vector3d(0.0, 0.0, -wgs84::kOmegaIe * std::sin(kLat));
  EXPECT_LT((vert.mean_gyro - earthRateInBody(kLat, kRpy.x(), kRpy.y(), kRpy.z()) - kGyroBias).norm(), 1e-15);
  EXPECT_LT((vert.mean_gyro - vertical_b - north_b - kGyroBias).norm(), 1e-15);

  const ZeroVelocityResult none = detectZeroVelocity(win);
  EXPECT_EQ(none.earth_rate_removal, EarthRateRemoval::kNone);
  EXPECT_LT((none.gyro_bias - none.mean_gyro).norm(), 1e-18);
  EXPECT_LT(none.gyro_std.maxCoeff(), 1e-12);
  EXPECT_LT(none.accel_std.maxCoeff(), 1e-12);
}

TEST(ZeroVelocity, LevelSignConvention) {
  // Level and at rest: f = (0, 0, -g) in FRD; nose-up pitch gives f_x > 0; right-wing-down roll gives f_y < 0.
  ImuSample s;
  s.dt = kDt;
  std::vector<ImuSample> win(30, s);
  for (ImuSample& x : win) x.dvel = Eigen::Vector3d(0.0, 0.0, -9.8) * kDt;
  ZeroVelocityResult r = detectZeroVelocity(win);
  ASSERT_TRUE(r.is_static);
  EXPECT_NEAR(r.roll, 0.0, 1e-15);
  EXPECT_NEAR(r.pitch, 0.0, 1e-15);
  for (ImuSample& x : win) x.dvel = Eigen::Vector3d(9.8 * std::sin(0.1), 0.0, -9.8 * std::cos(0.1)) * kDt;
  r = detectZeroVelocity(win);
  EXPECT_NEAR(r.pitch, 0.1, 1e-14);
  for (ImuSample& x : win) x.dvel = Eigen::Vector3d(0.0, -9.8 * std::sin(0.2), -9.8 * std::cos(0.2)) * kDt;
  r = detectZeroVelocity(win);
  EXPECT_NEAR(r.roll, 0.2, 1e-14);
}

TEST(ZeroVelocity, NoisyStaticIsStillStatic) {
  // ADIS16465-like white noise: ARW 0.1 deg/√h, VRW 0.1 m/s/√h; per-sample rate σ at 200 Hz is 4.1e-4 rad/s and
  // 0.024 m/s^2, well below the 0.002 rad/s and 0.1 m/s^2 thresholds.
  const double arw = 0.1 * kDegToRad / 60.0, vrw = 0.1 / 60.0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const std::vector<ImuSample> win = staticWindow(arw, vrw, seed);
    const ZeroVelocityResult r = detectZeroVelocity(win, {}, kLat);
    ASSERT_TRUE(r.is_static) << seed;
    EXPECT_NEAR(r.gyro_std.mean(), arw / std::sqrt(kDt), 0.2 * arw / std::sqrt(kDt));
    // Roll/pitch error ≈ VRW / (g √T) ≈ 1.7e-4 rad (1σ) over 1 s; 5σ bound.
    EXPECT_LT(std::abs(r.roll - kRpy.x()), 1e-3) << seed;
    EXPECT_LT(std::abs(r.pitch - kRpy.y()), 1e-3) << seed;
  }
}

TEST(ZeroVelocity, MovingIsNotStatic) {
  const LocalFrame frame(Geodetic{kLat, 114.0 * kDegToRad, 20.0});
  auto truth = [](double t) { return test::movingTruth(t); };
  std::vector<ImuSample> win;
  for (int k = 1; k <= 200; ++k) win.push_back(test::exactSample(frame, truth, (k - 1) * kDtNs, k * kDtNs));
  const ZeroVelocityResult r = detectZeroVelocity(win);
  EXPECT_FALSE(r.is_static);
  // A slow vibration of 0.2 m/s^2 amplitude alone breaks the accelerometer test; a 0.005 rad/s sway the gyro test.
  std::vector<ImuSample> vib = staticWindow(0.0, 0.0, 1);
  std::vector<ImuSample> sway = vib;
  for (size_t k = 0; k < vib.size(); ++k) {
    vib[k].dvel.x() += 0.2 * std::sin(2.0 * kPi * 3.0 * k * kDt) * kDt;
    sway[k].dtheta.z() += 0.005 * std::sin(2.0 * kPi * 1.0 * k * kDt) * kDt;
  }
  const ZeroVelocityResult rv = detectZeroVelocity(vib);
  EXPECT_FALSE(rv.is_static);
  EXPECT_GT(rv.accel_std.x(), 0.1);
  const ZeroVelocityResult rs = detectZeroVelocity(sway);
  EXPECT_FALSE(rs.is_static);
  EXPECT_GT(rs.gyro_std.z(), 0.002);
  // Configurable thresholds.
  ZeroVelocityOptions loose;
  loose.accel_std_threshold = 0.5;
  EXPECT_TRUE(detectZeroVelocity(vib, loose).is_static);
}

TEST(ZeroVelocity, TooFewSamplesAndBadOptions) {
  const std::vector<ImuSample> win = staticWindow(0.0, 0.0, 1, 19);
  EXPECT_FALSE(detectZeroVelocity(win).is_static);
  ZeroVelocityOptions o;
  o.min_samples = 10;
  EXPECT_TRUE(detectZeroVelocity(win, o).is_static);
  o.gyro_std_threshold = 0.0;
  EXPECT_THROW(o.validate(), InputError);
  o = ZeroVelocityOptions{};
  o.min_samples = 1;
  EXPECT_THROW(o.validate(), InputError);
  EXPECT_NO_THROW(ZeroVelocityOptions{}.validate());
}

}  // namespace
}  // namespace gvins
