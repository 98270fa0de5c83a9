#include "gvins/tools/run_truth_recorder.h"

#include <utility>

namespace gvins::tools {

RunTruthRecorder::RunTruthRecorder(const sim::Simulator& sim) : sim_(sim), camera_(trueCameraCalibration(sim)) {}

void RunTruthRecorder::addPose(const StampedPose& pose) { truth_.push_back(truthPoseAt(sim_, pose.t)); }

void RunTruthRecorder::addOptimization(const OptimizationStats& stats, const NavState& node) {
  scoreOptimization(stats, node, sim_, camera_, &optimizations_);
  nodes_.push_back(reportNode(sim_, node, stats));
}

void RunTruthRecorder::gnssEpoch(const sim::GnssEpochTruth& epoch) {
  if (epochShownInReport(sim_, epoch)) gnss_.push_back({epoch.t, epoch.state});
}

GinsSeedFigures RunTruthRecorder::score(GinsRunResult run, EstimatorMode mode, double skip_s) {
  return scoreGinsRun(sim_, std::move(run), mode, skip_s, truth_, std::move(optimizations_));
}

ReportInput RunTruthRecorder::reportInput(const GinsRunResult& run, const EvalOptions& options,
                                          const EvalResult& result) const {
  return scenarioReportInput(sim_, run, truth_, nodes_, gnss_, options, result);
}

}  // namespace gvins::tools
