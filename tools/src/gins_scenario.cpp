#include "gvins/tools/gins_scenario.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/common/units.h"
#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/render/camera_config.h"
#include "gvins/tools/gins_run_scorer.h"
#include "gvins/tools/pose_nees.h"
#include "gvins/tools/run_config.h"

namespace gvins::tools {

StampedPose truthPoseAt(const sim::Simulator& sim, TimeNs t) {
  const sim::TruthState s = sim.truth().atTime(t);
  return {t, s.p_w, s.q_w_b()};
}

std::vector<StampedPose> truthAt(const sim::Simulator& sim, const std::vector<StampedPose>& est) {
  std::vector<StampedPose> truth;
  truth.reserve(est.size());
  for (const StampedPose& p : est) truth.push_back(truthPoseAt(sim, p.t));
  return truth;
}

std::vector<OutageInterval> outagesInside(const sim::Simulator& sim, const std::vector<StampedPose>& est) {
  std::vector<OutageInterval> out;
  const sim::Scenario& sc = sim.scenario();
  const TimeNs end = sim.truth().endTime();
  // Outage schedules are expanded far beyond the data: only windows inside the estimator output count.
  for (const sim::TimeWindow& w : sc.gnss.outages) {
    const TimeNs start = sc.start_time + secondsToNs(w.start);
    if (est.empty() || start < est.front().t || start >= std::min(end, est.back().t)) continue;
    out.push_back({start, std::min(secondsToNs(w.length), end - start)});
  }
  return out;
}

EvalOptions scenarioEvalOptions(const sim::Simulator& sim, const std::vector<StampedPose>& est,
                                AlignmentMode alignment) {
  EvalOptions options;
  options.alignment = alignment;
  options.outages = outagesInside(sim, est);
  return options;
}

EvalResult evaluateAgainstTruth(const sim::Simulator& sim, const std::vector<StampedPose>& est,
                                AlignmentMode alignment) {
  return evaluateTrajectories(truthAt(sim, est), est, scenarioEvalOptions(sim, est, alignment));
}

namespace {

RunConfig scenarioRunConfig(const sim::Simulator& sim, const GinsConfigAdjust& adjust,
                            const std::optional<std::string>& mode,
                            const std::optional<std::string>& config_file = std::nullopt) {
  RunConfig rc = runConfigForDataset(sim.sensors(), config_file);
  applyMode(&rc, mode.value_or("gins"), rc.camera.has_value());
  if (adjust) {
    adjust(rc);
    rc.estimator.validate("adjusted configuration");
  }
  return rc;
}

/// Runs `rc` on `stream` and scores it against `sim`'s truth (the configuration is built once, by the caller):
/// from the kept records after the run, or (`streaming`, modes without alignment) as the run goes. `track_oracle`:
/// the perfect-tracking ablation, or nullptr.
GinsSeedFigures runAndScore(const sim::Simulator& sim, MeasurementStream& stream, const RunConfig& rc, double skip_s,
                            bool streaming = false, TrackOracle* track_oracle = nullptr);

}  // namespace

namespace {
GinsSeedFigures simulateRunAndScore(const sim::Scenario& sc, const GinsConfigAdjust& adjust, double skip_s,
                                    const std::optional<std::string>& mode,
                                    const std::optional<std::string>& config_file, bool streaming) {
  // Streaming scores from a streamed simulation too (no simulated record held, a moving window of truth), cameras in
  // a fixed scene or a generated world included (frames rendered as the stream reaches them).
  const sim::Simulator sim(sc, {}, streaming ? sim::SimulatorStorage::kStreamed : sim::SimulatorStorage::kWhole);
  const RunConfig rc = scenarioRunConfig(sim, adjust, mode, config_file);
  if (rc.estimator.mode == EstimatorMode::kGins) {
    const std::unique_ptr<MeasurementStream> stream = sim.stream();
    return runAndScore(sim, *stream, rc, skip_s, streaming);
  }
  sim::CameraMeasurementStream stream(sim);
  GinsSeedFigures f = runAndScore(sim, stream, rc, skip_s, streaming);
  f.render_cache = stream.camera().cacheStats();
  return f;
}
}  // namespace

GinsSeedFigures runGinsScenario(const sim::Scenario& sc, const GinsConfigAdjust& adjust, double skip_s,
                                const std::optional<std::string>& mode,
                                const std::optional<std::string>& config_file) {
  return simulateRunAndScore(sc, adjust, skip_s, mode, config_file, false);
}

GinsSeedFigures runGinsScenarioStreaming(const sim::Scenario& sc, const GinsConfigAdjust& adjust, double skip_s,
                                         const std::optional<std::string>& mode,
                                         const std::optional<std::string>& config_file) {
  return simulateRunAndScore(sc, adjust, skip_s, mode, config_file, true);
}

GinsSeedFigures runGinsScenario(const sim::Simulator& sim, MeasurementStream& stream, const GinsConfigAdjust& adjust,
                                double skip_s, const std::optional<std::string>& mode,
                                const std::optional<std::string>& config_file, TrackOracle* track_oracle) {
  return runAndScore(sim, stream, scenarioRunConfig(sim, adjust, mode, config_file), skip_s, false, track_oracle);
}

namespace {

GinsSeedFigures runAndScore(const sim::Simulator& sim, MeasurementStream& stream, const RunConfig& rc, double skip_s,
                            bool streaming, TrackOracle* track_oracle) {
  GinsRunOptions options;
  options.track_oracle = track_oracle;
  if (!streaming) return scoreGinsRun(sim, runGins(stream, rc, options), rc.estimator.mode, skip_s);
  GinsRunScorer scorer(sim, skip_s, rc.estimator.mode);
  options.keep_records = false;
  options.observer = &scorer;
  return scorer.finish(runGins(stream, rc, options));
}

}  // namespace

std::optional<sim::render::CameraSimConfig> trueCameraCalibration(const sim::Simulator& sim) {
  const sim::Scenario& sc = sim.scenario();
  if (!sc.camera.IsDefined() || sc.camera.IsNull()) return std::nullopt;
  return sim::render::loadCameraSimConfig(sc.camera, sc.file, "sensors.camera");
}

void scoreOptimization(const OptimizationStats& st, const NavState& node, const sim::Simulator& sim,
                       const std::optional<sim::render::CameraSimConfig>& camera_truth, GinsSeedFigures* f) {
  if (camera_truth && st.extrinsic) {
    const sim::render::CameraSimConfig& cam = *camera_truth;
    f->calibration_time_s.push_back(nsToSeconds(st.t - sim.scenario().start_time));
    f->extrinsic_translation_error_m.push_back((st.extrinsic->translation() - cam.T_b_c.translation()).norm());
    f->extrinsic_rotation_error_deg.push_back(
        Eigen::AngleAxisd(cam.T_b_c.linear().transpose() * st.extrinsic->linear()).angle() / kDegToRad);
    f->td_error_ms.push_back((st.td_s - cam.td) / kMilliSecond);
    f->calibration_estimated.push_back(st.calibration_estimated);
  }
  if (!st.newest_pose_covariance) return;
  const sim::TruthState tr = sim.truth().atTime(node.t);
  const PoseNees n = poseNees({node.t, node.p_w_b, node.q_w_b}, {tr.t, tr.p_w, tr.q_w_b()}, *st.newest_pose_covariance);
  // The epoch a study averages over seeds: the GNSS second the optimization served, where its fix went to a
  // keyframe node a few ms away (whose time differs between seeds), else the node's own time.
  f->nees_time_s.push_back(st.gnss_second ? sim.truth().atTime(*st.gnss_second).time : tr.time);
  f->nees_pos.push_back(n.position);
  f->nees_att.push_back(n.attitude);
  f->nees_yaw.push_back(n.yaw);
}

GinsSeedFigures scoreGinsRun(const sim::Simulator& sim, GinsRunResult run, EstimatorMode mode, double skip_s) {
  const std::vector<StampedPose> truth = truthAt(sim, run.trajectory);
  GinsSeedFigures optimizations;
  const std::optional<sim::render::CameraSimConfig> camera_truth = trueCameraCalibration(sim);
  for (size_t i = 0; i < run.stats.size(); ++i) {
    scoreOptimization(run.stats[i], run.node_states[i], sim, camera_truth, &optimizations);
  }
  return scoreGinsRun(sim, std::move(run), mode, skip_s, truth, std::move(optimizations));
}

GinsSeedFigures scoreGinsRun(const sim::Simulator& sim, GinsRunResult run, EstimatorMode mode, double skip_s,
                             const std::vector<StampedPose>& truth, GinsSeedFigures optimizations) {
  GVINS_ASSERT(truth.size() == run.trajectory.size(), "the truth at every pose of the run");
  const sim::Scenario& sc = sim.scenario();
  GinsSeedFigures f = std::move(optimizations);
  f.run = std::move(run);
  f.rte_percent.fill(std::numeric_limits<double>::quiet_NaN());
  f.rre_deg.fill(std::numeric_limits<double>::quiet_NaN());
  const std::vector<StampedPose>& est = f.run.trajectory;
  for (size_t i = 0; i < est.size(); ++i) {
    const double e = (est[i].p - truth[i].p).norm();
    // A NaN compares false with everything: the finite flag, not the maximum, reports it.
    if (!std::isfinite(e) || !est[i].q.coeffs().allFinite()) f.finite = false;
    else f.max_position_error_m = std::max(f.max_position_error_m, e);
  }
  for (const NavState& n : f.run.node_states) {
    if (!n.p_w_b.allFinite() || !n.v_w_b.allFinite() || !n.q_w_b.coeffs().allFinite()) f.finite = false;
  }
  // Absolute errors over the poses outside the outages and after the first skip_s; drift inside the outages.
  const std::vector<OutageInterval> outages = outagesInside(sim, est);
  std::vector<StampedPose> est_scored, truth_scored, est_after_skip, truth_after_skip;
  for (size_t i = 0; i < est.size(); ++i) {
    const TimeNs t = est[i].t;
    if (t < sc.start_time + secondsToNs(skip_s)) continue;
    est_after_skip.push_back(est[i]);
    truth_after_skip.push_back(truth[i]);
    const bool in_outage = std::any_of(outages.begin(), outages.end(), [t](const OutageInterval& o) {
      return t >= o.start && t <= o.start + o.duration;
    });
    if (in_outage) continue;
    est_scored.push_back(est[i]);
    truth_scored.push_back(truth[i]);
  }
  if (est_scored.size() >= 2) {
    const EvalResult e = evaluateTrajectories(truth_scored, est_scored);
    f.horiz_rms_m = e.position_unaligned.horizontal.rmse;
    f.roll_rms_deg = e.attitude.roll.rmse;
    f.pitch_rms_deg = e.attitude.pitch.rmse;
    f.yaw_rms_deg = e.attitude.yaw.rmse;
    EvalOptions aligned;
    aligned.alignment = mode == EstimatorMode::kVins ? AlignmentMode::kPosYaw : AlignmentMode::kNone;
    const EvalResult ea = evaluateTrajectories(truth_scored, est_scored, aligned);
    f.ate_m = ea.ate_m.rmse;
    f.are_deg = ea.are_deg.rmse;
  }
  if (f.finite && est_after_skip.size() >= 2) {
    EvalOptions relative;
    relative.relative.distances_m.assign(kRelativeDistancesM.begin(), kRelativeDistancesM.end());
    const EvalResult er = evaluateTrajectories(truth_after_skip, est_after_skip, relative);
    for (const RelativeErrorAtDistance& rel : er.relative) {
      for (size_t k = 0; k < kRelativeDistancesM.size(); ++k) {
        if (rel.distance_m != kRelativeDistancesM[k] || rel.pairs.empty()) continue;
        f.rte_percent[k] = rel.rte_percent.mean;
        f.rre_deg[k] = rel.rre_deg.mean;
      }
    }
  }
  if (!outages.empty()) {
    const OutageReport drift = outageDrift(truth, est, outages);
    f.outage_drift_rms_m = drift.rms_max_horizontal_m;
    f.outages = static_cast<int>(drift.outages.size());
  }
  f.real_time_factor = f.run.wall_seconds > 0 ? f.run.data_seconds / f.run.wall_seconds : 0.0;
  return f;
}

std::map<std::string, double> scenarioMetrics(const GinsSeedFigures& f) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::map<std::string, double> m = {{"ate_m", f.ate_m},
                                     {"are_deg", f.are_deg},
                                     {"horiz_rms_m", f.horiz_rms_m},
                                     {"roll_rms_deg", f.roll_rms_deg},
                                     {"pitch_rms_deg", f.pitch_rms_deg},
                                     {"yaw_rms_deg", f.yaw_rms_deg},
                                     {"max_position_error_m", f.finite ? f.max_position_error_m : nan}};
  if (f.outages > 0) m["outage_drift_rms_m"] = f.outage_drift_rms_m;
  if (!f.calibration_time_s.empty()) {
    m["extrinsic_translation_error_m"] = f.extrinsic_translation_error_m.back();
    m["extrinsic_rotation_error_deg"] = f.extrinsic_rotation_error_deg.back();
    m["td_abs_error_ms"] = std::abs(f.td_error_ms.back());
  }
  for (size_t k = 0; k < kRelativeDistancesM.size(); ++k) {
    // A run too short for a distance has no pair there: the metric does not apply (absent, not NaN).
    if (std::isnan(f.rte_percent[k])) continue;
    const std::string d = std::to_string(static_cast<int>(kRelativeDistancesM[k]));
    m["rte_" + d + "m_percent"] = f.rte_percent[k];
    m["rre_" + d + "m_deg"] = f.rre_deg[k];
  }
  return m;
}

}  // namespace gvins::tools
