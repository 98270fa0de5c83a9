#include "gvins/tools/scenario_report.h"

#include "gvins/tools/gins_scenario.h"

namespace gvins::tools {

ReportInput scenarioReportInput(const sim::Simulator& sim, const GinsRunResult& run, const EvalOptions& options,
                                const EvalResult& result) {
  ReportInput in;
  in.truth = truthAt(sim, run.trajectory);
  // Time zero of the plots: the scenario start, to which its outage keys are relative.
  const TimeNs start = sim.scenario().start_time;
  in.t0 = start;
  in.est = run.trajectory;
  in.options = options;
  in.result = result;
  for (std::size_t i = 0; i < run.stats.size() && i < run.node_states.size(); ++i) {
    const NavState& n = run.node_states[i];
    const sim::TruthState tr = sim.truth().atTime(n.t);
    in.nodes.push_back({n.t, {n.t, n.p_w_b, n.q_w_b}, {n.t, tr.p_w, tr.q_w_b()}, run.stats[i].newest_pose_covariance});
  }
  for (const sim::GnssEpochTruth& g : sim.data().gnss_truth)
    if (g.t >= start && g.t <= sim.truth().endTime()) in.gnss.push_back({g.t, g.state});
  for (const FrameRecord& f : run.frames) in.frames.push_back({f.t, f.type, f.features, f.landmarks});
  return in;
}

}  // namespace gvins::tools
