#pragma once
/// The truth a run that keeps its records needs afterwards, taken while it runs (doc/memory.md, "Mode vins"): mode
/// vins is aligned over the whole trajectory after the run (posyaw), so its scores, its table and its report are
/// made at the end from the kept records; on a streamed simulation, whose truth answers only near the newest time
/// asked, the truth at every pose and node and the fix state of every GNSS epoch must be taken as they pass. This
/// holds them (about 130 B per pose) instead of the whole simulation (about 100 kB per second of data).

#include <optional>
#include <vector>

#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/gins_scenario.h"
#include "gvins/tools/report_data.h"
#include "gvins/tools/scenario_report.h"
#include "gvins/tools/trajectory_metrics.h"

namespace gvins::tools {

class RunTruthRecorder final : public GinsRunObserver, public GnssEpochObserver {
 public:
  explicit RunTruthRecorder(const sim::Simulator& sim);
  /// The truth at the pose (truthPoseAt).
  void addPose(const StampedPose& pose) override;
  /// The optimization's scores (scoreOptimization) and its report node (the truth at the newest node).
  void addOptimization(const OptimizationStats& stats, const NavState& node) override;
  /// The epoch's fix state, for the report (from the simulation's record sink).
  void gnssEpoch(const sim::GnssEpochTruth& epoch) override;

  /// The truth at every pose so far, in order.
  const std::vector<StampedPose>& truth() const { return truth_; }
  /// scoreGinsRun of `run` on the truth taken: the figures scoreGinsRun gives on a whole simulation, bit for bit.
  /// Moves the optimizations' scores out: call once.
  GinsSeedFigures score(GinsRunResult run, EstimatorMode mode, double skip_s);
  /// scenarioReportInput of `run` on the truth taken: the same input as on a whole simulation.
  ReportInput reportInput(const GinsRunResult& run, const EvalOptions& options, const EvalResult& result) const;

 private:
  const sim::Simulator& sim_;
  std::optional<sim::render::CameraSimConfig> camera_;
  std::vector<StampedPose> truth_;
  GinsSeedFigures optimizations_;
  std::vector<ReportNode> nodes_;
  std::vector<ReportGnssEpoch> gnss_;
};

}  // namespace gvins::tools
