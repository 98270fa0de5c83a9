#pragma once
/// evaluateTrajectories (trajectory_metrics.h) of an estimate whose poses arrive one at a time, each with the truth
/// at its own time, without keeping the poses (doc/memory.md, "`gvins scenario`"): what `gvins scenario` prints for
/// a run scored as it goes (GinsRunScorer::recordTableInto, gins_run_scorer.h). The table has the median and the
/// standard deviation of every error over every pose and pair, which need every error: they are kept, as doubles,
/// and nothing else (7 per pose, 2 per relative pair and distance: 120 B per pose with the four distances, against
/// the 128 B of the two poses and the whole-trajectory copies evaluateTrajectories makes at the end).
///
/// The result is evaluateTrajectories(truth, est, options) to the last bit (tests/tools/streamed_evaluation_test.cpp)
/// for what it covers: association by the same stamps (each pose with the truth at its time: every pose matches),
/// no alignment, the default relative options (the pairs come from the caller, found as relativeErrors finds them),
/// the outages given at the end. The EvalResult holds the statistics only: its per-pose and per-pair vectors
/// (AttitudeAxisErrors::roll_deg..., PositionComponentErrors::horizontal_m..., RelativeErrorAtDistance::pairs,
/// trans_m...) stay empty; RelativeErrorAtDistance::rte_percent.n counts the pairs.

#include <cstddef>
#include <deque>
#include <vector>

#include "gvins/common/io/tum_trajectory.h"
#include "gvins/tools/absolute_errors.h"
#include "gvins/tools/relative_errors.h"
#include "gvins/tools/trajectory_metrics.h"

namespace gvins::tools {

class StreamedEvaluation {
 public:
  /// Relative errors at `distances_m` (RelativeErrorOptions's defaults unless given), pairs added by index into it.
  explicit StreamedEvaluation(std::vector<double> distances_m = RelativeErrorOptions{}.distances_m);

  /// The next pose of the estimate (strictly increasing times) and the truth at its time.
  void addPose(const StampedPose& truth, const StampedPose& est);
  /// The next pair at distances_m[k] (pairs in the order relativeErrors finds them: increasing start index), its
  /// error by relativePairError with scale 1.
  void addPair(std::size_t k, const RelativePairError& e);
  /// The drift in the outages (outageDrift over the outages inside the output).
  void setOutages(OutageReport outages) { outages_ = std::move(outages); }

  /// The evaluation; consumes the kept errors (sorted in place for the medians). Throws InputError as
  /// evaluateTrajectories does with fewer than 2 poses.
  EvalResult finish();

  /// The distances of the relative errors (m), in the order of addPair's index.
  std::vector<double> distances() const;

  /// Errors kept now (diagnostics and tests: 7 per pose, 2 per pair).
  std::size_t heldValues() const;

 private:
  std::size_t poses_ = 0;
  std::deque<double> ate_, are_, roll_, pitch_, yaw_, horizontal_, vertical_;
  struct Relative {
    double distance_m = 0.0;
    std::deque<double> trans_m, rot_deg;
  };
  std::vector<Relative> relative_;
  OutageReport outages_;
};

}  // namespace gvins::tools
