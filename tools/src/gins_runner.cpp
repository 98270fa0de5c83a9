#include "gvins/tools/gins_runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string_view>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/tools/frame_image.h"
#include "gvins/tools/output_files.h"
#include "gvins/tools/run_anomalies.h"

namespace gvins::tools {

namespace {

NavRecord toNavRecord(const NavState& s, const LocalFrame& frame) {
  NavRecord r;
  r.t = s.t;
  r.position = frame.toGeodetic(s.p_w_b);
  const Eigen::Matrix3d R_w_n = frame.rotationWFromNed(s.p_w_b);
  r.v_ned = R_w_n.transpose() * s.v_w_b;
  r.roll_pitch_yaw = eulerFromRotation(R_w_n.transpose() * s.q_w_b.toRotationMatrix());
  return r;
}

std::string sowText(TimeNs t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", toWeekSow(t).sow);
  return buf;
}

std::string noOutputReason(const GinsRunResult& r, const GinsConfig& config, const std::optional<TimeNs>& first_gnss,
                           const std::optional<TimeNs>& last_gnss, const std::optional<TimeNs>& first_imu,
                           const std::optional<TimeNs>& last_imu) {
  const GinsCounters& c = r.counters;
  if (!first_imu) return "no IMU data";
  if (!first_gnss) return "no GNSS fix in the input (the GNSS/INS estimator initializes from GNSS)";
  if (r.gnss_in_imu_span == 0)
    return "no GNSS fix lies within the IMU data (IMU SOW " + sowText(*first_imu) + " to " + sowText(*last_imu) +
           ", GNSS SOW " + sowText(*first_gnss) + " to " + sowText(*last_gnss) + ")";
  const int bad =
      c.gnss_rejected_sigma_zero + c.gnss_rejected_not_finite + c.gnss_rejected_std + c.gnss_rejected_off_grid;
  if (bad >= c.gnss_received) return "all " + std::to_string(c.gnss_received) + " GNSS fixes were rejected";
  if (r.gnss_in_imu_span < config.init_min_moving_epochs + 1)
    return "only " + std::to_string(r.gnss_in_imu_span) + " GNSS fixes within the IMU data: initialization needs " +
           std::to_string(config.init_min_moving_epochs + 1) + " consistent ones at least (init.min_moving_epochs " +
           std::to_string(config.init_min_moving_epochs) + " fast intervals)";
  std::string why;
  char buf[256];
  switch (r.status) {
    case GinsStatus::kWaitingForGnss:
      why = "fewer than two usable GNSS epochs overlapping the IMU data";
      break;
    case GinsStatus::kWaitingForStatic:
      std::snprintf(buf, sizeof buf, "never static for init.min_static_s = %.3g s", config.init_min_static_s);
      why = buf;
      break;
    case GinsStatus::kWaitingForMotion:
      std::snprintf(buf, sizeof buf,
                    "never moved faster than init.min_speed_m_per_s = %.3g m/s over init.min_moving_epochs = %d "
                    "consecutive consistent GNSS epochs",
                    config.init_min_speed_m_per_s, config.init_min_moving_epochs);
      why = buf;
      break;
    case GinsStatus::kRunning:
      why = "initialized but no IMU sample followed";
      break;
  }
  return "the estimator never initialized (" + toString(r.status) + "): " + why + "; " +
         std::to_string(c.gnss_received) + " GNSS fixes received, " + std::to_string(c.gnss_rejected_outlier) +
         " rejected as outliers";
}

}  // namespace

void GinsRunTotals::add(const OptimizationStats& s) {
  ++optimizations;
  gnss_tests += s.gnss_factors;
  gnss_failed += s.gnss_downweighted;
  landmarks_max = std::max(landmarks_max, s.landmarks);
  visual_rejected_chi2 += s.visual_rejected_chi2;
  visual_factors += s.visual_factors;
  observations_culled += s.observations_culled;
  landmarks_removed += static_cast<int>(s.landmarks_removed.size());
}

GinsRunResult runGins(MeasurementStream& stream, const GinsConfig& config, const GinsRunOptions& options) {
  RunConfig rc;
  rc.estimator = config;
  return runGins(stream, rc, options);
}

GinsRunResult runGins(MeasurementStream& stream, const RunConfig& run_config, const GinsRunOptions& options) {
  const GinsConfig& config = run_config.estimator;
  GinsRunResult res;
  GinsEstimator est(config);
  if (config.mode != EstimatorMode::kGins) {
    if (!run_config.camera)
      throw InputError("mode " + toString(config.mode) +
                       " needs a camera: the dataset has none (no camera section in "
                       "sensors.yaml)");
    est.enableCamera(run_config.camera->model, run_config.camera->T_b_c, run_config.camera->td_s, run_config.frontend);
    est.setTrackOracle(options.track_oracle);
  }
  const bool keep = options.keep_records;
  est.on_optimization = [&](const OptimizationStats& st, const WindowNode& node) {
    res.totals.add(st);
    ImuErrorRecord e;
    e.t = node.t;
    e.bias = node.bias();
    std::optional<NavSigmaRecord> sigma;
    if (st.newest_pose_covariance && st.newest_speed_bias_covariance && est.frame() != nullptr) {
      sigma = navSigmaFromCovariance(node.nav(), *st.newest_pose_covariance, *st.newest_speed_bias_covariance,
                                     *est.frame());
      ++res.totals.sigma_records;
    }
    if (options.output != nullptr) options.output->addOptimization(st, e, sigma);
    if (options.observer != nullptr) options.observer->addOptimization(st, node.nav());
    if (keep) {
      res.stats.push_back(st);
      res.node_states.push_back(node.nav());
      res.imu_errors.push_back(e);
    }
  };
  est.on_frame = [&](const FrameResult& fr) {
    if (keep)
      res.frames.push_back({fr.t, fr.type, static_cast<int>(fr.observations.size()), fr.landmarks,
                            static_cast<int>(fr.new_landmarks.size()), fr.rejected_triangulation});
  };
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<TimeNs> first_imu, last_imu;
  // GNSS fixes: first and last time, and those within the IMU span counted as they come (fixes after the IMU's
  // last sample are known only at the end: the count of fixes since the latest IMU sample is taken off then).
  std::optional<TimeNs> first_gnss, last_gnss;
  long long gnss_after_first_imu = 0, gnss_after_latest_imu = 0;
  long long imu_count = 0;
  while (std::optional<Measurement> m = stream.next()) {
    if (const auto* imu = std::get_if<ImuSample>(&*m)) {
      if (!first_imu) first_imu = imu->t;
      last_imu = imu->t;
      gnss_after_latest_imu = 0;
      ++res.imu_samples;
      if (imu->odometer_speed) ++res.imu_samples_with_speed;
      const std::optional<GinsOutput> out = est.addImu(*imu);
      if (out && (imu_count++ % config.output_decimation) == 0) {
        if (!out->nav.p_w_b.allFinite() || !out->nav.v_w_b.allFinite() || !out->nav.q_w_b.coeffs().allFinite())
          throw InputError("estimator produced a non-finite state at SOW " + std::to_string(toWeekSow(imu->t).sow));
        const NavRecord nav = toNavRecord(out->nav, *est.frame());
        const StampedPose pose{out->nav.t, out->nav.p_w_b, out->nav.q_w_b};
        if (res.totals.poses++ == 0) res.totals.first_pose_t = pose.t;
        res.totals.last_pose_t = pose.t;
        if (options.output != nullptr) options.output->addPose(nav, pose);
        if (options.observer != nullptr) options.observer->addPose(pose);
        if (keep) {
          res.nav.push_back(nav);
          res.trajectory.push_back(pose);
        }
      }
    } else if (const auto* g = std::get_if<GnssFix>(&*m)) {
      if (!first_gnss) first_gnss = g->t;
      last_gnss = g->t;
      if (first_imu) {
        ++gnss_after_first_imu;
        if (g->t > *last_imu) ++gnss_after_latest_imu;
      }
      est.addGnss(*g);
    } else if (const auto* o = std::get_if<OdometerSample>(&*m)) {
      est.addOdometer(*o);
    } else if (const auto* f = std::get_if<ImageFrame>(&*m)) {
      ++res.images;
      if (!est.hasCamera()) continue;
      if (f->image) {
        est.addImage(*f);
      } else if (std::optional<ImageFrame> loaded = loadFrameImage(*f)) {
        est.addImage(*loaded);
      } else {
        ++res.images_unreadable;  // a missing or corrupt PNG: the frame is skipped, the run goes on
      }
    }
  }
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.data_seconds = first_imu ? nsToSeconds(*last_imu - *first_imu) : 0.0;
  res.counters = est.counters();
  res.imu_gaps = est.imuGaps();
  res.status = est.status();
  if (est.frame() != nullptr) res.frame = *est.frame();
  res.gnss_in_imu_span = gnss_after_first_imu - gnss_after_latest_imu;
  if (res.totals.poses == 0) res.failure = noOutputReason(res, config, first_gnss, last_gnss, first_imu, last_imu);
  return res;
}

GinsRunInputs describeDataset(const DatasetReader& reader, const std::optional<std::string>& config_file) {
  GinsRunInputs in;
  in.source = "dataset " + reader.directory();
  in.config_source = config_file ? "estimator YAML " + *config_file + " over the dataset's sensors.yaml"
                                 : "built-in defaults plus the dataset's sensors.yaml (no --config)";
  in.reports = reader.reports();
  auto span = [](TimeNs a, TimeNs b) {
    char buf[96];
    std::snprintf(buf, sizeof buf, ", SOW %.3f to %.3f", toWeekSow(a).sow, toWeekSow(b).sow);
    return std::string(buf);
  };
  const SampleFileSummary& imu = reader.imuSummary();
  in.files.push_back({"imu.txt", std::to_string(imu.count) + " samples" +
                                     (imu.count == 0 ? std::string() : span(imu.first, imu.last))});
  const SampleFileSummary& gnss = reader.gnssSummary();
  in.files.push_back({"gnss.pos", gnss.count == 0 ? std::string("absent or no epochs")
                                                  : std::to_string(gnss.count) + " epochs" + span(gnss.first, gnss.last)});
  const SampleFileSummary& odo = reader.odometerSummary();
  in.files.push_back({"odometer.txt", odo.count == 0
                                          ? std::string("absent or no samples")
                                          : std::to_string(odo.count) + " samples" + span(odo.first, odo.last)});
  const SampleFileSummary& img = reader.imageSummary();
  in.files.push_back(
      {"cam0.txt", img.count == 0 ? std::string("absent or no frames") : std::to_string(img.count) + " frames"});
  in.files.push_back({"sensors.yaml", "read"});
  return in;
}

namespace {

std::string warningsOf(const std::map<std::string, ReadReport>& reports, const std::string& file) {
  const auto it = reports.find(file);
  if (it == reports.end() || it->second.counts.empty()) return "no warnings";
  std::string s = "warnings:";
  for (const auto& [kind, n] : it->second.counts) s += " " + kind + " " + std::to_string(n);
  return s + " (records skipped or adjusted at reading)";
}

std::size_t readerCount(const std::map<std::string, ReadReport>& reports, const char* file, std::string_view kind) {
  const auto it = reports.find(file);
  return it == reports.end() ? 0 : it->second.count(kind);
}

}  // namespace

std::string formatRunSummary(const GinsRunResult& r, const GinsConfig& config, const std::string& prefix) {
  std::string o;
  char buf[512];
  auto line = [&](const std::string& text) { o += prefix + text + "\n"; };
  const GinsCounters& c = r.counters;
  if (!r.failure.empty() || r.totals.poses == 0) {
    line("result: NO OUTPUT: " + (r.failure.empty() ? std::string("no pose") : r.failure));
  } else {
    std::snprintf(buf, sizeof buf, "result: %lld poses, SOW %.3f to %.3f; %d optimizations; status %s", r.totals.poses,
                  toWeekSow(r.totals.first_pose_t).sow, toWeekSow(r.totals.last_pose_t).sow, c.optimizations,
                  toString(r.status).c_str());
    line(buf);
  }
  line(formatAnomalies(runAnomalies(r, config)));
  line("inputs: " + (r.inputs.source.empty() ? std::string("measurement stream") : r.inputs.source));
  for (const auto& [name, what] : r.inputs.files)
    line("  " + name + ": " + what + "; " + warningsOf(r.inputs.reports, name));
  const std::size_t sigma_zero_read = readerCount(r.inputs.reports, "gnss.pos", read_warning::kGnssSigmaZero);
  std::snprintf(buf, sizeof buf, "sensors: IMU used (%lld samples, %d gaps bridged)", r.imu_samples, c.imu_gaps);
  line(buf);
  std::snprintf(buf, sizeof buf,
                "  GNSS %s: %d of %d fixes used; dropped at reading: %zu sigma = 0; rejected: %d sigma = 0, %d NaN, "
                "%d sigma > max, %d off-grid, %d late, %d outliers; %d sigma floored to %.4g m; %d down-weighted",
                c.gnss_used > 0 ? "used" : "NOT used", c.gnss_used, c.gnss_received, sigma_zero_read,
                c.gnss_rejected_sigma_zero, c.gnss_rejected_not_finite, c.gnss_rejected_std, c.gnss_rejected_off_grid,
                c.gnss_rejected_late, c.gnss_rejected_outlier, c.gnss_sigma_floored, config.gnss_min_std_m,
                c.gnss_downweighted);
  line(buf);
  const long long odo_samples = c.odometer_received + r.imu_samples_with_speed;
  if (config.odometer_enabled) {
    std::snprintf(
        buf, sizeof buf, "  odometer %s (odometer.enabled: true; %d odometer samples, %lld IMU samples with speed)",
        odo_samples > 0 ? "used" : "NOT used: no odometer data", c.odometer_received, r.imu_samples_with_speed);
  } else {
    std::snprintf(buf, sizeof buf, "  odometer not used (odometer.enabled: false)%s",
                  odo_samples > 0 ? "; WARNING: the input has odometer data that was ignored" : "");
  }
  line(buf);
  if (config.mode == EstimatorMode::kGins) {
    if (r.images > 0) line("  camera not used (mode gins): " + std::to_string(r.images) + " frames ignored");
  } else {
    const GinsRunTotals& t = r.totals;
    std::snprintf(buf, sizeof buf,
                  "  camera used (mode %s): %lld frames, %d before initialization, %d to the front-end, %lld "
                  "unreadable; %d keyframes (%d dropped), %d observation frames; up to %d landmarks in the window; "
                  "reprojection factors %d, of which %d failed the chi-square test; %d observations culled, %d "
                  "landmarks removed",
                  toString(config.mode).c_str(), r.images, c.frames_before_init, c.frames_processed,
                  r.images_unreadable, c.keyframes, c.keyframes_dropped, c.observation_frames, t.landmarks_max,
                  t.visual_factors, t.visual_rejected_chi2, t.observations_culled, t.landmarks_removed);
    line(buf);
    if (config.mode == EstimatorMode::kVins)
      line("  mode vins: GNSS used for the first " + std::to_string(config.visual.vins_gnss_s) +
           " s after "
           "initialization; " +
           std::to_string(c.gnss_unused_vins) + " later fixes not used");
  }
  line("settings: mode " + toString(config.mode) + "; " +
       (r.inputs.config_source.empty() ? std::string("configuration given by the caller") : r.inputs.config_source) +
       "; the configuration used is config.yaml beside these outputs");
  std::snprintf(buf, sizeof buf,
                "  window.size %d, chi2.enabled %s, zupt.enabled %s, gnss.min_std_m %.4g, gnss.outlier_rejection %s, "
                "init.min_speed_m_per_s %.3g, init.min_moving_epochs %d, earth_rotation %s",
                config.window_size, config.chi2_enabled ? "true" : "false", config.zupt_enabled ? "true" : "false",
                config.gnss_min_std_m, config.gnss_outlier_rejection ? "true" : "false", config.init_min_speed_m_per_s,
                config.init_min_moving_epochs, config.earth_rotation ? "true" : "false");
  line(buf);
  return o;
}

const std::vector<std::string>& ginsOutputNames() {
  static const std::vector<std::string> names = {"gvins.nav",      "trajectory.txt", "imu_err.txt", "gvins.std",
                                                 "statistics.txt", "config.yaml",    "tracking.txt"};
  return names;
}

void clearGinsOutputs(const std::string& dir) { clearOutputFiles(dir, ginsOutputNames()); }

void writeGinsOutputs(const std::string& dir, const GinsRunResult& r, const RunConfig& config) {
  GVINS_ASSERT(r.nav.size() == static_cast<std::size_t>(r.totals.poses) && r.stats.size() == r.node_states.size() &&
                   r.stats.size() == r.imu_errors.size(),
               "writeGinsOutputs needs a result with its records kept (GinsRunOptions::keep_records)");
  GinsOutputStream out(dir, config);
  for (std::size_t i = 0; i < r.nav.size(); ++i) out.addPose(r.nav[i], r.trajectory[i]);
  for (std::size_t i = 0; i < r.stats.size(); ++i) {
    const OptimizationStats& st = r.stats[i];
    std::optional<NavSigmaRecord> sigma;
    if (st.newest_pose_covariance && st.newest_speed_bias_covariance && r.frame)
      sigma = navSigmaFromCovariance(r.node_states[i], *st.newest_pose_covariance, *st.newest_speed_bias_covariance,
                                     *r.frame);
    out.addOptimization(st, r.imu_errors[i], sigma);
  }
  out.finish(r);
}

}  // namespace gvins::tools
