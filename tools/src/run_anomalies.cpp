#include "gvins/tools/run_anomalies.h"

#include <cstdio>

#include "gvins/common/io/read_report.h"

namespace gvins::tools {

namespace {

/// Fewer GNSS chi-square tests than this say nothing about their failure rate.
constexpr long long kMinGnssTests = 50;
/// Above this fraction of failed GNSS chi-square tests the run is flagged (5 % expected; measured 0.2-0.5 % on the
/// clean CI scenarios, 19 % on ci_degraded, whose float and SPP stretches report optimistic sigmas; 90 % with the
/// fixes of ci_gins stamped 1 s early).
constexpr double kMaxGnssFailedFraction = 0.25;

/// Appends "what" with its count when the count is positive.
void addCount(std::vector<std::string>* out, long long count, const std::string& what) {
  if (count > 0) out->push_back(std::to_string(count) + " " + what);
}

}  // namespace

std::vector<std::string> runAnomalies(const GinsRunResult& r, const GinsConfig& config) {
  std::vector<std::string> out;
  // What the readers skipped or adjusted, per file (duplicate lines, σ = 0 epochs, IMU intervals too long, ...).
  for (const auto& [file, report] : r.inputs.reports) {
    for (const auto& [kind, n] : report.counts) out.push_back(file + ": " + std::to_string(n) + " " + kind);
  }
  const GinsCounters& c = r.counters;
  std::vector<std::string> imu;
  addCount(&imu, c.imu_gaps, "gap(s) bridged");
  if (c.imu_lost_samples > 0) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%d sample(s) lost in gaps (%.3f s without increments)", c.imu_lost_samples,
                  c.imu_lost_s);
    imu.push_back(buf);
  }
  addCount(&imu, c.imu_gaps_not_bridged, "gap(s) too long to bridge");
  addCount(&imu, c.imu_samples_rejected, "implausible increment(s) replaced");
  addCount(&imu, c.imu_duplicates_skipped, "duplicate record(s) skipped");
  for (const std::string& s : imu) out.push_back("IMU: " + s);
  std::vector<std::string> gnss;
  addCount(&gnss, c.gnss_rejected_sigma_zero, "fix(es) with sigma 0");
  addCount(&gnss, c.gnss_rejected_not_finite, "non-finite fix(es)");
  addCount(&gnss, c.gnss_rejected_off_grid, "fix(es) off the integer second");
  addCount(&gnss, c.gnss_rejected_late, "late fix(es)");
  addCount(&gnss, c.gnss_rejected_outlier, "outlier(s) rejected");
  addCount(&gnss, c.gnss_sigma_floored, "sigma(s) raised to the floor");
  // The chi-square test of the window's GNSS factors fails for about 5 % of consistent fixes (95 % bound). Far more
  // means the fixes disagree with the IMU as a whole: stamps off the IMU's clock, a wrong lever arm, σ far too small.
  const long long gnss_tests = r.totals.gnss_tests, gnss_failed = r.totals.gnss_failed;
  if (gnss_tests >= kMinGnssTests && static_cast<double>(gnss_failed) > kMaxGnssFailedFraction * gnss_tests) {
    char buf[192];
    std::snprintf(buf, sizeof buf,
                  "%.0f %% of the chi-square tests of GNSS factors failed (about 5 %% for consistent data): the fixes "
                  "disagree with the IMU (time stamps, lever arm, sigma)",
                  100.0 * static_cast<double>(gnss_failed) / static_cast<double>(gnss_tests));
    gnss.push_back(buf);
  }
  // Seconds without a fix once running: outages, or gaps in gnss.pos (mode vins leaves GNSS out by design).
  if (config.mode != EstimatorMode::kVins)
    addCount(&gnss, c.nodes_without_gnss, "second(s) without a fix while running (outages or gaps in the fixes)");
  for (const std::string& s : gnss) out.push_back("GNSS: " + s);
  addCount(&out, c.odometer_rejected, "odometer speed(s) rejected (not finite or beyond odometer.max_speed_m_per_s)");
  if (c.reinitializations > 0) {
    out.push_back("re-initialized " + std::to_string(c.reinitializations) + " time(s) (" +
                  std::to_string(c.reinit_gnss_disagreement) + " after disagreeing with GNSS)");
  }
  // Mode vins leaves the odometer out by design (camera and IMU alone); elsewhere unused odometer data is a setting
  // the user should know about.
  if (!config.odometer_enabled && config.mode != EstimatorMode::kVins &&
      c.odometer_received + r.imu_samples_with_speed > 0)
    out.push_back("odometer data present but not used (odometer.enabled: false)");
  if (config.mode != EstimatorMode::kGins && c.frames_few_features > 0) {
    out.push_back("camera: " + std::to_string(c.frames_few_features) + " of " + std::to_string(c.frames_processed) +
                  " frames with fewer than " + std::to_string(GinsEstimator::kFewFeatures) +
                  " tracked features (dark, blocked or textureless view)");
  }
  if (r.images_unreadable > 0) out.push_back(std::to_string(r.images_unreadable) + " unreadable camera frame(s)");
  return out;
}

std::string formatAnomalies(const std::vector<std::string>& anomalies) {
  if (anomalies.empty()) return "anomalies: none";
  std::string s = "anomalies: " + std::to_string(anomalies.size()) + ":";
  for (std::size_t i = 0; i < anomalies.size(); ++i) s += (i == 0 ? " " : "; ") + anomalies[i];
  return s;
}

}  // namespace gvins::tools
