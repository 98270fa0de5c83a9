// Sensor error terms one at a time: scale factor, misalignment, g-sensitivity, saturation, quantization,
// odometer scale and slips; and the Wuhan replay route (skipped when the recording is not available).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gvins/common/rotation.h"
#include "gvins/simulator/sensor_models.h"
#include "gvins/simulator/simulator.h"

namespace gvins::sim {
namespace {

TEST(ImuErrorTerms, ScaleMisalignmentAndGSensitivity) {
  ImuErrorProfile p;
  p.noise.gyro_scale_std = 1e-3;
  p.accel_scale = 2e-3;
  p.noise.gyro_misalignment_std = 1e-3;
  p.gyro_g_sensitivity = 1e-5;
  ImuErrorModel m(p, 0.005, 7);
  const Eigen::Vector3d th_true(1e-3, -2e-3, 5e-4), dv_true(0.01, 0.0, -0.049);
  Eigen::Vector3d th, dv;
  m.apply(th_true, dv_true, &th, &dv);
  const Eigen::Matrix3d Mg = m.gyroMatrix();
  EXPECT_GT((Mg - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-5);
  // No white noise or bias configured: only the matrix and g-sensitivity act.
  const Eigen::Vector3d g_sens = th - Mg * th_true;
  EXPECT_LT(g_sens.norm(), 5e-5 * (dv_true.norm() / 0.005) * 0.005);
  EXPECT_LT((dv - m.accelMatrix() * dv_true).norm(), 1e-15);
  EXPECT_LT((m.accelScale() - (m.accelMatrix().diagonal().array() - 1.0).matrix()).norm(), 1e-18);
}

TEST(ImuErrorTerms, QuantizationCarriesTheResidual) {
  ImuErrorProfile p;
  p.gyro_quantum = 1e-6;
  p.accel_quantum = 1e-4;
  ImuErrorModel m(p, 0.005, 1);
  Eigen::Vector3d sum_in = Eigen::Vector3d::Zero(), sum_out = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_vin = Eigen::Vector3d::Zero(), sum_vout = Eigen::Vector3d::Zero();
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d th_true(3.3e-7 * std::sin(k * 0.01), 1.7e-6, -4.2e-7);
    const Eigen::Vector3d dv_true(1.3e-5, -2.2e-4, -0.049);
    Eigen::Vector3d th, dv;
    m.apply(th_true, dv_true, &th, &dv);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(th[i] / p.gyro_quantum, std::round(th[i] / p.gyro_quantum), 1e-6);
      EXPECT_NEAR(dv[i] / p.accel_quantum, std::round(dv[i] / p.accel_quantum), 1e-6);
    }
    sum_in += th_true;
    sum_out += th;
    sum_vin += dv_true;
    sum_vout += dv;
  }
  // Nothing is lost: the running sums differ by less than one count.
  EXPECT_LE((sum_in - sum_out).cwiseAbs().maxCoeff(), 0.5 * p.gyro_quantum + 1e-15);
  EXPECT_LE((sum_vin - sum_vout).cwiseAbs().maxCoeff(), 0.5 * p.accel_quantum + 1e-12);
}

TEST(ImuErrorTerms, Saturation) {
  ImuErrorProfile p;
  p.gyro_saturation = 1.0;    // rad/s
  p.accel_saturation = 20.0;  // m/s^2
  ImuErrorModel m(p, 0.005, 1);
  Eigen::Vector3d th, dv;
  m.apply(Eigen::Vector3d(0.01, -0.002, 0.0), Eigen::Vector3d(0.2, 0.0, -0.049), &th, &dv);
  EXPECT_DOUBLE_EQ(th.x(), 0.005);   // 2 rad/s clamped to 1 rad/s
  EXPECT_DOUBLE_EQ(th.y(), -0.002);  // within range
  EXPECT_DOUBLE_EQ(dv.x(), 0.1);     // 40 m/s^2 clamped to 20
}

TEST(OdometerModel, ScaleAndSlipWindows) {
  Scenario sc = loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml");
  sc.odometer.white = 0.0;
  sc.odometer.quantum = 0.0;
  sc.odometer.scale_std = 0.0;
  sc.odometer.scale_drift_std = 0.0;
  sc.odometer.slips = {{40.0, 5.0}};
  sc.odometer.slip_factor = 0.25;
  const Simulator sim(sc);
  int inside = 0;
  for (const OdometerSample& o : sim.data().odometer) {
    const TruthState s = sim.truth().atTime(o.t);
    const double v = trueOdometerSpeed(s, sc.vehicle.odometer_lever_b);
    const bool slip = s.time >= 40.0 && s.time < 45.0;
    EXPECT_NEAR(o.speed, slip ? 1.25 * v : v, 1e-12) << s.time;
    inside += slip;
  }
  EXPECT_EQ(inside, 250);  // 5 s at 50 Hz
}

TEST(OdometerModel, ScaleErrorHasItsSize) {
  Scenario sc = loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml");
  sc.odometer.white = 0.0;
  sc.odometer.quantum = 0.0;
  sc.odometer.scale_drift_std = 0.0;
  sc.odometer.scale_std = 0.01;
  double sum2 = 0.0;
  const int seeds = 200;
  const TruthTrajectory truth(sc);  // the truth does not depend on the seed here (no vibration)
  for (int k = 0; k < seeds; ++k) {
    sc.seed = 100 + k;
    const std::vector<OdometerSample> odo = simulateOdometer(sc, truth, {});
    // A sample at cruise speed: measured / true - 1 is the scale error.
    const OdometerSample& o = odo[odo.size() / 2];
    const double v = trueOdometerSpeed(truth.atTime(o.t), sc.vehicle.odometer_lever_b);
    ASSERT_GT(v, 0.5);
    sum2 += (o.speed / v - 1.0) * (o.speed / v - 1.0);
  }
  EXPECT_NEAR(std::sqrt(sum2 / seeds) / 0.01, 1.0, 0.15);
}

std::string wuhanFile() {
  for (const std::string& c :
       {std::string(GVINS_SOURCE_DIR) + "/../shared/data/wuhan_rtk_1616s.pos",
        std::string(std::getenv("GVINS_DATA_DIR") ? std::getenv("GVINS_DATA_DIR") : "") + "/wuhan_rtk_1616s.pos"}) {
    if (std::filesystem::exists(c)) return c;
  }
  return "";
}

/// How far the replayed truth lies from the recorded positions of FILE at the same SOW (scenario SOW = recorded
/// SOW by construction), over the recorded epochs up to `until_s` seconds after the static start.
struct TrackAgreement {
  double mean_m = 0.0, worst_m = 0.0, max_speed_mps = 0.0;
  int epochs = 0;
};
TrackAgreement compareWithRecording(const Scenario& sc, const TruthTrajectory& truth, const std::string& file,
                                    double until_s) {
  std::ifstream in(file);
  std::string line;
  const LocalFrame& f = truth.frame();
  TrackAgreement a;
  double sum = 0.0;
  while (std::getline(in, line)) {
    if (line.rfind('#', 0) == 0) continue;  // an excerpt's header
    std::istringstream ls(line);
    double sow, lat, lon, h;
    if (!(ls >> sow >> lat >> lon >> h)) continue;
    const double rel = sow - sc.start_sow;
    if (rel > sc.route.static_start + until_s) break;
    const TruthState s = truth.at(rel);
    const Eigen::Vector3d rec = f.toLocal(Geodetic{lat * kDegToRad, lon * kDegToRad, h});
    const double d = (rec.head<2>() - s.p_w.head<2>()).norm();
    a.worst_m = std::max(a.worst_m, d);
    sum += d;
    a.max_speed_mps = std::max(a.max_speed_mps, s.speed);
    ++a.epochs;
  }
  a.mean_m = a.epochs > 0 ? sum / a.epochs : 0.0;
  return a;
}

TEST(WuhanReplay, FollowsTheRecordedTrack) {
  const std::string file = wuhanFile();
  if (file.empty()) GTEST_SKIP() << "wuhan_rtk_1616s.pos not found (../shared/data or $GVINS_DATA_DIR)";
  Scenario sc = loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/wuhan_replay.yaml");
  sc.route.replay_file = file;
  sc.route.replay_max_duration = 400.0;  // keeps the unit test short; the full replay is a CLI run
  const TruthTrajectory truth(sc);
  const TrackAgreement a = compareWithRecording(sc, truth, file, 380.0);
  ASSERT_GT(a.epochs, 300);
  std::printf("Wuhan replay (first 380 s): mean %.2f m, worst %.2f m from the recording; max speed %.1f m/s\n",
              a.mean_m, a.worst_m, a.max_speed_mps);
  EXPECT_LT(a.mean_m, 1.0);
  EXPECT_LT(a.worst_m, 5.0);
  EXPECT_GT(a.max_speed_mps, 10.0);
}

// The CI cut of the Wuhan world replays the excerpt shipped in scenarios/data (its header comment included, which
// the .pos reader skips) and follows it as closely as the whole replay follows the whole track. Its last 3 s are
// left out, as the whole replay's test leaves out its end: the driver brakes to a stop at the end of the path
// while the recording still drives at 5-6 m/s (it falls 2.8 and 7.5 m behind at the last two epochs).
TEST(WuhanReplay, CiCutFollowsItsShippedExcerpt) {
  const Scenario sc = loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_wuhan_world.yaml");
  const TruthTrajectory truth(sc);
  const TrackAgreement a = compareWithRecording(sc, truth, sc.route.replay_file, 85.0);
  EXPECT_EQ(a.epochs, 86);  // SOW 357809-357894 of the excerpt's 357809-357897
  std::printf("ci_wuhan_world: mean %.2f m, worst %.2f m from its excerpt; max speed %.1f m/s\n", a.mean_m,
              a.worst_m, a.max_speed_mps);
  EXPECT_LT(a.mean_m, 1.0);
  EXPECT_LT(a.worst_m, 5.0);
  EXPECT_GT(a.max_speed_mps, 10.0);
}

// The shipped excerpt is what its header says: rows 337-425 of the recorded track, unchanged.
TEST(WuhanReplay, ShippedExcerptIsRowsOfTheRecordedTrack) {
  const std::string file = wuhanFile();
  if (file.empty()) GTEST_SKIP() << "wuhan_rtk_1616s.pos not found (../shared/data or $GVINS_DATA_DIR)";
  std::vector<std::string> rows, excerpt;
  std::string line;
  for (std::ifstream in(file); std::getline(in, line);) rows.push_back(line);
  for (std::ifstream in(std::string(GVINS_SOURCE_DIR) + "/scenarios/data/wuhan_rtk_excerpt_357809_357897.pos");
       std::getline(in, line);) {
    if (line.rfind('#', 0) != 0) excerpt.push_back(line);
  }
  ASSERT_GE(rows.size(), 425u);
  EXPECT_EQ(excerpt, std::vector<std::string>(rows.begin() + 336, rows.begin() + 425));
}

}  // namespace
}  // namespace gvins::sim
