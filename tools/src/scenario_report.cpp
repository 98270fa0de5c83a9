#include "gvins/tools/scenario_report.h"

#include "gvins/tools/gins_scenario.h"

#include <utility>

namespace gvins::tools {

ReportNode reportNode(const sim::Simulator& sim, const NavState& n, const OptimizationStats& stats) {
  const sim::TruthState tr = sim.truth().atTime(n.t);
  return {n.t, {n.t, n.p_w_b, n.q_w_b}, {n.t, tr.p_w, tr.q_w_b()}, stats.newest_pose_covariance};
}

bool epochShownInReport(const sim::Simulator& sim, const sim::GnssEpochTruth& g) {
  return g.t >= sim.scenario().start_time && g.t <= sim.truth().endTime();
}

ReportInput scenarioReportInput(const sim::Simulator& sim, const GinsRunResult& run, std::vector<StampedPose> truth,
                                std::vector<ReportNode> nodes, std::vector<ReportGnssEpoch> gnss,
                                const EvalOptions& options, const EvalResult& result) {
  ReportInput in;
  in.truth = std::move(truth);
  // Time zero of the plots: the scenario start, to which its outage keys are relative.
  in.t0 = sim.scenario().start_time;
  in.est = run.trajectory;
  in.options = options;
  in.result = result;
  in.nodes = std::move(nodes);
  in.gnss = std::move(gnss);
  in.frames = run.frames;
  return in;
}

ReportInput scenarioReportInput(const sim::Simulator& sim, const GinsRunResult& run, const EvalOptions& options,
                                const EvalResult& result) {
  std::vector<ReportNode> nodes;
  for (std::size_t i = 0; i < run.stats.size() && i < run.node_states.size(); ++i)
    nodes.push_back(reportNode(sim, run.node_states[i], run.stats[i]));
  std::vector<ReportGnssEpoch> gnss;
  for (const sim::GnssEpochTruth& g : sim.data().gnss_truth)
    if (epochShownInReport(sim, g)) gnss.push_back({g.t, g.state});
  return scenarioReportInput(sim, run, truthAt(sim, run.trajectory), std::move(nodes), std::move(gnss), options,
                             result);
}

ScenarioReportRecorder::ScenarioReportRecorder(const sim::Simulator& sim, const std::string& dir,
                                               GinsRunObserver* next)
    : sim_(sim), next_(next), tables_(dir, sim.scenario().start_time) {}

void ScenarioReportRecorder::addPose(const StampedPose& pose) {
  if (!first_) {
    first_ = pose;
    // The outages inside the data after the first pose: for every pose but the last, those of the whole estimate.
    const StampedPose end{sim_.truth().endTime(), pose.p, pose.q};
    outages_after_first_ = outagesInside(sim_, {pose, end});
  }
  last_ = pose;
  tables_.addPose(truthPoseAt(sim_, pose.t), pose, outages_after_first_);
  if (next_ != nullptr) next_->addPose(pose);
}

void ScenarioReportRecorder::addOptimization(const OptimizationStats& stats, const NavState& node) {
  tables_.addNode(reportNode(sim_, node, stats));
  if (next_ != nullptr) next_->addOptimization(stats, node);
}

void ScenarioReportRecorder::gnssEpoch(const sim::GnssEpochTruth& epoch) {
  if (epochShownInReport(sim_, epoch)) tables_.addGnssEpoch({epoch.t, epoch.state});
}

std::vector<StampedPose> ScenarioReportRecorder::estimateEnds() const {
  if (!first_) return {};
  return {*first_, *last_};
}

ReportInput ScenarioReportRecorder::finish(const EvalOptions& options, const EvalResult& result) {
  ReportInput in;
  in.streamed_tables = tables_.commit(options.outages);
  in.t0 = sim_.scenario().start_time;
  in.options = options;
  in.result = result;
  return in;
}

}  // namespace gvins::tools
