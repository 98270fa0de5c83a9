#include "gvins/simulator/simulator.h"

#include <algorithm>
#include <cmath>

#include "gvins/common/error.h"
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
}  // namespace

// The scenario's measurements one at a time, in time order per sensor, from the truth as it goes: the one
// generator of the simulated data (the whole-data Simulator drains it into SimulatedData; the streamed one hands
// its records straight to the stream). Each sensor's random streams are its own, so the order in which the sensors
// are drained does not change a number.
class Simulator::Generator {
 public:
  Generator(const Scenario& sc, const TruthTrajectory& truth)
      : sc_(sc),
        truth_(truth),
        dt_(1.0 / sc.imu.rate),
        step_(static_cast<TimeNs>(std::llround(kNsPerSecond * dt_))),
        clock_(sc.imu.clock, dt_, truth.startTime(), truth.duration(), sc.seed, "imu.clock"),
        // The bias processes advance over the true sample interval (the nominal one on a clean clock).
        err_(sc.imu.truth, dt_ / (1.0 + sc.imu.clock.drift), sc.seed),
        gnss_model_(sc.gnss, sc.seed) {
    if (sc.odometer.enabled) {
      // The odometer rides at the true sampling instants (in imu.txt it shares the IMU record's fate below).
      odo_in_imu_ = sc.odometer.in_imu;
      odo_ = std::make_unique<OdometerModel>(sc, odo_in_imu_ ? dt_ : 1.0 / sc.odometer.rate);
      odo_step_ = static_cast<TimeNs>(std::llround(kNsPerSecond / sc.odometer.rate));
      odo_t_ = truth.startTime() + odo_step_;
    }
    if (sc.gnss.enabled) gnss_t_ = firstGnssEpoch(sc, truth.startTime(), &gnss_step_);
  }

  size_t imuSamples() const { return clock_.size(); }
  const ClockLogCounts& imuLog() const { return clock_.counts(); }

  /// The next record of the IMU log (imu.txt's), with the true end instant of its interval; `error`, when given,
  /// receives the true error of every sample the sensor took up to it (dropped ones included).
  bool nextImu(ImuSample* out, TimeNs* true_time, std::vector<ImuErrorTruth>* error = nullptr) {
    while (copies_left_ == 0) {
      ClockSample c;
      if (!clock_.next(&c)) return false;
      Eigen::Vector3d th, dv;
      exactImuIncrement(truth_, c.t_begin, c.t_end, &th, &dv);
      if (error) {
        ImuErrorTruth et;
        et.t = c.true_time;
        et.gyro_bias = err_.gyroBias();
        et.accel_bias = err_.accelBias();
        et.gyro_scale = err_.gyroScale();
        et.accel_scale = err_.accelScale();
        error->push_back(et);
      }
      ImuSample s;
      s.t = c.stamp;
      s.dt = dt_;
      err_.apply(th, dv, &s.dtheta, &s.dvel);
      if (odo_ && odo_in_imu_) s.odometer_speed = odo_->next(truth_.atTime(c.true_time));
      taken_ = s;
      taken_true_time_ = c.true_time;
      copies_left_ = c.copies;
      first_copy_ = true;
    }
    ImuSample r = taken_;
    if (have_previous_) {
      if (!first_copy_) {
        r.dt = previous_.dt;  // a duplicated line is an exact copy
      } else if (r.t - previous_.t != step_) {
        r.dt = nsToSeconds(r.t - previous_.t);  // as a reader of imu.txt sees it
      }
    }
    first_copy_ = false;
    --copies_left_;
    previous_ = r;
    have_previous_ = true;
    *out = r;
    *true_time = taken_true_time_;
    return true;
  }

  /// The next GNSS epoch (outages included), without the truth: its state, error and reported σ.
  bool nextGnssEpoch(GnssEpochTruth* epoch, Eigen::Vector3d* sigma) {
    if (!sc_.gnss.enabled || gnss_t_ > truth_.endTime()) return false;
    *epoch = gnss_model_.next(truthTimeOf(truth_, gnss_t_), sigma);
    epoch->t = gnss_t_;
    gnss_t_ += gnss_step_;
    return true;
  }

  /// The fix of an epoch with a fix state, from the truth at its time; positions at the resolution of gnss.pos
  /// (gnssPositionAsStored), as a receiver log has them.
  GnssFix fixOf(const GnssEpochTruth& epoch, const Eigen::Vector3d& sigma) const {
    GnssFix fix = gnssFix(sc_, truth_.atTime(epoch.t), epoch, sigma);
    fix.position = gnssPositionAsStored(fix.position);
    return fix;
  }

  /// The next sample of odometer.txt (none when the odometer rides in imu.txt or is off).
  bool nextOdometer(OdometerSample* out) {
    if (!odo_ || odo_in_imu_ || odo_t_ > truth_.endTime()) return false;
    out->t = odo_t_;
    out->speed = odo_->next(truth_.atTime(odo_t_));
    odo_t_ += odo_step_;
    return true;
  }

 private:
  const Scenario& sc_;
  const TruthTrajectory& truth_;
  double dt_;
  TimeNs step_;
  ClockScheduler clock_;
  ImuErrorModel err_;
  GnssErrorModel gnss_model_;
  TimeNs gnss_t_ = 0, gnss_step_ = 1;
  std::unique_ptr<OdometerModel> odo_;
  bool odo_in_imu_ = false;
  TimeNs odo_t_ = 0, odo_step_ = 1;
  // The sample being logged: its record, how many copies are still to come, the record before.
  ImuSample taken_, previous_;
  TimeNs taken_true_time_ = 0;
  int copies_left_ = 0;
  bool first_copy_ = false, have_previous_ = false;
};

namespace {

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

// The same merge over the generator, each sensor one record ahead: nothing is held but those three records.
class Simulator::GeneratedStream final : public MeasurementStream {
 public:
  GeneratedStream(const Scenario& sc, const TruthTrajectory& truth, GeneratedRecordSink* sink)
      : gen_(sc, truth), sink_(sink) {
    nextImu();
    nextOdometer();
    peekGnss();
  }
  std::optional<Measurement> next() override {
    const TimeNs kEnd = INT64_MAX;
    const TimeNs ti = has_imu_ ? imu_.t : kEnd;
    const TimeNs to = has_odo_ ? odo_.t : kEnd;
    const TimeNs tg = has_gnss_ ? gnss_.t : kEnd;
    if (ti == kEnd && to == kEnd && tg == kEnd) return std::nullopt;
    if (ti <= to && ti <= tg) {
      Measurement m(imu_);
      nextImu();
      return m;
    }
    if (to <= tg) {
      Measurement m(odo_);
      nextOdometer();
      return m;
    }
    const GnssFix fix = gen_.fixOf(gnss_, gnss_sigma_);
    if (sink_) sink_->gnssFix(fix);
    peekGnss();
    return Measurement(fix);
  }

 private:
  void nextImu() {
    TimeNs true_time = 0;
    if (!sink_) {
      has_imu_ = gen_.nextImu(&imu_, &true_time);
      return;
    }
    errors_.clear();  // the samples taken up to this record (one, or none for a duplicate, or a lost block's)
    has_imu_ = gen_.nextImu(&imu_, &true_time, &errors_);
    for (const ImuErrorTruth& e : errors_) sink_->imuSampleTaken(e);
    if (has_imu_) {
      sink_->imuRecord(imu_);
    } else {
      sink_->imuLogEnded(gen_.imuLog());
    }
  }
  void nextOdometer() {
    has_odo_ = gen_.nextOdometer(&odo_);
    if (has_odo_ && sink_) sink_->odometer(odo_);
  }
  // The next epoch with a fix: its time orders the merge; the truth is asked for its position only when it is read.
  void peekGnss() {
    has_gnss_ = false;
    while (gen_.nextGnssEpoch(&gnss_, &gnss_sigma_)) {
      if (sink_) sink_->gnssEpoch(gnss_);
      if (gnss_.state == GnssFixState::kNone) continue;
      has_gnss_ = true;
      return;
    }
  }
  Generator gen_;
  GeneratedRecordSink* sink_ = nullptr;
  std::vector<ImuErrorTruth> errors_;
  ImuSample imu_;
  OdometerSample odo_;
  GnssEpochTruth gnss_;
  Eigen::Vector3d gnss_sigma_ = Eigen::Vector3d::Zero();
  bool has_imu_ = false, has_odo_ = false, has_gnss_ = false;
};

Simulator::Simulator(Scenario scenario, const ProgressCallback& progress, SimulatorStorage storage,
                     double streamed_window_s)
    : scenario_(std::move(scenario)), storage_(storage) {
  // The IMU log is made through a lost block (its error processes go on) before the odometer or a fix inside it
  // asks the truth: the window reaches back over the longest one too.
  double longest_lost = 0.0;
  for (const ClockWindow& w : scenario_.imu.clock.lost_blocks) longest_lost = std::max(longest_lost, w.length);
  streamed_window_s += longest_lost;
  ProgressCallback truth_cb = progress;  // a mutable copy to hand through CVODE's void* user pointer
  truth_ = std::make_unique<TruthTrajectory>(
      scenario_, &truthProgress, &truth_cb,
      storage_ == SimulatorStorage::kStreamed ? TruthStorage::kStreamed : TruthStorage::kWhole, streamed_window_s);
  checkInsideRoute(scenario_, truth_->duration(), truth_->totalDistance());
  // A generated world's tree canopy degrades GNSS where the trees are: windows in time through s(t), found in one
  // forward walk; a streamed truth must stay at its start for the stream, so that walk takes a truth of its own.
  if (scenario_.world.enabled) {
    const std::vector<GnssDegraded> canopy = storage_ == SimulatorStorage::kStreamed
                                                 ? world::canopyWindows(scenario_)
                                                 : world::canopyWindows(scenario_, *truth_);
    for (const GnssDegraded& w : canopy) scenario_.gnss.degraded.push_back(w);
  }
  sensors_ = parseSensorsConfig(sensorsConfigToYaml(sensorsConfigOf(scenario_)), scenario_.file + " (sensors.yaml)");
  if (storage_ == SimulatorStorage::kStreamed) {
    if (progress) progress(1.0, "done");
    return;
  }
  Generator gen(scenario_, *truth_);
  const size_t n = gen.imuSamples();
  data_.imu.reserve(n);
  data_.imu_true_time.reserve(n);
  data_.imu_error.reserve(n);
  ImuSample s;
  TimeNs true_time = 0;
  size_t reported = 0;
  while (gen.nextImu(&s, &true_time, &data_.imu_error)) {
    data_.imu.push_back(s);
    data_.imu_true_time.push_back(true_time);
    const size_t k = data_.imu_error.size();
    if (progress && k / 40000 > reported) {
      reported = k / 40000;
      progress(0.5 + 0.4 * static_cast<double>(k) / static_cast<double>(n), "imu");
    }
  }
  data_.imu_log = gen.imuLog();
  GnssEpochTruth epoch;
  Eigen::Vector3d sigma;
  while (gen.nextGnssEpoch(&epoch, &sigma)) {
    data_.gnss_truth.push_back(epoch);
    if (epoch.state != GnssFixState::kNone) data_.gnss.push_back(gen.fixOf(epoch, sigma));
  }
  if (progress) progress(0.95, "gnss");
  OdometerSample o;
  while (gen.nextOdometer(&o)) data_.odometer.push_back(o);
  if (progress) progress(1.0, "done");
}

Simulator::~Simulator() = default;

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

std::unique_ptr<MeasurementStream> Simulator::stream() const {
  if (storage_ == SimulatorStorage::kStreamed) return std::make_unique<GeneratedStream>(scenario_, *truth_, nullptr);
  return std::make_unique<SimulatedStream>(data_);
}

std::unique_ptr<MeasurementStream> Simulator::stream(GeneratedRecordSink* sink) const {
  GVINS_ASSERT(storage_ == SimulatorStorage::kStreamed, "a whole simulation's records are in data()");
  return std::make_unique<GeneratedStream>(scenario_, *truth_, sink);
}

bool scenarioHasCamera(const Scenario& sc) { return sc.camera.IsDefined() && !sc.camera.IsNull(); }

}  // namespace gvins::sim
