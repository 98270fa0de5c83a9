// Accuracy figures of the GNSS/INS estimator over simulator seeds (issue 4 "Accuracy"), in-process: simulate,
// run, compare the INS output with the truth (no alignment). Not a test: it prints per-seed values and medians.
//
//   gvins_gins_figures SCENARIO [--seeds FIRST:LAST] [--odometer 0|1] [--earth 0|1]
//                      [--outages START_S:LENGTH_S:PERIOD_S] [--skip S]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/gins_runner.h"

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? std::nan("") : std::sqrt(s / v.size());
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gvins;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENARIO [--seeds A:B] [--odometer 0|1] [--earth 0|1] [--outages S:L:P] [--skip S]\n",
                 argv[0]);
    return 2;
  }
  std::string scenario_file = argv[1];
  int seed_a = 1, seed_b = 10;
  bool odometer = false, earth = true;
  double out_start = -1, out_len = 0, out_period = 0, skip = 0.0;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--seeds") std::sscanf(v.c_str(), "%d:%d", &seed_a, &seed_b);
    else if (a == "--odometer") odometer = v == "1";
    else if (a == "--earth") earth = v == "1";
    else if (a == "--outages") std::sscanf(v.c_str(), "%lf:%lf:%lf", &out_start, &out_len, &out_period);
    else if (a == "--skip") skip = std::atof(v.c_str());
  }
  std::vector<double> m_h, m_roll, m_pitch, m_yaw, m_drift, m_rtf;
  std::printf("seed horiz_rms_m roll_rms_deg pitch_rms_deg yaw_rms_deg outage_drift_rms_m n_outages rtf\n");
  for (int seed = seed_a; seed <= seed_b; ++seed) {
    try {
      sim::Scenario sc = sim::loadScenario(scenario_file, GVINS_SOURCE_DIR);
      sc.seed = static_cast<uint64_t>(seed);
      if (out_start >= 0) sc.gnss.outages.clear();
      for (double s = out_start; out_start >= 0 && s < 1e6; s += out_period) {
        sc.gnss.outages.push_back({s, out_len});
        if (out_period <= 0) break;
      }
      sim::Simulator sim(sc);
      GinsConfig cfg;
      cfg.origin = sc.origin;
      const sim::ImuErrorProfile& as = sc.imu.assumed;
      cfg.imu_noise.gyro_arw = as.gyro_white;
      cfg.imu_noise.accel_vrw = as.accel_white;
      cfg.imu_noise.gyro_bias_std = as.gyro_bias_gm_std;
      cfg.imu_noise.accel_bias_std = as.accel_bias_gm_std;
      cfg.imu_noise.corr_time = as.bias_corr_time;
      cfg.imu_rate_hz = sc.imu.rate;
      cfg.gnss_lever_b = sc.vehicle.antenna_lever_b;
      cfg.odometer.lever_b = sc.vehicle.odometer_lever_b;
      cfg.odometer_enabled = odometer;
      cfg.earth_rotation = earth;
      auto stream = sim.stream();
      const tools::GinsRunResult res = tools::runGins(*stream, cfg);
      const LocalFrame frame(sc.origin);
      std::vector<double> eh, er, ep, ey;
      std::vector<double> drift_max(out_start >= 0 ? sc.gnss.outages.size() : 0, 0.0);
      bool any_in_outage = false;
      for (const StampedPose& p : res.trajectory) {
        const sim::TruthState tr = sim.truth().atTime(p.t);
        const double horiz = (p.p - tr.p_w).head<2>().norm();
        const double rel = tr.time;
        bool in_outage = false;
        for (size_t k = 0; k < sc.gnss.outages.size(); ++k) {
          const auto& w = sc.gnss.outages[k];
          if (rel >= w.start && rel <= w.start + w.length) {
            in_outage = true;
            if (k < drift_max.size()) drift_max[k] = std::max(drift_max[k], horiz);
          }
        }
        any_in_outage |= in_outage;
        if (in_outage || rel < skip) continue;
        eh.push_back(horiz);
        const Eigen::Matrix3d R_w_n = frame.rotationWFromNed(p.p);
        const Eigen::Vector3d rpy_est = eulerFromRotation(R_w_n.transpose() * p.q.toRotationMatrix());
        er.push_back(wrapToPi(rpy_est[0] - tr.rpy[0]) * kRadToDeg);
        ep.push_back(wrapToPi(rpy_est[1] - tr.rpy[1]) * kRadToDeg);
        ey.push_back(wrapToPi(rpy_est[2] - tr.rpy[2]) * kRadToDeg);
      }
      // Only outages that started after initialization and lie inside the data count.
      std::vector<double> drifts;
      for (double d : drift_max)
        if (d > 0.0) drifts.push_back(d);
      const double drift = rms(drifts);
      const double rtf = res.data_seconds / res.wall_seconds;
      std::printf("%d %.4f %.4f %.4f %.4f %.3f %zu %.1f\n", seed, rms(eh), rms(er), rms(ep), rms(ey),
                  drifts.empty() ? 0.0 : drift, drifts.size(), rtf);
      std::fflush(stdout);
      m_h.push_back(rms(eh));
      m_roll.push_back(rms(er));
      m_pitch.push_back(rms(ep));
      m_yaw.push_back(rms(ey));
      if (!drifts.empty()) m_drift.push_back(drift);
      m_rtf.push_back(rtf);
      (void)any_in_outage;
    } catch (const InputError& e) {
      std::fprintf(stderr, "seed %d: %s\n", seed, e.what());
      return 2;
    }
  }
  std::printf("median %.4f %.4f %.4f %.4f %.3f - %.1f\n", median(m_h), median(m_roll), median(m_pitch),
              median(m_yaw), m_drift.empty() ? 0.0 : median(m_drift), median(m_rtf));
  return 0;
}
