// Accuracy figures of the GNSS/INS estimator over simulator seeds, in-process: simulate,
// run, compare the INS output with the truth (no alignment). Not a test: it prints per-seed values and medians.
//
//   gvins_gins_figures SCENARIO [--seeds FIRST:LAST] [--odometer 0|1 (default: as the scenario)] [--earth 0|1]
//                      [--outages START_S:LENGTH_S:PERIOD_S] [--skip S] [--nees 0|1|2]
//                      [--init-static 0|1] [--accel-prior MGAL] [--truth-calibrated 1] [--mode gins|vins|gvins]
//                      [--assume-truth-calibration 1] [--estimate-gyro-errors 1]
//                      [--aided 0|1] [--calibration 0|1] [--calibration-trace FILE]
// --calibration-trace FILE (camera modes) writes the camera calibration error after every optimization (seed, time
// since the start (s), estimated 0/1, |Δt_b_c| (m), rotation angle (deg), td error (ms); against the true
// calibration the frames were rendered with) and prints per seed the error when the estimation starts, the final
// error and the time after the release at which each error falls below half its injected value and stays there.
// With $GVINS_RENDER_CACHE set, frames come from (and go to) that render cache.
// --mode vins|gvins renders the scenario's camera in-process and fuses it; the last two columns are ATE / ARE
// RMSE after the mode's alignment (posyaw for vins, as the paper scores IC-VINS; none otherwise). --aided 0 tracks
// without the INS prediction of the feature flow (the paper's Fig. 11 ablation).
// --truth-calibrated 1 zeroes the simulated IMU's scale factor, misalignment and g-sensitivity (the errors the
// estimator does not model), to separate their effect from the estimator's; --assume-truth-calibration 1 tells
// the estimator their σ (imu_noise.gyro_scale_ppm / gyro_misalignment_deg).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/simulator/scenario.h"
#include "gvins/tools/gins_scenario.h"
#include "gvins/tools/nees_consistency.h"

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The first time after the release of the calibration from which the error stays <= limit (NaN: never).
double timeBelow(const std::vector<double>& t, const std::vector<double>& e, double t_release, double limit) {
  double since = std::nan("");
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t_release) continue;
    if (std::abs(e[i]) > limit) since = std::nan("");
    else if (std::isnan(since)) since = t[i] - t_release;
  }
  return since;
}

void printCalibration(std::FILE* trace, int seed, const gvins::tools::GinsSeedFigures& f, std::vector<double>* ct,
                      std::vector<double>* cr, std::vector<double>* ctd, std::vector<double>* tt,
                      std::vector<double>* tr, std::vector<double>* ttd) {
  const size_t n = f.calibration_time_s.size();
  double t_release = std::nan("");
  size_t first = 0;
  for (size_t i = 0; i < n; ++i) {
    std::fprintf(trace, "%d %.3f %d %.5f %.4f %.3f\n", seed, f.calibration_time_s[i],
                 f.calibration_estimated[i] ? 1 : 0, f.extrinsic_translation_error_m[i],
                 f.extrinsic_rotation_error_deg[i], f.td_error_ms[i]);
    if (f.calibration_estimated[i] && std::isnan(t_release)) {
      t_release = f.calibration_time_s[i];
      first = i;
    }
  }
  // The injected error is what the estimator holds before the release (the sensors.yaml value).
  const double e_t = f.extrinsic_translation_error_m.front(), e_r = f.extrinsic_rotation_error_deg.front(),
               e_td = f.td_error_ms.front();
  const double c_t = timeBelow(f.calibration_time_s, f.extrinsic_translation_error_m, t_release, 0.5 * e_t);
  const double c_r = timeBelow(f.calibration_time_s, f.extrinsic_rotation_error_deg, t_release, 0.5 * e_r);
  const double c_td = timeBelow(f.calibration_time_s, f.td_error_ms, t_release, 0.5 * std::abs(e_td));
  std::printf("  calibration seed %d: injected %.4f m %.3f deg %.2f ms; released at %.1f s (after %zu solves); final "
              "%.4f m %.3f deg %.2f ms; below half after %.1f / %.1f / %.1f s\n",
              seed, e_t, e_r, e_td, t_release, first, f.extrinsic_translation_error_m.back(),
              f.extrinsic_rotation_error_deg.back(), f.td_error_ms.back(), c_t, c_r, c_td);
  ct->push_back(f.extrinsic_translation_error_m.back());
  cr->push_back(f.extrinsic_rotation_error_deg.back());
  ctd->push_back(std::abs(f.td_error_ms.back()));
  // A time that never came (NaN) is left out of the medians (the per-seed line shows it).
  if (std::isfinite(c_t)) tt->push_back(c_t);
  if (std::isfinite(c_r)) tr->push_back(c_r);
  if (std::isfinite(c_td)) ttd->push_back(c_td);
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
  int odometer = -1;  // -1: as the dataset says (the scenario enables it or not)
  bool earth = true;
  double out_start = -1, out_len = 0, out_period = 0, skip = 0.0;
  bool nees = false;
  bool nees_series = false;
  int init_static = -1;     // -1: the config default
  double accel_prior = -1;  // mGal; < 0: the config default
  bool truth_calibrated = false;
  bool assume_truth_cal = false;  // the estimator is told the truth's gyro scale-factor / misalignment σ
  bool estimate_gyro = false;     // ... and estimates them (imu_noise.estimate_gyro_errors)
  std::optional<std::string> mode;  // gins (default), vins, gvins (camera rendered in-process)
  int aided = -1;  // -1: the config default; 0: tracking without the INS prediction (ablation)
  std::string calibration_trace;
  int calibration = -1;  // -1: the config default; 0/1: online T_b_c and td estimation off/on
  std::vector<tools::NeesSeries> nees_p, nees_a, nees_y;  // per seed, per node
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--seeds") std::sscanf(v.c_str(), "%d:%d", &seed_a, &seed_b);
    else if (a == "--odometer") odometer = v == "1" ? 1 : 0;
    else if (a == "--earth") earth = v == "1";
    else if (a == "--outages") std::sscanf(v.c_str(), "%lf:%lf:%lf", &out_start, &out_len, &out_period);
    else if (a == "--skip") skip = std::atof(v.c_str());
    else if (a == "--nees") {
      nees = v == "1" || v == "2";
      nees_series = v == "2";
    }
    else if (a == "--init-static") init_static = v == "1";
    else if (a == "--accel-prior") accel_prior = std::atof(v.c_str());
    else if (a == "--truth-calibrated") truth_calibrated = v == "1";
    else if (a == "--assume-truth-calibration") assume_truth_cal = v == "1";
    else if (a == "--estimate-gyro-errors") assume_truth_cal = estimate_gyro = v == "1";
    else if (a == "--mode") mode = v;
    else if (a == "--aided") aided = v == "1";
    else if (a == "--calibration") calibration = v == "1";
    else if (a == "--calibration-trace") calibration_trace = v;
  }
  std::vector<double> m_h, m_roll, m_pitch, m_yaw, m_drift, m_rtf, m_ate, m_are;
  std::FILE* trace = calibration_trace.empty() ? nullptr : std::fopen(calibration_trace.c_str(), "w");
  if (!calibration_trace.empty() && !trace) {
    std::fprintf(stderr, "cannot write %s\n", calibration_trace.c_str());
    return 2;
  }
  if (trace) std::fprintf(trace, "# seed t_s estimated translation_error_m rotation_error_deg td_error_ms\n");
  std::vector<double> m_ct, m_cr, m_ctd, m_tt, m_tr, m_ttd;
  std::printf("seed horiz_rms_m roll_rms_deg pitch_rms_deg yaw_rms_deg outage_drift_rms_m n_outages rtf ate_m are_deg\n");
  for (int seed = seed_a; seed <= seed_b; ++seed) {
    try {
      sim::Scenario sc = sim::loadScenario(scenario_file, GVINS_SOURCE_DIR);
      sc.seed = static_cast<uint64_t>(seed);
      if (const char* cache = std::getenv("GVINS_RENDER_CACHE"); cache && sc.render_cache.empty()) sc.render_cache = cache;
      if (truth_calibrated) {
        sim::ImuErrorProfile& t = sc.imu.truth;
        t.noise.gyro_scale_std = t.accel_scale = 0.0;
        t.noise.gyro_misalignment_std = t.accel_misalignment = 0.0;
        t.gyro_g_sensitivity = 0.0;
      }
      if (out_start >= 0) sc.gnss.outages.clear();
      for (double s = out_start; out_start >= 0 && s < 1e6; s += out_period) {
        sc.gnss.outages.push_back({s, out_len});
        if (out_period <= 0) break;
      }
      if (odometer == 1 && !sc.odometer.enabled) throw InputError(scenario_file, 0, "odometer", "--odometer 1 needs an odometer in the scenario");
      const auto adjust = [&](tools::RunConfig& rc) {
        GinsConfig& cfg = rc.estimator;
        if (aided >= 0) rc.frontend.tracker.use_ins_prediction = aided == 1;
        if (calibration >= 0) cfg.visual.estimate_extrinsic = cfg.visual.estimate_td = calibration == 1;
        if (odometer == 0) cfg.odometer_enabled = false;
        cfg.earth_rotation = earth;
        cfg.compute_covariance = nees;
        if (init_static >= 0) cfg.init_at_last_static = init_static == 1;
        if (accel_prior > 0) cfg.init_accel_bias_std_m_per_s2 = accel_prior * kMilliGal;
        if (assume_truth_cal) {
          cfg.imu_noise.gyro_scale_std = sc.imu.truth.noise.gyro_scale_std;
          cfg.imu_noise.gyro_misalignment_std = sc.imu.truth.noise.gyro_misalignment_std;
          cfg.estimate_gyro_errors = estimate_gyro;
        }
      };
      const tools::GinsSeedFigures f = tools::runGinsScenario(sc, adjust, skip, mode);
      const double drift = f.outage_drift_rms_m;
      const double rtf = f.real_time_factor;
      std::vector<double> drifts(f.outages, drift);
      std::printf("%d %.4f %.4f %.4f %.4f %.3f %zu %.1f %.4f %.4f\n", seed, f.horiz_rms_m, f.roll_rms_deg,
                  f.pitch_rms_deg, f.yaw_rms_deg, drifts.empty() ? 0.0 : drift, drifts.size(), rtf, f.ate_m, f.are_deg);
      if (trace && !f.calibration_time_s.empty()) printCalibration(trace, seed, f, &m_ct, &m_cr, &m_ctd, &m_tt, &m_tr, &m_ttd);
      m_ate.push_back(f.ate_m);
      m_are.push_back(f.are_deg);
      std::fflush(stdout);
      m_h.push_back(f.horiz_rms_m);
      m_roll.push_back(f.roll_rms_deg);
      m_pitch.push_back(f.pitch_rms_deg);
      m_yaw.push_back(f.yaw_rms_deg);
      if (!drifts.empty()) m_drift.push_back(drift);
      m_rtf.push_back(rtf);
      if (nees) {
        nees_p.push_back({f.nees_time_s, f.nees_pos});
        nees_a.push_back({f.nees_time_s, f.nees_att});
        nees_y.push_back({f.nees_time_s, f.nees_yaw});
      }
    } catch (const InputError& e) {
      std::fprintf(stderr, "seed %d: %s\n", seed, e.what());
      return 2;
    }
  }
  std::printf("median %.4f %.4f %.4f %.4f %.3f - %.1f %.4f %.4f\n", median(m_h), median(m_roll), median(m_pitch),
              median(m_yaw), m_drift.empty() ? 0.0 : median(m_drift), median(m_rtf), median(m_ate), median(m_are));
  if (trace) {
    std::fclose(trace);
    std::printf("calibration median: final %.4f m %.3f deg %.2f ms; time below half the injected error %.1f s %.1f s "
                "%.1f s\n", median(m_ct), median(m_cr), median(m_ctd), median(m_tt), median(m_tr), median(m_ttd));
  }
  if (nees && !nees_p.empty()) {
    // Average NEES over seeds at the epochs all seeds have, against the two-sided 95 % chi-square bounds.
    const char* names[] = {"position", "attitude", "heading"};
    const int dofs[] = {3, 3, 1};
    const std::vector<tools::NeesSeries>* all[] = {&nees_p, &nees_a, &nees_y};
    for (int which = 0; which < 3; ++which) {
      const tools::AneesReport r = tools::averageNees(*all[which], dofs[which]);
      const double len = std::max<double>(1.0, static_cast<double>(r.anees.size()));
      std::printf("NEES %s: %zu nodes x %d seeds, mean %.2f (ideal %d), bounds [%.2f, %.2f]: %.1f%% inside, "
                  "%.1f%% below, %.1f%% above\n",
                  names[which], r.anees.size(), r.runs, r.mean, dofs[which], r.lower, r.upper, 100.0 * r.inside / len,
                  100.0 * r.below / len, 100.0 * r.above / len);
      // --nees 2: the seed-mean NEES along the run (every third epoch), to see where it leaves the bounds.
      if (nees_series)
        for (size_t i = 0; i < r.anees.size(); i += 3)
          std::printf("  %s t %.1f s: %.2f\n", names[which], r.time_s[i], r.anees[i]);
    }
  }
  return 0;
}
