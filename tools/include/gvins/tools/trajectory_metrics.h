#pragma once
/// Trajectory evaluation as `gvins eval` does it (DESIGN §6): association, alignment, absolute errors
/// (ATE, ARE, per-axis attitude), unaligned horizontal/vertical position errors, relative errors over
/// travelled distance (RTE %, RRE deg) and outage drift. The parts are usable on their own through the
/// headers included here.

#include <cstddef>
#include <vector>

#include "gvins/common/io/tum_trajectory.h"
#include "gvins/tools/absolute_errors.h"
#include "gvins/tools/error_statistics.h"
#include "gvins/tools/relative_errors.h"
#include "gvins/tools/trajectory_alignment.h"
#include "gvins/tools/trajectory_association.h"

namespace gvins::tools {

/// Everything `evaluateTrajectories` needs besides the trajectories.
struct EvalOptions {
  AssociationOptions association;
  AlignmentMode alignment = AlignmentMode::kNone;  ///< default: GNSS-fused output lives in the truth frame
  RelativeErrorOptions relative;
  std::vector<OutageInterval> outages;  ///< outage intervals for the drift report (may be empty)
};

/// Results of evaluateTrajectories.
struct EvalResult {
  std::size_t n_truth = 0;    ///< truth poses read
  std::size_t n_est = 0;      ///< estimate poses read
  std::size_t n_matched = 0;  ///< associated pairs
  AlignmentMode alignment = AlignmentMode::kNone;
  Sim3Transform transform;    ///< alignment applied to the estimate for the absolute errors
  ErrorStatistics ate_m;      ///< ATE: translation error after alignment (m)
  ErrorStatistics are_deg;    ///< ARE: rotation error angle after alignment (deg)
  AttitudeAxisErrors attitude;                   ///< per-axis attitude errors after alignment (deg)
  PositionComponentErrors position_unaligned;    ///< horizontal / vertical errors, no alignment (m)
  std::vector<RelativeErrorAtDistance> relative; ///< RTE / RRE per distance
  OutageReport outages;                          ///< drift per outage (no alignment)
};

/// Evaluates `est` against `truth` (both with strictly increasing time). Throws InputError if fewer than
/// 2 poses associate, or if the alignment is degenerate.
EvalResult evaluateTrajectories(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est,
                                const EvalOptions& options = {});

}  // namespace gvins::tools
