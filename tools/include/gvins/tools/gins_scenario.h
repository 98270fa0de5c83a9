#pragma once
/// A simulated GNSS/INS run in-process (simulate, run, compare with the truth without alignment): shared by
/// `gvins scenario`, the scenario tests and the figures program (tests/bench/gins_figures.cpp). Configured by
/// the one route (runConfigForDataset on Simulator::sensors()), scored by the metrics library of `gvins eval`.

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gvins/simulator/render/render_cache.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/run_config.h"
#include "gvins/tools/trajectory_metrics.h"

namespace gvins::tools {

/// The simulator truth at time `t` (IMU centre, w frame).
StampedPose truthPoseAt(const sim::Simulator& sim, TimeNs t);
/// The simulator truth at the times of `est` (truthPoseAt of each).
std::vector<StampedPose> truthAt(const sim::Simulator& sim, const std::vector<StampedPose>& est);

/// The scenario's GNSS outages that start inside the estimator output `est`, clipped to the end of the run.
std::vector<OutageInterval> outagesInside(const sim::Simulator& sim, const std::vector<StampedPose>& est);

/// The evaluation options of evaluateAgainstTruth: `alignment` and the outages inside `est` (default association).
EvalOptions scenarioEvalOptions(const sim::Simulator& sim, const std::vector<StampedPose>& est,
                                AlignmentMode alignment = AlignmentMode::kNone);

/// `est` scored against the simulator truth as `gvins eval` does it, by default without alignment: absolute errors
/// over every pose, relative errors, and the drift in the outages (outagesInside). Mode vins is scored after a
/// position + yaw alignment, as the paper scores IC-VINS.
EvalResult evaluateAgainstTruth(const sim::Simulator& sim, const std::vector<StampedPose>& est,
                                AlignmentMode alignment = AlignmentMode::kNone);

/// Accuracy of one run against the simulator truth (metrics library). RMS values exclude GNSS outages and the
/// first `skip_s`.
struct GinsSeedFigures {
  double horiz_rms_m = 0.0;         ///< horizontal position error RMS (m), unaligned
  double roll_rms_deg = 0.0;        ///< per-axis attitude error RMS (deg): Euler angles of R_truth⁻¹ R_est
  double pitch_rms_deg = 0.0;
  double yaw_rms_deg = 0.0;
  /// ATE / ARE RMSE (m, deg) over the scored poses, after the mode's alignment (posyaw for vins, none otherwise).
  double ate_m = 0.0;
  double are_deg = 0.0;
  double outage_drift_rms_m = 0.0;  ///< RMS over outages of the maximum horizontal error inside each
  int outages = 0;                  ///< outages that fell inside the estimator output
  /// Largest 3D position error (m), unaligned, over every pose of the output (outages and the first skip_s
  /// included): what a divergence check looks at.
  double max_position_error_m = 0.0;
  /// Every output pose and every optimized node state is finite (no NaN or infinity anywhere).
  bool finite = true;
  /// Relative errors over kRelativeDistancesM (the paper's Tables I and II): mean RTE (%) and RRE (deg) over the
  /// pairs of every pose after skip_s (outages included: a relative error spans them), no alignment needed.
  /// NaN at a distance the run is too short for.
  std::array<double, 4> rte_percent{}, rre_deg{};
  double real_time_factor = 0.0;    ///< data seconds per processing second
  /// NEES of the newest node after each optimization (position and attitude, 3 DoF each), when the config
  /// asked for covariances; times in s since the scenario start. Outage nodes included.
  std::vector<double> nees_time_s, nees_pos, nees_att;
  /// 1-DoF NEES of the heading alone: the w-frame vertical component of the attitude error (ideal mean 1).
  std::vector<double> nees_yaw;
  /// Camera calibration error (estimated minus the true calibration the frames were rendered with) after each
  /// optimization, in a run with a camera: times in s since the scenario start; |Δt_b_c| (m), the angle of
  /// R_b_c_true^T R_b_c_est (deg), td_est - td_true (ms). The last entry is the final error (scenarioMetrics).
  std::vector<double> calibration_time_s, extrinsic_translation_error_m, extrinsic_rotation_error_deg, td_error_ms;
  /// Whether the calibration was free in that optimization (GinsWindow releases it with a full window).
  std::vector<bool> calibration_estimated;
  GinsRunResult run;
  /// Lookups of the render cache by the camera of this run (all zero without a camera or a cache): depend on what
  /// the cache held when the run started, so they are figures of the run, not of the estimate.
  sim::render::RenderCache::Stats render_cache;
};

/// The distances (m) of the relative errors: 50, 100, 150, 200 m, as the paper and `gvins eval`.
inline constexpr std::array<double, 4> kRelativeDistancesM = {50.0, 100.0, 150.0, 200.0};

/// The metrics of a run by the names of the Monte Carlo files (montecarlo::seedMetrics(): ate_m, are_deg,
/// horiz_rms_m, ..., rte_50m_percent, rre_50m_deg, ...): what a study records per seed, what the stored bounds
/// (scenario_bounds.h) bound and what `gvins scenario` and the scenario tests check. A metric that does not apply
/// is absent (outage drift without an outage, a relative error the run is too short for, the calibration errors
/// extrinsic_translation_error_m, extrinsic_rotation_error_deg and td_abs_error_ms at the end of a run without a
/// camera); a non-finite value (a diverged run) is NaN.
std::map<std::string, double> scenarioMetrics(const GinsSeedFigures& f);

/// Scores a finished run of `sim`'s data against its truth (what runGinsScenario does after running): the
/// alignment of `mode` (posyaw for vins), RMS values outside GNSS outages and after the first `skip_s`.
GinsSeedFigures scoreGinsRun(const sim::Simulator& sim, GinsRunResult run, EstimatorMode mode, double skip_s = 0.0);
/// The same with what it asks the truth for already taken: `truth`, the truth at each pose of run.trajectory
/// (truthPoseAt), and `optimizations`, scoreOptimization of every optimization of the run in order (its series
/// only): for a streamed simulation, whose truth answers only near the newest time asked, these are taken as the run
/// goes (mode vins in `gvins scenario`: RunTruthRecorder). The same figures, bit for bit.
GinsSeedFigures scoreGinsRun(const sim::Simulator& sim, GinsRunResult run, EstimatorMode mode, double skip_s,
                             const std::vector<StampedPose>& truth, GinsSeedFigures optimizations);

/// The true camera calibration of `sim`'s scenario (its camera section; sensors.yaml states camera.assumed), or
/// none without a camera.
std::optional<sim::render::CameraSimConfig> trueCameraCalibration(const sim::Simulator& sim);

/// Appends one optimization's scores to `f`: the calibration error against `camera_truth` (when there is a camera
/// and the optimization reports an extrinsic) and the NEES of its newest `node` against the truth (when it has a
/// covariance). The one definition for scoring after a run (scoreGinsRun) and during it (GinsRunScorer).
void scoreOptimization(const OptimizationStats& st, const NavState& node, const sim::Simulator& sim,
                       const std::optional<sim::render::CameraSimConfig>& camera_truth, GinsSeedFigures* f);

/// Changes a figures program makes to the configuration the route gives (covariance on, ablations of the
/// estimator or of the front-end...).
using GinsConfigAdjust = std::function<void(RunConfig&)>;

/// Simulates `sc`, configures the estimator by runConfigForDataset(Simulator::sensors(), `config_file`: the
/// YAML of `gvins scenario --config`), applyMode(`mode`: "gins", "vins", "gvins"; absent: gins, the GNSS/INS
/// figures) then `adjust`, runs it in-process (the camera rendered in-process for vins and gvins) and evaluates it.
GinsSeedFigures runGinsScenario(const sim::Scenario& sc, const GinsConfigAdjust& adjust = {}, double skip_s = 0.0,
                                const std::optional<std::string>& mode = std::nullopt,
                                const std::optional<std::string>& config_file = std::nullopt);
/// runGinsScenario without keeping the records: scored as the run goes (GinsRunScorer, gins_run_scorer.h), and a
/// scenario without a generated world simulated as it is read (SimulatorStorage::kStreamed; a camera renders each
/// frame as the stream reaches it), so that memory does not grow with the data (the Monte Carlo workers); the
/// figures are the same, bit for bit, and `run` holds no record (its totals are there). Mode vins, aligned over the
/// whole trajectory after the run, keeps its scored poses in a temporary file for that (GinsRunScorer).
GinsSeedFigures runGinsScenarioStreaming(const sim::Scenario& sc, const GinsConfigAdjust& adjust, double skip_s,
                                         const std::optional<std::string>& mode,
                                         const std::optional<std::string>& config_file);
/// The same on a given stream of `sim`'s measurements: for several modes or variants over one rendering (frames
/// rendered once, kept in a VectorStream and replayed), or with a stream that records what it passes on.
/// `track_oracle`: the perfect-tracking ablation (track_oracle.h), or nullptr.
GinsSeedFigures runGinsScenario(const sim::Simulator& sim, MeasurementStream& stream, const GinsConfigAdjust& adjust,
                                double skip_s, const std::optional<std::string>& mode,
                                const std::optional<std::string>& config_file = std::nullopt,
                                TrackOracle* track_oracle = nullptr);

}  // namespace gvins::tools
