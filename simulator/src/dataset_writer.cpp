// Dataset folder writer (DESIGN §4). Kept local to the simulator until the shared writers of branch `io` land;
// the formats are the i2Nav ones the DESIGN fixes.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <sundials/sundials_config.h>
#include <yaml-cpp/yaml.h>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/simulator/simulator.h"

namespace gvins::sim {

namespace {
constexpr double kDegPerHr = kDegToRad / 3600.0;
constexpr double kMGal = 1e-5;

struct FileCloser {
  void operator()(FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<FILE, FileCloser>;

File openFile(const std::filesystem::path& p) {
  File f(std::fopen(p.string().c_str(), "w"));
  if (!f) throw InputError(p.string(), 0, "", "cannot open for writing");
  return f;
}

double sowOf(TimeNs t) { return toWeekSow(t).sow; }

void emitVector(YAML::Emitter& e, const Eigen::Vector3d& v) {
  e << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
}

// One error term: its continuous value with units and the per-sample value at the IMU interval dt.
void emitTerm(YAML::Emitter& e, const char* name, double continuous, const char* unit, double per_sample,
              const char* sample_unit) {
  e << YAML::Key << name << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "continuous" << YAML::Value << continuous << YAML::Key << "unit" << YAML::Value << unit;
  e << YAML::Key << "per_sample" << YAML::Value << per_sample << YAML::Key << "per_sample_unit" << YAML::Value
    << sample_unit;
  e << YAML::EndMap;
}

void emitProfile(YAML::Emitter& e, const ImuErrorProfile& p, double dt) {
  const double sq = std::sqrt(dt);
  e << YAML::BeginMap;
  e << YAML::Key << "profile" << YAML::Value << p.name;
  emitTerm(e, "gyro_white", p.gyro_white / (kDegToRad / 60.0), "deg/sqrt(h)", p.gyro_white * sq,
           "rad per increment (sigma of dtheta)");
  emitTerm(e, "accel_white", p.accel_white * 60.0, "m/s/sqrt(h)", p.accel_white * sq,
           "m/s per increment (sigma of dvel)");
  emitTerm(e, "gyro_bias_gm_std", p.gyro_bias_gm_std / kDegPerHr, "deg/h (stationary sigma)",
           p.gyro_bias_gm_std * std::sqrt(1.0 - std::exp(-2.0 * dt / p.gyro_bias_gm_tau)),
           "rad/s driving sigma per sample");
  e << YAML::Key << "gyro_bias_gm_tau_s" << YAML::Value << p.gyro_bias_gm_tau;
  emitTerm(e, "accel_bias_gm_std", p.accel_bias_gm_std / kMGal, "mGal (stationary sigma)",
           p.accel_bias_gm_std * std::sqrt(1.0 - std::exp(-2.0 * dt / p.accel_bias_gm_tau)),
           "m/s^2 driving sigma per sample");
  e << YAML::Key << "accel_bias_gm_tau_s" << YAML::Value << p.accel_bias_gm_tau;
  emitTerm(e, "gyro_bias_rw", p.gyro_bias_rw / (kDegPerHr / 60.0), "deg/h/sqrt(h)", p.gyro_bias_rw * sq,
           "rad/s per sample");
  emitTerm(e, "accel_bias_rw", p.accel_bias_rw / (kMGal / 60.0), "mGal/sqrt(h)", p.accel_bias_rw * sq,
           "m/s^2 per sample");
  emitTerm(e, "gyro_turn_on", p.gyro_turn_on / kDegPerHr, "deg/h (sigma)", p.gyro_turn_on, "rad/s");
  emitTerm(e, "accel_turn_on", p.accel_turn_on / kMGal, "mGal (sigma)", p.accel_turn_on, "m/s^2");
  emitTerm(e, "gyro_scale", p.gyro_scale * 1e6, "ppm (sigma)", p.gyro_scale, "unitless");
  emitTerm(e, "accel_scale", p.accel_scale * 1e6, "ppm (sigma)", p.accel_scale, "unitless");
  emitTerm(e, "gyro_misalignment", p.gyro_misalignment * kRadToDeg, "deg (sigma)", p.gyro_misalignment, "rad");
  emitTerm(e, "accel_misalignment", p.accel_misalignment * kRadToDeg, "deg (sigma)", p.accel_misalignment, "rad");
  emitTerm(e, "gyro_quantum", p.gyro_quantum, "rad per count", p.gyro_quantum, "rad");
  emitTerm(e, "accel_quantum", p.accel_quantum, "m/s per count", p.accel_quantum, "m/s");
  emitTerm(e, "gyro_g_sensitivity", p.gyro_g_sensitivity / (kDegPerHr / 9.80665), "deg/h/g (sigma)",
           p.gyro_g_sensitivity, "rad/s per m/s^2");
  emitTerm(e, "gyro_saturation", p.gyro_saturation * kRadToDeg, "deg/s", p.gyro_saturation * dt, "rad per increment");
  emitTerm(e, "accel_saturation", p.accel_saturation / 9.80665, "g", p.accel_saturation * dt, "m/s per increment");
  e << YAML::EndMap;
}

void writeText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p);
  if (!out) throw InputError(p.string(), 0, "", "cannot open for writing");
  out << text << "\n";
}
}  // namespace

void writeDataset(const Simulator& sim, const std::string& dir_name, const ProgressCallback& progress) {
  namespace fs = std::filesystem;
  const fs::path dir(dir_name);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir_name, 0, "", "cannot create directory: " + ec.message());
  const Scenario& sc = sim.scenario();
  const SimulatedData& d = sim.data();
  const TruthTrajectory& truth = sim.truth();

  {
    File f = openFile(dir / "imu.txt");
    std::fprintf(f.get(), "# SOW dtheta_xyz(rad) dvel_xyz(m/s)%s; body FRD, increments over (t-dt, t]\n",
                 sc.odometer.enabled && sc.odometer.in_imu ? " odometer_speed(m/s)" : "");
    for (const ImuSample& s : d.imu) {
      std::fprintf(f.get(), "%.9f %.15e %.15e %.15e %.15e %.15e %.15e", sowOf(s.t), s.dtheta.x(), s.dtheta.y(),
                   s.dtheta.z(), s.dvel.x(), s.dvel.y(), s.dvel.z());
      if (s.odometer_speed) std::fprintf(f.get(), " %.6f", *s.odometer_speed);
      std::fputc('\n', f.get());
    }
  }
  if (progress) progress(0.3, "imu.txt");
  {
    File f = openFile(dir / "gnss.pos");
    std::fprintf(f.get(), "# SOW lat(deg) lon(deg) h(m) sigma_N sigma_E sigma_D (m); antenna phase centre\n");
    for (const GnssFix& g : d.gnss) {
      std::fprintf(f.get(), "%.3f %.12f %.12f %.5f %.5f %.5f %.5f\n", sowOf(g.t), g.position.lat * kRadToDeg,
                   g.position.lon * kRadToDeg, g.position.h, g.std_ned.x(), g.std_ned.y(), g.std_ned.z());
    }
  }
  {
    File f = openFile(dir / "gnss_truth.txt");
    std::fprintf(f.get(), "# SOW state(0 none,1 single,2 float,3 fixed) error_N error_E error_D (m) jump(0/1)\n");
    for (const GnssEpochTruth& g : d.gnss_truth) {
      std::fprintf(f.get(), "%.3f %d %.6f %.6f %.6f %d\n", sowOf(g.t), static_cast<int>(g.state), g.error_ned.x(),
                   g.error_ned.y(), g.error_ned.z(), g.jump ? 1 : 0);
    }
  }
  if (!d.odometer.empty()) {
    File f = openFile(dir / "odometer.txt");
    std::fprintf(f.get(), "# SOW forward_speed(m/s)\n");
    for (const OdometerSample& o : d.odometer) std::fprintf(f.get(), "%.9f %.6f\n", sowOf(o.t), o.speed);
  }
  {
    // Truth at every IMU timestamp plus the start.
    File nav = openFile(dir / "truth.nav");
    File tum = openFile(dir / "truth.txt");
    File err = openFile(dir / "truth_imu_err.txt");
    std::fprintf(tum.get(), "# SOW x y z (m, w = NED at the origin, IMU centre) qx qy qz qw (R_w_b)\n");
    std::fprintf(err.get(), "# SOW gyro_bias_xyz(deg/h) accel_bias_xyz(mGal) gyro_scale_xyz(ppm) accel_scale_xyz(ppm)\n");
    const size_t n = d.imu.size();
    for (size_t k = 0; k <= n; ++k) {
      const TimeNs t = k == 0 ? truth.startTime() : d.imu[k - 1].t;
      const TruthState s = truth.atTime(t);
      const GpsWeekSow ws = toWeekSow(t);
      std::fprintf(nav.get(), "%d %.9f %.12f %.12f %.5f %.6f %.6f %.6f %.9f %.9f %.9f\n", ws.week, ws.sow,
                   s.geo.lat * kRadToDeg, s.geo.lon * kRadToDeg, s.geo.h, s.v_n.x(), s.v_n.y(), s.v_n.z(),
                   s.rpy.x() * kRadToDeg, s.rpy.y() * kRadToDeg, s.rpy.z() * kRadToDeg);
      const Eigen::Quaterniond q = s.q_w_b().normalized();
      std::fprintf(tum.get(), "%.9f %.6f %.6f %.6f %.12f %.12f %.12f %.12f\n", ws.sow, s.p_w.x(), s.p_w.y(), s.p_w.z(),
                   q.x(), q.y(), q.z(), q.w());
      if (k > 0) {
        const ImuErrorTruth& e = d.imu_error[k - 1];
        std::fprintf(err.get(), "%.9f %.6f %.6f %.6f %.3f %.3f %.3f %.3f %.3f %.3f %.3f %.3f %.3f\n", ws.sow,
                     e.gyro_bias.x() / kDegPerHr, e.gyro_bias.y() / kDegPerHr, e.gyro_bias.z() / kDegPerHr,
                     e.accel_bias.x() / kMGal, e.accel_bias.y() / kMGal, e.accel_bias.z() / kMGal,
                     e.gyro_scale.x() * 1e6, e.gyro_scale.y() * 1e6, e.gyro_scale.z() * 1e6, e.accel_scale.x() * 1e6,
                     e.accel_scale.y() * 1e6, e.accel_scale.z() * 1e6);
      }
    }
  }
  if (progress) progress(0.8, "truth");
  const double dt = 1.0 / sc.imu.rate;
  {
    // What the estimator is told: the assumed profile, mounting and rates.
    YAML::Emitter e;
    const ImuErrorProfile& a = sc.imu.assumed;
    e << YAML::BeginMap;
    e << YAML::Key << "imu" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "rate_hz" << YAML::Value << sc.imu.rate;
    e << YAML::Key << "arw_deg_per_sqrt_hr" << YAML::Value << a.gyro_white / (kDegToRad / 60.0);
    e << YAML::Key << "vrw_m_per_s_per_sqrt_hr" << YAML::Value << a.accel_white * 60.0;
    e << YAML::Key << "gyro_bias_std_deg_per_hr" << YAML::Value << a.gyro_bias_gm_std / kDegPerHr;
    e << YAML::Key << "accel_bias_std_mgal" << YAML::Value << a.accel_bias_gm_std / kMGal;
    e << YAML::Key << "bias_corr_time_s" << YAML::Value << a.bias_corr_time;
    e << YAML::Key << "gyro_scale_std_ppm" << YAML::Value << a.gyro_scale * 1e6;
    e << YAML::Key << "accel_scale_std_ppm" << YAML::Value << a.accel_scale * 1e6;
    e << YAML::EndMap;
    e << YAML::Key << "gnss" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "antenna_lever_b_m" << YAML::Value;
    emitVector(e, sc.vehicle.antenna_lever_b);
    e << YAML::EndMap;
    e << YAML::Key << "odometer" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "enabled" << YAML::Value << sc.odometer.enabled;
    e << YAML::Key << "in_imu" << YAML::Value << sc.odometer.in_imu;
    e << YAML::Key << "rate_hz" << YAML::Value << (sc.odometer.in_imu ? sc.imu.rate : sc.odometer.rate);
    e << YAML::Key << "lever_b_m" << YAML::Value;
    emitVector(e, sc.vehicle.odometer_lever_b);
    e << YAML::Key << "speed_std_mps" << YAML::Value << sc.odometer.white;
    e << YAML::EndMap;
    e << YAML::Key << "origin" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "lat_deg" << YAML::Value << YAML::Precision(12) << sc.origin.lat * kRadToDeg;
    e << YAML::Key << "lon_deg" << YAML::Value << sc.origin.lon * kRadToDeg;
    e << YAML::Key << "h_m" << YAML::Value << sc.origin.h;
    e << YAML::EndMap;
    e << YAML::EndMap;
    writeText(dir / "sensors.yaml", e.c_str());
  }
  {
    YAML::Emitter e;
    e << YAML::BeginMap;
    e << YAML::Key << "scenario" << YAML::Value << sc.name;
    e << YAML::Key << "scenario_file" << YAML::Value << sc.file;
    e << YAML::Key << "seed" << YAML::Value << sc.seed;
    e << YAML::Key << "streams" << YAML::Value << YAML::Flow << YAML::BeginSeq << "route" << "imu.constants"
      << "imu.noise" << "gnss" << "odometer" << YAML::EndSeq;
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
    e << YAML::Key << "gnss" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "epochs" << YAML::Value << d.gnss_truth.size();
    e << YAML::Key << "valid_fixes" << YAML::Value << d.gnss.size();
    e << YAML::Key << "outages" << YAML::Value << YAML::BeginSeq;
    for (const TimeWindow& w : sc.gnss.outages) {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "start_s" << YAML::Value << w.start << YAML::Key << "length_s"
        << YAML::Value << w.length << YAML::EndMap;
    }
    e << YAML::EndSeq;
    e << YAML::EndMap;
    e << YAML::Key << "files" << YAML::Value << YAML::Flow << YAML::BeginSeq << "imu.txt" << "gnss.pos"
      << "gnss_truth.txt" << "sensors.yaml" << "truth.nav" << "truth.txt" << "truth_imu_err.txt" << YAML::EndSeq;
    e << YAML::EndMap;
    writeText(dir / "manifest.yaml", e.c_str());
  }
  if (progress) progress(1.0, "written");
}

}  // namespace gvins::sim
