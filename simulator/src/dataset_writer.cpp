// Dataset folder writer (DESIGN §4): the line formats of common/io (imu.txt, gnss.pos, odometer.txt, truth.nav,
// truth_imu_err.txt), sensors.yaml's writer, the TUM line (truth.txt), plus the simulator's own gnss_truth.txt and
// manifest.yaml; with a camera, the rendered frames (cam0/ + cam0.txt). One writer (DatasetWriter), fed record by
// record by a streamed simulation or from a whole one's vectors.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <utility>

#include <sundials/sundials_config.h>
#include <yaml-cpp/yaml.h>

#include "gvins/common/error.h"
#include "gvins/common/io/camera_file.h"
#include "gvins/common/io/dataset_writer.h"
#include "gvins/common/io/gnss_file.h"
#include "gvins/common/io/imu_file.h"
#include "gvins/common/io/odometer_file.h"
#include "gvins/common/io/tum_trajectory.h"
#include "gvins/common/rotation.h"
#include "gvins/common/units.h"
#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/dataset_writer.h"
#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/render/camera_simulator.h"
#include "gvins/simulator/render/image_io.h"
#include "gvins/simulator/render/scene.h"
#include "gvins/simulator/simulator.h"

namespace gvins::sim {

namespace {
double sowOf(TimeNs t) { return toWeekSow(t).sow; }

// One error term: its continuous value with units and the per-sample value at the IMU interval dt.
void emitTerm(YAML::Emitter& e, const char* name, double continuous, const char* unit, double per_sample,
              const char* sample_unit) {
  e << YAML::Key << name << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "continuous" << YAML::Value << continuous << YAML::Key << "unit" << YAML::Value << unit;
  e << YAML::Key << "per_sample" << YAML::Value << per_sample << YAML::Key << "per_sample_unit" << YAML::Value
    << sample_unit;
  e << YAML::EndMap;
}

void emitVector(YAML::Emitter& e, const char* key, const Eigen::Vector3d& v) {
  e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
}

// One camera calibration (manifest camera_truth / camera_assumed), in the scenario's units.
void emitCameraCalibration(YAML::Emitter& e, const render::CameraCalibration& c) {
  const CameraIntrinsics& k = c.intrinsics;
  e << YAML::BeginMap;
  const std::pair<const char*, double> values[] = {{"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy},
                                                   {"k1", k.k1}, {"k2", k.k2}, {"p1", k.p1}, {"p2", k.p2},
                                                   {"k3", k.k3}, {"td_ms", c.td / kMilliSecond}};
  for (const auto& [key, value] : values) e << YAML::Key << key << YAML::Value << value;
  e << YAML::Key << "T_b_c" << YAML::Value << YAML::Flow << YAML::BeginMap;
  emitVector(e, "translation", c.T_b_c.translation());
  emitVector(e, "rpy_deg", eulerFromRotation(c.T_b_c.linear()) / kDegToRad);
  e << YAML::EndMap << YAML::EndMap;
}

// Assumed minus true: what the estimator has to discover. The rotation is Log(R_b_c_true^T R_b_c_assumed), the
// right (camera-frame) perturbation of DESIGN §3; the translation is in the body frame.
void emitCameraCalibrationError(YAML::Emitter& e, const render::CameraCalibration& truth,
                                const render::CameraCalibration& assumed) {
  const CameraIntrinsics& a = assumed.intrinsics;
  const CameraIntrinsics& t = truth.intrinsics;
  const Eigen::Vector3d dphi = so3Log(truth.T_b_c.linear().transpose() * assumed.T_b_c.linear());
  const Eigen::Vector3d dp = assumed.T_b_c.translation() - truth.T_b_c.translation();
  e << YAML::BeginMap;
  emitVector(e, "translation_m", dp);
  e << YAML::Key << "translation_norm_m" << YAML::Value << dp.norm();
  emitVector(e, "rotation_deg", dphi / kDegToRad);
  e << YAML::Key << "rotation_angle_deg" << YAML::Value << dphi.norm() / kDegToRad;
  const std::pair<const char*, double> values[] = {
      {"td_ms", (assumed.td - truth.td) / kMilliSecond},
      {"fx", a.fx - t.fx}, {"fy", a.fy - t.fy}, {"cx", a.cx - t.cx}, {"cy", a.cy - t.cy}, {"k1", a.k1 - t.k1},
      {"k2", a.k2 - t.k2}, {"p1", a.p1 - t.p1}, {"p2", a.p2 - t.p2}, {"k3", a.k3 - t.k3}};
  for (const auto& [key, value] : values) e << YAML::Key << key << YAML::Value << value;
  e << YAML::EndMap;
}

void emitProfile(YAML::Emitter& e, const ImuErrorProfile& p, double dt) {
  const double sq = std::sqrt(dt);
  e << YAML::BeginMap;
  e << YAML::Key << "profile" << YAML::Value << p.name;
  emitTerm(e, "gyro_white", p.noise.gyro_arw / kDegPerSqrtHour, "deg/sqrt(h)", p.noise.gyro_arw * sq,
           "rad per increment (sigma of dtheta)");
  emitTerm(e, "accel_white", p.noise.accel_vrw / kMPerSPerSqrtHour, "m/s/sqrt(h)", p.noise.accel_vrw * sq,
           "m/s per increment (sigma of dvel)");
  emitTerm(e, "gyro_bias_gm_std", p.noise.gyro_bias_std / kDegPerHour, "deg/h (stationary sigma)",
           p.noise.gyro_bias_std * std::sqrt(1.0 - std::exp(-2.0 * dt / p.gyro_bias_gm_tau)),
           "rad/s driving sigma per sample");
  e << YAML::Key << "gyro_bias_gm_tau_s" << YAML::Value << p.gyro_bias_gm_tau;
  emitTerm(e, "accel_bias_gm_std", p.noise.accel_bias_std / kMilliGal, "mGal (stationary sigma)",
           p.noise.accel_bias_std * std::sqrt(1.0 - std::exp(-2.0 * dt / p.accel_bias_gm_tau)),
           "m/s^2 driving sigma per sample");
  e << YAML::Key << "accel_bias_gm_tau_s" << YAML::Value << p.accel_bias_gm_tau;
  emitTerm(e, "gyro_bias_rw", p.gyro_bias_rw / kDegPerHourPerSqrtHour, "deg/h/sqrt(h)", p.gyro_bias_rw * sq,
           "rad/s per sample");
  emitTerm(e, "accel_bias_rw", p.accel_bias_rw / kMilliGalPerSqrtHour, "mGal/sqrt(h)", p.accel_bias_rw * sq,
           "m/s^2 per sample");
  emitTerm(e, "gyro_turn_on", p.gyro_turn_on / kDegPerHour, "deg/h (sigma)", p.gyro_turn_on, "rad/s");
  emitTerm(e, "accel_turn_on", p.accel_turn_on / kMilliGal, "mGal (sigma)", p.accel_turn_on, "m/s^2");
  emitTerm(e, "gyro_scale", p.noise.gyro_scale_std / kPpm, "ppm (sigma)", p.noise.gyro_scale_std, "unitless");
  emitTerm(e, "accel_scale", p.accel_scale / kPpm, "ppm (sigma)", p.accel_scale, "unitless");
  emitTerm(e, "gyro_misalignment", p.noise.gyro_misalignment_std * kRadToDeg, "deg (sigma)", p.noise.gyro_misalignment_std, "rad");
  emitTerm(e, "accel_misalignment", p.accel_misalignment * kRadToDeg, "deg (sigma)", p.accel_misalignment, "rad");
  emitTerm(e, "gyro_quantum", p.gyro_quantum, "rad per count", p.gyro_quantum, "rad");
  emitTerm(e, "accel_quantum", p.accel_quantum, "m/s per count", p.accel_quantum, "m/s");
  emitTerm(e, "gyro_g_sensitivity", p.gyro_g_sensitivity / kDegPerHourPerG, "deg/h/g (sigma)",
           p.gyro_g_sensitivity, "rad/s per m/s^2");
  emitTerm(e, "gyro_saturation", p.gyro_saturation * kRadToDeg, "deg/s", p.gyro_saturation * dt, "rad per increment");
  emitTerm(e, "accel_saturation", p.accel_saturation / kStandardGravity, "g", p.accel_saturation * dt,
           "m/s per increment");
  e << YAML::EndMap;
}

// The clock artefacts of a log (scenario units) and what they did: samples taken and records written.
void emitClockArtifacts(YAML::Emitter& e, const ClockArtifacts& a, const ClockLogCounts& c) {
  e << YAML::BeginMap;
  e << YAML::Key << "active" << YAML::Value << a.active();
  e << YAML::Key << "offset_ms" << YAML::Value << a.offset / kMilliSecond;
  e << YAML::Key << "jitter_ms" << YAML::Value << a.jitter_std / kMilliSecond;
  e << YAML::Key << "drift_ppm" << YAML::Value << a.drift / kPpm;
  e << YAML::Key << "drop_rate" << YAML::Value << a.drop_rate;
  e << YAML::Key << "duplicate_rate" << YAML::Value << a.duplicate_rate;
  e << YAML::Key << "lost_blocks" << YAML::Value << YAML::BeginSeq;
  for (const ClockWindow& w : a.lost_blocks) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "start_s" << YAML::Value << w.start << YAML::Key << "length_s"
      << YAML::Value << w.length << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "samples_taken" << YAML::Value << c.taken;
  e << YAML::Key << "samples_dropped" << YAML::Value << c.dropped;
  e << YAML::Key << "samples_lost" << YAML::Value << c.lost;
  e << YAML::Key << "records_duplicated" << YAML::Value << c.duplicated;
  e << YAML::Key << "records_written" << YAML::Value << c.records;
  e << YAML::EndMap;
}


void writeText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p);
  if (!out) throw InputError(p.string(), 0, "", "cannot open for writing");
  out << text << "\n";
  out.flush();
  if (!out) throw InputError(p.string(), 0, "", "write failed");
}

// What the manifest counts: known only when the data have been made.
struct ManifestCounts {
  ClockLogCounts imu_log;
  size_t epochs = 0, fixes = 0;
  bool odometer = false, images = false;
};

void writeManifest(const Simulator& sim, const std::string& dir, const ManifestCounts& c) {
  namespace fs = std::filesystem;
  const Scenario& sc = sim.scenario();
  const TruthTrajectory& truth = sim.truth();
  const double dt = 1.0 / sc.imu.rate;
  const bool has_camera = scenarioHasCamera(sc);
  std::optional<render::CameraSimConfig> cam;
  if (has_camera) cam = scenarioCameraConfig(sc);
  {
    YAML::Emitter e;
    e << YAML::BeginMap;
    e << YAML::Key << "scenario" << YAML::Value << sc.name;
    e << YAML::Key << "scenario_file" << YAML::Value << sc.file;
    // The world seed drives the truth (route stream: vibration phases); the sensor seed every sensor's noise.
    e << YAML::Key << "seeds" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "world" << YAML::Value
      << sc.world_seed << YAML::Key << "sensors" << YAML::Value << sc.seed << YAML::Key << "camera" << YAML::Value
      << sc.camera_seed << YAML::EndMap;
    e << YAML::Key << "streams" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "world" << YAML::Value << YAML::Flow << YAML::BeginSeq << "route" << YAML::EndSeq;
    e << YAML::Key << "sensors" << YAML::Value << YAML::Flow << YAML::BeginSeq << "imu.constants"
      << "imu.noise"
      << "imu.clock"
      << "gnss"
      << "odometer";
    if (has_camera) e << "camera";
    e << YAML::EndSeq << YAML::EndMap;
    e << YAML::Key << "versions" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "sundials" << YAML::Value << SUNDIALS_VERSION;
    e << YAML::Key << "eigen" << YAML::Value
      << (std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
          std::to_string(EIGEN_MINOR_VERSION));
    e << YAML::Key << "yaml_cpp" << YAML::Value << "0.7";
    e << YAML::EndMap;
    e << YAML::Key << "start" << YAML::Value << YAML::BeginMap << YAML::Key << "gps_week" << YAML::Value
      << sc.start_week << YAML::Key << "sow_s" << YAML::Value << sc.start_sow << YAML::EndMap;
    e << YAML::Key << "duration_s" << YAML::Value << truth.duration();
    e << YAML::Key << "distance_m" << YAML::Value << truth.totalDistance();
    e << YAML::Key << "imu_rate_hz" << YAML::Value << sc.imu.rate;
    e << YAML::Key << "imu_truth" << YAML::Value;
    emitProfile(e, sc.imu.truth, dt);
    e << YAML::Key << "imu_assumed" << YAML::Value;
    emitProfile(e, sc.imu.assumed, dt);
    e << YAML::Key << "imu_clock" << YAML::Value;
    emitClockArtifacts(e, sc.imu.clock, c.imu_log);
    if (cam) {
      // The frames are rendered with camera_truth; sensors.yaml states camera_assumed.
      e << YAML::Key << "camera_truth" << YAML::Value;
      emitCameraCalibration(e, cam->truth());
      e << YAML::Key << "camera_assumed" << YAML::Value;
      emitCameraCalibration(e, cam->assumed);
      e << YAML::Key << "camera_assumed_minus_truth" << YAML::Value;
      emitCameraCalibrationError(e, cam->truth(), cam->assumed);
    }
    e << YAML::Key << "gnss" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "epochs" << YAML::Value << c.epochs;
    e << YAML::Key << "valid_fixes" << YAML::Value << c.fixes;
    const char* names[3] = {"fixed", "float", "single"};
    const GnssStateError* errs[3] = {&sc.gnss.fixed, &sc.gnss.floating, &sc.gnss.single};
    for (int k = 0; k < 3; ++k) {
      e << YAML::Key << names[k] << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "white_h_m"
        << YAML::Value << errs[k]->white_h << YAML::Key << "white_v_m" << YAML::Value << errs[k]->white_v << YAML::Key
        << "gm_h_m" << YAML::Value << errs[k]->gm_h << YAML::Key << "gm_v_m" << YAML::Value << errs[k]->gm_v
        << YAML::Key << "gm_tau_s" << YAML::Value << errs[k]->gm_tau << YAML::EndMap;
    }
    e << YAML::Key << "reported_sigma" << YAML::Value
      << (sc.gnss.reported == GnssConfig::Reported::kHonest
              ? "honest"
              : (sc.gnss.reported == GnssConfig::Reported::kOptimistic ? "optimistic" : "pessimistic"));
    e << YAML::Key << "outages" << YAML::Value << YAML::BeginSeq;
    for (const TimeWindow& w : sc.gnss.outages) {
      if (w.start > truth.duration()) continue;  // schedules are expanded beyond the run
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "start_s" << YAML::Value << w.start << YAML::Key << "length_s"
        << YAML::Value << w.length << YAML::EndMap;
    }
    e << YAML::EndSeq;
    // Degraded windows: the scenario's own and those of a generated world's tree canopy (world_generator.h).
    e << YAML::Key << "degraded" << YAML::Value << YAML::BeginSeq;
    for (const GnssDegraded& w : sc.gnss.degraded) {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "start_s" << YAML::Value << w.start << YAML::Key << "length_s"
        << YAML::Value << w.length << YAML::Key << "state" << YAML::Value << (w.state == GnssFixState::kFloat ? "float" : w.state == GnssFixState::kSingle ? "single" : w.state == GnssFixState::kNone ? "none" : "fixed") << YAML::EndMap;
    }
    e << YAML::EndSeq;
    e << YAML::EndMap;
    e << YAML::Key << "odometer" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "enabled" << YAML::Value << sc.odometer.enabled << YAML::Key << "in_imu_txt" << YAML::Value
      << sc.odometer.in_imu << YAML::Key << "white_mps" << YAML::Value << sc.odometer.white << YAML::Key << "scale_std"
      << YAML::Value << sc.odometer.scale_std << YAML::Key << "scale_drift_std" << YAML::Value
      << sc.odometer.scale_drift_std << YAML::Key << "quantum_mps" << YAML::Value << sc.odometer.quantum;
    e << YAML::EndMap;
    e << YAML::Key << "files" << YAML::Value << YAML::Flow << YAML::BeginSeq << "imu.txt"
      << "gnss.pos"
      << "gnss_truth.txt"
      << "sensors.yaml"
      << "truth.nav"
      << "truth.txt"
      << "truth_imu_err.txt";
    if (c.odometer) e << "odometer.txt";
    if (c.images) e << "cam0.txt" << "cam0/";
    e << YAML::EndSeq;
    e << YAML::EndMap;
    writeText(fs::path(dir) / "manifest.yaml", e.c_str());
  }
}
}  // namespace

// One text file written line by line; a failed write or close throws InputError naming it.
// Adds the time of one call to a writer's busy time (DatasetWriter::busySeconds).
class BusyTimer {
 public:
  explicit BusyTimer(double* total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~BusyTimer() { *total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  BusyTimer(const BusyTimer&) = delete;
  BusyTimer& operator=(const BusyTimer&) = delete;

 private:
  double* total_;
  std::chrono::steady_clock::time_point start_;
};

class DatasetWriter::File {
 public:
  File(const std::filesystem::path& path, const std::string& header) : path_(path.string()) {
    file_ = std::fopen(path_.c_str(), "w");
    if (file_ == nullptr) throw InputError(path_, 0, "", "cannot open for writing");
    write(header);
  }
  ~File() {
    if (file_ != nullptr) std::fclose(file_);  // an unfinished writer (exception in flight) just lets go
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  void write(const std::string& line) {
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size()) {
      throw InputError(path_, 0, "", "write failed");
    }
  }
  void close() {
    const bool failed = std::ferror(file_) != 0;
    const int rc = std::fclose(file_);
    file_ = nullptr;
    if (failed || rc != 0) throw InputError(path_, 0, "", "write failed");
  }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

namespace {
constexpr const char* kTruthTumHeader = "# SOW x y z (m, w = NED at the origin, IMU centre) qx qy qz qw (R_w_b)\n";
constexpr const char* kGnssTruthHeader =
    "# SOW state(0 none,1 single,2 float,3 fixed) error_N error_E error_D (m) jump(0/1)\n";

// The truth.nav record and the truth.txt pose of the truth at t.
void truthRecords(const TruthTrajectory& truth, TimeNs t, NavRecord* nav, StampedPose* pose) {
  const TruthState s = truth.atTime(t);
  nav->t = t;
  nav->position = s.geo;
  nav->v_ned = s.v_n;
  nav->roll_pitch_yaw = s.rpy;
  pose->t = t;
  pose->p = s.p_w;
  pose->q = s.q_w_b().normalized();
}
}  // namespace

DatasetWriter::DatasetWriter(const Simulator& sim, const std::string& dir, const ProgressCallback& progress,
                             double p0, double p1)
    : sim_(sim), dir_(dir), progress_(progress), p0_(p0), p1_(p1) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw InputError(dir_, 0, "", "cannot create directory: " + ec.message());
  const fs::path root(dir_);
  truth_nav_ = std::make_unique<File>(root / "truth.nav", navFileHeader());
  truth_tum_ = std::make_unique<File>(root / "truth.txt", kTruthTumHeader);
  gnss_truth_ = std::make_unique<File>(root / "gnss_truth.txt", kGnssTruthHeader);
  // The truth is where the sensor really sampled: at the start and at the true instant of every sample the IMU
  // took (dropped ones included), so it depends on the world alone, never on the stamps' artefacts.
  last_truth_t_ = sim.truth().startTime();
  NavRecord nav;
  StampedPose pose;
  truthRecords(sim.truth(), last_truth_t_, &nav, &pose);
  truth_nav_->write(formatNavLine(nav));
  truth_tum_->write(formatTumLine(pose) + "\n");
}

DatasetWriter::~DatasetWriter() = default;

void DatasetWriter::imuRecord(const ImuSample& record) {
  const BusyTimer busy(&busy_seconds_);
  namespace fs = std::filesystem;
  if (!imu_) {
    writeSensorsConfig((fs::path(dir_) / "sensors.yaml").string(),
                       datasetSensors(dir_, sensorsConfigOf(sim_.scenario()), record.t));
    imu_odometer_column_ = record.odometer_speed.has_value();
    imu_ = std::make_unique<File>(fs::path(dir_) / "imu.txt", imuFileHeader(imu_odometer_column_));
  }
  if (record.odometer_speed.has_value() != imu_odometer_column_) {
    throw InputError((fs::path(dir_) / "imu.txt").string(), 0, "odometer_speed",
                     "in some samples and not in others; imu.txt needs it in all or none");
  }
  imu_->write(formatImuLine(record, imu_odometer_column_));
  ++imu_records_;
  reportProgress(record.t, "files");
}

void DatasetWriter::reportProgress(TimeNs t, const char* phase) {
  if (!progress_) return;
  const TruthTrajectory& truth = sim_.truth();
  const double f = std::clamp(nsToSeconds(t - truth.startTime()) / std::max(truth.duration(), 1e-9), 0.0, 1.0);
  const int percent = static_cast<int>(100.0 * f);
  // Forward only: a whole simulation's frames are written before its records.
  if (percent > reported_percent_) {
    reported_percent_ = percent;
    progress_(p0_ + (p1_ - p0_) * f, phase);
  }
}

void DatasetWriter::imuSampleTaken(const ImuErrorTruth& e) {
  const BusyTimer busy(&busy_seconds_);
  NavRecord nav;
  StampedPose pose;
  truthRecords(sim_.truth(), e.t, &nav, &pose);
  truth_nav_->write(formatNavLine(nav));
  truth_tum_->write(formatTumLine(pose) + "\n");
  // The biases move slowly: truth_imu_err.txt holds them at 10 Hz (the first sample at or after every 0.1 s of
  // GPS time), which keeps a 30-minute dataset ~75 MB smaller; the in-process data keep every sample.
  constexpr TimeNs kTenth = kNsPerSecond / 10;
  if (e.t / kTenth > last_truth_t_ / kTenth) {
    ImuErrorRecord er;
    er.t = e.t;
    er.bias.gyro = e.gyro_bias;
    er.bias.accel = e.accel_bias;
    er.gyro_scale = e.gyro_scale;
    er.accel_scale = e.accel_scale;
    if (!truth_err_) {
      truth_err_ = std::make_unique<File>(std::filesystem::path(dir_) / "truth_imu_err.txt",
                                          imuErrorFileHeader(ImuErrorLayout::kScaleFactors));
    }
    truth_err_->write(formatImuErrorLine(er, ImuErrorLayout::kScaleFactors));
  }
  last_truth_t_ = e.t;
}

void DatasetWriter::imuLogEnded(const ClockLogCounts& counts) { imu_log_ = counts; }

void DatasetWriter::odometer(const OdometerSample& sample) {
  const BusyTimer busy(&busy_seconds_);
  namespace fs = std::filesystem;
  if (!odometer_) {
    odometer_wheels_ = sample.wheel_speeds.size();
    odometer_ = std::make_unique<File>(fs::path(dir_) / "odometer.txt", odometerFileHeader(odometer_wheels_));
  }
  if (sample.wheel_speeds.size() != odometer_wheels_) {
    throw InputError((fs::path(dir_) / "odometer.txt").string(), 0, "wheel_speeds",
                     "samples have " + std::to_string(odometer_wheels_) + " and " +
                         std::to_string(sample.wheel_speeds.size()) +
                         " wheel speeds; odometer.txt needs the same count on every line");
  }
  odometer_->write(formatOdometerLine(sample));
  ++odometer_samples_;
}

void DatasetWriter::gnssEpoch(const GnssEpochTruth& g) {
  const BusyTimer busy(&busy_seconds_);
  char line[160];
  std::snprintf(line, sizeof line, "%.3f %d %.6f %.6f %.6f %d\n", sowOf(g.t), static_cast<int>(g.state),
                g.error_ned.x(), g.error_ned.y(), g.error_ned.z(), g.jump ? 1 : 0);
  gnss_truth_->write(line);
  ++epochs_;
}

void DatasetWriter::gnssFix(const GnssFix& fix) {
  const BusyTimer busy(&busy_seconds_);
  namespace fs = std::filesystem;
  const bool velocity = fix.velocity_ned && fix.velocity_std_ned;
  if (!gnss_) {
    gnss_velocity_columns_ = velocity;
    gnss_ = std::make_unique<File>(fs::path(dir_) / "gnss.pos", gnssFileHeader(velocity));
  }
  if (velocity != gnss_velocity_columns_) {
    throw InputError((fs::path(dir_) / "gnss.pos").string(), 0, "velocity_ned",
                     "in some fixes and not in others; gnss.pos needs it in all or none");
  }
  gnss_->write(formatGnssLine(fix, gnss_velocity_columns_));
  ++fixes_;
}

void DatasetWriter::cameraFrame(const render::CameraFrame& frame) {
  const BusyTimer busy(&busy_seconds_);
  namespace fs = std::filesystem;
  const fs::path root(dir_);
  if (!camera_) {
    std::error_code ec;
    fs::create_directories(root / "cam0", ec);
    if (ec) throw InputError((root / "cam0").string(), 0, "", "cannot create directory: " + ec.message());
    camera_ = std::make_unique<File>(root / "cam0.txt", cameraFileHeader());
  }
  // Scene frame = w (NED at the scenario origin) shifted so that the ground at the start is z = 0 in the scene
  // (sceneFromW); a generated world (`world:`) carries the truth's terrain in its ground mesh, a fixed scene does not.
  const std::string name = imageFileName(frame.t);
  render::writeGrayPng((root / "cam0" / name).string(), *frame.image);
  camera_->write(formatCameraLine(ImageFrame{frame.t, nullptr, name}, (root / "cam0.txt").string()));
  ++frames_;
  reportProgress(frame.t, "camera");
}

void DatasetWriter::finish() {
  if (imu_records_ == 0) throw InputError(dir_, 0, "imu", "a dataset needs at least one IMU sample");
  GVINS_ASSERT(imu_log_.has_value(), "the dataset is finished before the IMU log ended");
  for (File* f : {imu_.get(), gnss_.get(), odometer_.get(), truth_nav_.get(), truth_tum_.get(), truth_err_.get(),
                  gnss_truth_.get(), camera_.get()}) {
    if (f != nullptr) f->close();
  }
  ManifestCounts counts;
  counts.imu_log = *imu_log_;
  counts.epochs = epochs_;
  counts.fixes = fixes_;
  counts.odometer = odometer_samples_ > 0;
  counts.images = frames_ > 0;
  writeManifest(sim_, dir_, counts);
  if (progress_) progress_(1.0, "written");
}

void writeDataset(const Simulator& sim, const std::string& dir_name, const ProgressCallback& progress) {
  namespace fs = std::filesystem;
  GVINS_ASSERT(sim.storage() == SimulatorStorage::kWhole, "writeDataset writes a whole simulation's data");
  const fs::path dir(dir_name);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir_name, 0, "", "cannot create directory: " + ec.message());
  const SimulatedData& d = sim.data();
  // Without a camera the text files are the whole job; with one, rendering dominates (0 .. 0.9). The frames go
  // through the writer as a streamed simulation's do (writeStreamedDataset): the same bytes either way.
  const bool has_camera = scenarioHasCamera(sim.scenario());
  DatasetWriter w(sim, dir_name, progress, 0.0, has_camera ? 0.9 : 0.97);
  if (has_camera) {
    CameraMeasurementStream frames(sim, nullptr, &w);
    while (frames.next()) {
    }
  }
  // The records through the writer a streamed simulation feeds as they are made.
  for (const ImuErrorTruth& e : d.imu_error) w.imuSampleTaken(e);
  for (const ImuSample& s : d.imu) w.imuRecord(s);
  w.imuLogEnded(d.imu_log);
  for (const GnssEpochTruth& g : d.gnss_truth) w.gnssEpoch(g);
  for (const GnssFix& f : d.gnss) w.gnssFix(f);
  for (const OdometerSample& o : d.odometer) w.odometer(o);
  w.finish();
}

DatasetWriter::Counts writeStreamedDataset(const Simulator& sim, const std::string& dir,
                                           const ProgressCallback& progress) {
  GVINS_ASSERT(sim.storage() == SimulatorStorage::kStreamed, "writeStreamedDataset reads a streamed simulation");
  DatasetWriter w(sim, dir, progress);
  std::unique_ptr<MeasurementStream> stream;
  if (scenarioHasCamera(sim.scenario())) {
    stream = std::make_unique<CameraMeasurementStream>(sim, &w, &w);
  } else {
    stream = sim.stream(&w);
  }
  while (stream->next()) {
  }
  w.finish();
  return w.counts();
}

}  // namespace gvins::sim
