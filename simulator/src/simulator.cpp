#include "gvins/simulator/simulator.h"

#include <algorithm>
#include <cmath>

#include "gvins/common/io/gnss_file.h"
#include "gvins/simulator/clock_artifacts.h"
#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/world/world_generator.h"

namespace gvins::sim {

namespace {
void truthProgress(double f, void* user) {
  const auto* cb = static_cast<ProgressCallback*>(user);
  if (*cb) (*cb)(0.5 * f, "truth");
}

// Merges the vectors in time order; at equal times IMU, odometer, GNSS (measurement_stream.h).
class SimulatedStream final : public MeasurementStream {
 public:
  explicit SimulatedStream(const SimulatedData& d) : d_(d) {}
  std::optional<Measurement> next() override {
    const TimeNs kEnd = INT64_MAX;
    const TimeNs ti = i_ < d_.imu.size() ? d_.imu[i_].t : kEnd;
    const TimeNs to = o_ < d_.odometer.size() ? d_.odometer[o_].t : kEnd;
    const TimeNs tg = g_ < d_.gnss.size() ? d_.gnss[g_].t : kEnd;
    if (ti == kEnd && to == kEnd && tg == kEnd) return std::nullopt;
    if (ti <= to && ti <= tg) return Measurement(d_.imu[i_++]);
    if (to <= tg) return Measurement(d_.odometer[o_++]);
    return Measurement(d_.gnss[g_++]);
  }

 private:
  const SimulatedData& d_;
  size_t i_ = 0, o_ = 0, g_ = 0;
};
}  // namespace

Simulator::Simulator(Scenario scenario, const ProgressCallback& progress) : scenario_(std::move(scenario)) {
  ProgressCallback truth_cb = progress;  // a mutable copy to hand through CVODE's void* user pointer
  truth_ = std::make_unique<TruthTrajectory>(scenario_, &truthProgress, &truth_cb);
  checkInsideRoute(scenario_, truth_->duration(), truth_->totalDistance());
  // A generated world's tree canopy degrades GNSS where the trees are: windows in time through s(t).
  for (const GnssDegraded& w : world::canopyWindows(scenario_, *truth_)) scenario_.gnss.degraded.push_back(w);
  const ClockArtifacts& clock = scenario_.imu.clock;
  const double dt = 1.0 / scenario_.imu.rate;
  const TimeNs step = static_cast<TimeNs>(std::llround(kNsPerSecond * dt));
  // Every sample the sensor takes, on its own clock; the log below keeps what the artefacts let through.
  const std::vector<ClockSample> schedule =
      clockSchedule(clock, dt, truth_->startTime(), truth_->duration(), scenario_.seed, "imu.clock");
  const size_t n = schedule.size();
  // The bias processes advance over the true sample interval (the nominal one on a clean clock).
  ImuErrorModel err(scenario_.imu.truth, dt / (1.0 + clock.drift), scenario_.seed);
  std::vector<ImuSample> taken;
  taken.reserve(n);
  data_.imu_error.reserve(n);
  std::vector<TimeNs> true_times;
  true_times.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    const ClockSample& c = schedule[k];
    Eigen::Vector3d th, dv;
    exactImuIncrement(*truth_, c.t_begin, c.t_end, &th, &dv);
    ImuErrorTruth et;
    et.t = c.true_time;
    et.gyro_bias = err.gyroBias();
    et.accel_bias = err.accelBias();
    et.gyro_scale = err.gyroScale();
    et.accel_scale = err.accelScale();
    ImuSample s;
    s.t = c.stamp;
    s.dt = dt;
    err.apply(th, dv, &s.dtheta, &s.dvel);
    taken.push_back(s);
    data_.imu_error.push_back(et);
    true_times.push_back(c.true_time);
    if (progress && (k + 1) % 40000 == 0) progress(0.5 + 0.4 * static_cast<double>(k + 1) / n, "imu");
  }
  simulateGnss(scenario_, *truth_, &data_.gnss, &data_.gnss_truth);
  for (GnssFix& g : data_.gnss) g.position = gnssPositionAsStored(g.position);
  if (progress) progress(0.95, "gnss");
  // The odometer rides at the true sampling instants (in imu.txt it shares the IMU record's fate below).
  data_.odometer = simulateOdometer(scenario_, *truth_, true_times);
  if (scenario_.odometer.enabled && scenario_.odometer.in_imu) {
    for (size_t k = 0; k < taken.size(); ++k) taken[k].odometer_speed = data_.odometer[k].speed;
    data_.odometer.clear();
  }
  std::vector<size_t> source;
  data_.imu = loggedRecords(schedule, taken, &source);
  data_.imu_log = countLog(schedule);
  data_.imu_true_time.reserve(source.size());
  for (size_t i = 0; i < data_.imu.size(); ++i) {
    data_.imu_true_time.push_back(schedule[source[i]].true_time);
    if (i == 0) continue;
    if (source[i] == source[i - 1]) {
      data_.imu[i].dt = data_.imu[i - 1].dt;  // a duplicated line is an exact copy
    } else if (data_.imu[i].t - data_.imu[i - 1].t != step) {
      data_.imu[i].dt = nsToSeconds(data_.imu[i].t - data_.imu[i - 1].t);  // as a reader of imu.txt sees it
    }
  }
  sensors_ = parseSensorsConfig(sensorsConfigToYaml(sensorsConfigOf(scenario_)), scenario_.file + " (sensors.yaml)");
  if (progress) progress(1.0, "done");
}

namespace {
// The estimator's camera section: the assumed calibration (the truth unless the scenario's camera.assumed
// overrides it); the frames are rendered with the true one.
CameraConfig cameraConfigOf(const render::CameraSimConfig& cam) {
  CameraConfig c;
  c.intrinsics = cam.assumed.intrinsics;
  c.q_b_c = Eigen::Quaterniond(cam.assumed.T_b_c.linear()).normalized();
  c.t_b_c = cam.assumed.T_b_c.translation();
  c.td = cam.assumed.td;
  return c;
}
}  // namespace

SensorsConfig sensorsConfigOf(const Scenario& sc) {
  SensorsConfig c;
  c.imu.rate_hz = sc.imu.rate;
  c.imu.noise = sc.imu.assumed.noise;
  c.gps_week = sc.start_week;
  c.origin = sc.origin;  // truth.txt is in NED at the scenario origin
  if (sc.gnss.enabled) {
    gvins::GnssConfig g;
    g.lever_arm_b = sc.vehicle.antenna_lever_b;
    // The slowly varying (Gauss-Markov) share of an RTK-fixed fix's horizontal error variance, as the receiver
    // states it honestly (the reported-σ mode scales both parts alike).
    const GnssStateError& e = sc.gnss.fixed;
    const double total = e.white_h * e.white_h + e.gm_h * e.gm_h;
    g.correlated_variance_fraction = total > 0.0 ? std::min(e.gm_h * e.gm_h / total, 0.99) : 0.0;
    c.gnss = g;
  }
  if (sc.odometer.enabled) {
    gvins::OdometerConfig o;
    o.lever_arm_b = sc.vehicle.odometer_lever_b;
    // The simulated vehicle has zero sideslip at the IMU centre (truth_trajectory.cpp), not at the odometer.
    o.nhc_lever_arm_b = Eigen::Vector3d::Zero();
    c.odometer = o;
  }
  if (sc.camera.IsDefined() && !sc.camera.IsNull())
    c.camera = cameraConfigOf(render::loadCameraSimConfig(sc.camera, sc.file, "sensors.camera"));
  return c;
}

std::unique_ptr<MeasurementStream> Simulator::stream() const { return std::make_unique<SimulatedStream>(data_); }

}  // namespace gvins::sim
