#include "gvins/tools/trajectory_metrics.h"

#include <string>

#include "gvins/common/error.h"

namespace gvins::tools {

EvalResult evaluateTrajectories(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est,
                                const EvalOptions& options) {
  EvalResult r;
  r.n_truth = truth.size();
  r.n_est = est.size();
  r.alignment = options.alignment;
  const Association a = associate(truth, est, options.association);
  r.n_matched = a.size();
  if (a.size() < 2) {
    throw InputError("--est: only " + std::to_string(a.size()) +
                         " poses associate with the truth (need 2; check the time stamps and --max-dt)");
  }
  const std::vector<StampedPose> gt = selectPoses(truth, a.truth_index);
  const std::vector<StampedPose> es = selectPoses(est, a.est_index);

  r.transform = computeAlignment(es, gt, options.alignment);
  const std::vector<StampedPose> es_aligned = applyAlignment(r.transform, es);
  r.ate_m = computeStatistics(translationErrors(gt, es_aligned));
  r.are_deg = computeStatistics(rotationErrorsDeg(gt, es_aligned));
  r.attitude = attitudeAxisErrors(gt, es_aligned);
  r.position_unaligned = positionComponentErrors(gt, es);
  // Relative errors use the unaligned estimate; only the sim3 scale enters (rpg compute_relative_error).
  r.relative = relativeErrors(gt, es, r.transform.scale, options.relative);
  r.outages = outageDrift(gt, es, options.outages);
  return r;
}

}  // namespace gvins::tools
