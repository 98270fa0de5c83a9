#pragma once
/// The report of a simulated run (`gvins scenario --out`): the evaluation plus what only the simulator and the
/// estimator know (GNSS fix states and outages, node covariances, camera frames), as a ReportInput.

#include "gvins/simulator/simulator.h"
#include "gvins/tools/gins_runner.h"
#include <optional>
#include <string>
#include <vector>

#include "gvins/tools/report_data.h"
#include "gvins/tools/report_table_stream.h"
#include "gvins/tools/trajectory_metrics.h"

namespace gvins::tools {

/// The report input of `run` on `sim`, evaluated with `options` (scenarioEvalOptions) into `result`: truth at the
/// estimate's poses, the estimator's nodes with the truth at their times and their covariances (when computed), the
/// simulated GNSS fix state of every epoch, and the front-end's frames. Title, facts and checks are the caller's.
ReportInput scenarioReportInput(const sim::Simulator& sim, const GinsRunResult& run, const EvalOptions& options,
                                const EvalResult& result);
/// The same with what it asks the simulation for already taken (RunTruthRecorder, on a streamed simulation): the
/// truth at each pose of run.trajectory, the report node of each optimization (reportNode) and the epochs shown.
ReportInput scenarioReportInput(const sim::Simulator& sim, const GinsRunResult& run, std::vector<StampedPose> truth,
                                std::vector<ReportNode> nodes, std::vector<ReportGnssEpoch> gnss,
                                const EvalOptions& options, const EvalResult& result);

/// One node of the report: the newest node after an optimization, the truth at its time, its covariance.
ReportNode reportNode(const sim::Simulator& sim, const NavState& node, const OptimizationStats& stats);
/// Whether the report shows the epoch: those inside the data.
bool epochShownInReport(const sim::Simulator& sim, const sim::GnssEpochTruth& epoch);

/// Sees the simulation's GNSS epochs as they are made (fed by the dataset's record sink of a streamed run).
class GnssEpochObserver {
 public:
  virtual ~GnssEpochObserver() = default;
  virtual void gnssEpoch(const sim::GnssEpochTruth& epoch) = 0;
};

/// The report of a run on a streamed simulation (`gvins scenario --out` without a camera, doc/memory.md), whose
/// truth answers only near the newest time asked and whose run keeps no record, written as the run goes: the
/// truth at each pose and node taken when the run yields it (a GinsRunObserver, which forwards every record to
/// `next` when given), the fix state of each GNSS epoch when the simulation makes it (gnssEpoch, from the dataset's
/// record sink), each row to its table (ReportTableStream) in `dir`. Nothing is kept but the first and the last
/// pose. The tables are those writeReportData writes from scenarioReportInput of the same run on a whole
/// simulation, byte for byte (tests/tools/scenario_report_stream_test.cpp).
class ScenarioReportRecorder final : public GinsRunObserver, public GnssEpochObserver {
 public:
  /// Clears an earlier report from `dir` and opens its tables.
  ScenarioReportRecorder(const sim::Simulator& sim, const std::string& dir, GinsRunObserver* next);
  void addPose(const StampedPose& pose) override;
  void addOptimization(const OptimizationStats& stats, const NavState& node) override;
  void gnssEpoch(const sim::GnssEpochTruth& epoch) override;
  /// The first and the last pose of the estimate so far (what scenarioEvalOptions reads of it); empty before one.
  std::vector<StampedPose> estimateEnds() const;
  /// Commits the tables and gives the report input (no rows: ReportInput::streamed_tables), evaluated with
  /// `options` (scenarioEvalOptions of estimateEnds()) into `result`, for writeReportSummary.
  ReportInput finish(const EvalOptions& options, const EvalResult& result);

 private:
  const sim::Simulator& sim_;
  GinsRunObserver* next_ = nullptr;
  ReportTableStream tables_;
  std::vector<OutageInterval> outages_after_first_;
  std::optional<StampedPose> first_, last_;
};

}  // namespace gvins::tools
