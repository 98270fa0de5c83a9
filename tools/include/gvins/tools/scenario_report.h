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

}  // namespace gvins::tools
