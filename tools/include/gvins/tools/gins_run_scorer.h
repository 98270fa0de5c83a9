#pragma once
/// The scores of a simulated run computed as the run goes (doc/memory.md, "Studies of long logs"): fed every INS
/// output and every optimization by runGins (GinsRunObserver), it keeps no record, only running sums and the poses
/// of the last stretch of path that the relative errors still need, so a Monte Carlo worker's memory does not grow
/// with the data. The figures are those of scoreGinsRun on the kept records, bit for bit (the same per-pose and
/// per-pair functions of the metrics library, the same pair definition, DistancePairFinder, the same sums in the
/// same order; tests/tools/gins_run_scorer_test.cpp). Mode vins's ATE and ARE are aligned over the whole trajectory
/// (posyaw): its scored pose pairs go to a temporary file (PosePairSpill, 128 B per pose on disk, none in memory)
/// and are aligned and scored from there at finish(), by the alignment scoreGinsRun uses.

#include <array>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/error_statistics.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/gins_scenario.h"
#include "gvins/tools/pose_pair_spill.h"
#include "gvins/tools/relative_errors.h"
#include "gvins/tools/streamed_evaluation.h"

namespace gvins::tools {

class GinsRunScorer final : public GinsRunObserver {
 public:
  /// Scores against `sim`'s truth (which must outlive the scorer); RMS values after the first `skip_s`; aligned as
  /// scoreGinsRun aligns `mode` (posyaw for vins).
  explicit GinsRunScorer(const sim::Simulator& sim, double skip_s = 0.0, EstimatorMode mode = EstimatorMode::kGins);

  void addPose(const StampedPose& pose) override;
  void addOptimization(const OptimizationStats& stats, const NavState& node) override;

  /// The figures of the run (scoreGinsRun's), with `run` (its records not needed) moved in. Throws InputError
  /// as scoreGinsRun does (an outage inside the output without a pose).
  GinsSeedFigures finish(GinsRunResult run);

  /// From now on, also feeds `table` (which must outlive the scorer) every pose with the truth at it, every relative
  /// pair at kRelativeDistancesM and, at finish(), the outage drift: what evaluateTrajectories needs for the table of
  /// `gvins scenario` (every pose against the truth at it, no alignment), without keeping the poses and without
  /// asking the truth again (a streamed simulation's truth answers only near the newest time asked). Only with
  /// skip_s = 0 (the table covers every pose) and a mode without alignment. Call before the first pose.
  void recordTableInto(StreamedEvaluation* table);

  /// Poses held now for the relative errors (diagnostics and tests: the last max(d) metres of path).
  std::size_t heldPoses() const { return window_.size(); }

 private:
  struct Scored {
    StampedPose truth, est;
  };
  // The outages of the scenario that can lie inside the output (start after the first pose, before the end of the
  // truth), with their duration clipped to the truth, in scenario order; whether the last pose closes one is
  // decided at finish (outagesInside: start before the last pose).
  struct Outage {
    TimeNs start = 0, end = 0;
    OutageDrift drift;  // outageDrift's figures of the poses inside so far
  };
  void score(const Scored& p, bool last);
  /// The relative errors at kRelativeDistancesM[k] of the pairs in settled_ (both poses still in window_).
  void scoreSettledPairs(std::size_t k);
  void addRelative(const Scored& p);

  const sim::Simulator& sim_;
  TimeNs skip_until_ = 0;
  std::optional<sim::render::CameraSimConfig> camera_;  // the true calibration (runs with a camera)
  std::optional<Scored> pending_;  // the newest pose: scored when the next one (or finish) says whether it is last
  bool first_ = true;
  std::vector<Outage> outages_;
  bool finite_ = true;
  double max_position_error_m_ = 0.0;
  MomentAccumulator horizontal_, roll_, pitch_, yaw_, ate_, are_;
  std::unique_ptr<PosePairSpill> aligned_poses_;  // mode vins: the poses ate_ and are_ score once aligned
  // Relative errors: the poses after skip_s from index window_base_ on, their truth path length, one pair finder
  // and the mean's sums per distance.
  std::deque<Scored> window_;
  std::size_t window_base_ = 0, after_skip_ = 0;
  double path_m_ = 0.0;
  std::vector<DistancePairFinder> finders_;
  std::array<MomentAccumulator, kRelativeDistancesM.size()> rte_, rre_;
  std::vector<IndexPair> settled_;
  GinsSeedFigures f_;  // the per-optimization series (NEES, calibration)
  StreamedEvaluation* table_ = nullptr;
};

}  // namespace gvins::tools
