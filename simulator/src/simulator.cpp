#include "gvins/simulator/simulator.h"

#include <cmath>

namespace gvins::sim {

namespace {
void truthProgress(double f, void* user) {
  const auto* cb = static_cast<const ProgressCallback*>(user);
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
  truth_ = std::make_unique<TruthTrajectory>(scenario_, &truthProgress, const_cast<ProgressCallback*>(&progress));
  const double dt = 1.0 / scenario_.imu.rate;
  const TimeNs step = static_cast<TimeNs>(std::llround(kNsPerSecond * dt));
  const long n = static_cast<long>(std::floor(truth_->duration() / dt + 1e-9));
  ImuErrorModel err(scenario_.imu.truth, dt, scenario_.seed);
  data_.imu.reserve(n);
  data_.imu_error.reserve(n);
  std::vector<TimeNs> times;
  times.reserve(n);
  for (long k = 1; k <= n; ++k) {
    Eigen::Vector3d th, dv;
    exactImuIncrement(*truth_, (k - 1) * dt, k * dt, &th, &dv);
    ImuErrorTruth et;
    et.t = truth_->startTime() + k * step;
    et.gyro_bias = err.gyroBias();
    et.accel_bias = err.accelBias();
    et.gyro_scale = err.gyroScale();
    et.accel_scale = err.accelScale();
    ImuSample s;
    s.t = et.t;
    s.dt = dt;
    err.apply(th, dv, &s.dtheta, &s.dvel);
    data_.imu.push_back(s);
    data_.imu_error.push_back(et);
    times.push_back(s.t);
    if (progress && k % 40000 == 0) progress(0.5 + 0.4 * k / n, "imu");
  }
  simulateGnss(scenario_, *truth_, &data_.gnss, &data_.gnss_truth);
  if (progress) progress(0.95, "gnss");
  data_.odometer = simulateOdometer(scenario_, *truth_, times);
  if (scenario_.odometer.enabled && scenario_.odometer.in_imu) {
    for (size_t k = 0; k < data_.imu.size(); ++k) data_.imu[k].odometer_speed = data_.odometer[k].speed;
    data_.odometer.clear();
  }
  if (progress) progress(1.0, "done");
}

std::unique_ptr<MeasurementStream> Simulator::stream() const { return std::make_unique<SimulatedStream>(data_); }

}  // namespace gvins::sim
