#pragma once
/// The report of a simulated run (`gvins scenario --out`): the evaluation plus what only the simulator and the
/// estimator know (GNSS fix states and outages, node covariances, camera frames), as a ReportInput.

#include "gvins/simulator/simulator.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/report_data.h"
#include "gvins/tools/trajectory_metrics.h"

namespace gvins::tools {

/// The report input of `run` on `sim`, evaluated with `options` (scenarioEvalOptions) into `result`: truth at the
/// estimate's poses, the estimator's nodes with the truth at their times and their covariances (when computed), the
/// simulated GNSS fix state of every epoch, and the front-end's frames. Title, facts and checks are the caller's.
ReportInput scenarioReportInput(const sim::Simulator& sim, const GinsRunResult& run, const EvalOptions& options,
                                const EvalResult& result);

/// The same report input taken as a run on a streamed simulation goes (`gvins scenario --out` without a camera,
/// doc/memory.md), whose truth answers only near the newest time asked and whose run keeps no record: the truth at
/// each pose and node when the run yields it (a GinsRunObserver, which forwards every record to `next` when given),
/// the fix state of each GNSS epoch when the simulation makes it (gnssEpoch, from the dataset's record sink).
/// input() gives what scenarioReportInput gives for the same run on a whole simulation, bit for bit.
class ScenarioReportRecorder final : public GinsRunObserver {
 public:
  ScenarioReportRecorder(const sim::Simulator& sim, GinsRunObserver* next) : sim_(sim), next_(next) {}
  void addPose(const StampedPose& pose) override;
  void addOptimization(const OptimizationStats& stats, const NavState& node) override;
  void gnssEpoch(const sim::GnssEpochTruth& epoch);
  /// The estimate's poses so far (for scenarioEvalOptions).
  const std::vector<StampedPose>& estimate() const { return in_.est; }
  /// The report input, evaluated with `options` into `result`; the recorder gives its records away.
  ReportInput input(const EvalOptions& options, const EvalResult& result);

 private:
  const sim::Simulator& sim_;
  GinsRunObserver* next_ = nullptr;
  ReportInput in_;
};

}  // namespace gvins::tools
