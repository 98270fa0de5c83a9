#pragma once
/// Relative errors over travelled distance, as defined by rpg_trajectory_evaluation (Zhang & Scaramuzza,
/// "A Tutorial on Quantitative Trajectory Evaluation for Visual(-Inertial) Odometry", IROS 2018; code
/// github.com/uzh-rpg/rpg_trajectory_evaluation, compute_relative_error and
/// compute_comparison_indices_length), equivalently evo
/// `evo_rpe tum gt est -r trans_part -d D -u m --all_pairs --pairs_from_reference -t 0.2` (×100/D for %).
/// Unlike rpg, each pair's start index is the start actually searched from: rpg indexes its list of found
/// ends by list position, which pairs every start after a data gap with a shifted end.

#include <cstddef>
#include <deque>
#include <vector>

#include "gvins/common/io/tum_trajectory.h"
#include "gvins/tools/error_statistics.h"

namespace gvins::tools {

/// A (start, end) index pair into the associated trajectories.
struct IndexPair {
  std::size_t i = 0;  ///< start index
  std::size_t j = 0;  ///< end index, j >= i
  bool operator==(const IndexPair&) const = default;
};

/// Cumulative path length (m) along the positions: D_0 = 0, D_k = D_{k−1} + ‖p_k − p_{k−1}‖
/// (rpg get_distance_from_start).
std::vector<double> cumulativeDistances(const std::vector<StampedPose>& poses);

/// findDistancePairs one distance at a time: D_0, D_1, ... are added in order, and each start's pair is settled as
/// soon as it is known (at the first D_k >= D_i + d, or at finish()), in increasing i, so that only the distances
/// of the starts not yet settled are held (those within d of the latest: memory bounded by the path, not the run).
/// findDistancePairs is this over a whole vector; the streaming scorer (gins_run_scorer.h) feeds it as it goes.
class DistancePairFinder {
 public:
  DistancePairFinder(double d, double max_diff) : d_(d), max_diff_(max_diff) {}
  /// Adds D_k (k = the number added before; non-decreasing); appends the pairs it settles to `pairs`.
  void add(double D, std::vector<IndexPair>* pairs);
  /// The end of the distances: settles every start left.
  void finish(std::vector<IndexPair>* pairs);
  /// The oldest index a later pair can refer to (every pair still to come has i, j >= this).
  std::size_t firstNeeded() const { return next_start_; }

 private:
  // Settles start i, whose first index with D_k >= D_i + d is k (has_right) or none (k = the count so far).
  void settle(std::size_t i, std::size_t k, bool has_right, std::vector<IndexPair>* pairs) const;
  double at(std::size_t j) const { return held_[j - base_]; }
  double d_, max_diff_;
  std::deque<double> held_;  // D_base_, D_base_+1, ...
  std::size_t base_ = 0;
  std::size_t next_start_ = 0;
};

/// For every start i, the end j >= i minimizing |D_j − (D_i + d)|, the earliest j on ties, kept only if that
/// minimum is < max_diff (strict). `D` must be non-decreasing. O(N log N): a binary search for the first
/// D_j >= D_i + d, then a binary search over the (monotone) rounded differences of the left neighbours so
/// that floating-point ties and distance plateaus (stationary periods) break exactly as the linear scan does.
std::vector<IndexPair> findDistancePairs(const std::vector<double>& D, double d, double max_diff);

/// The same result by the O(N²) linear scan of rpg (reference for tests).
std::vector<IndexPair> findDistancePairsBruteForce(const std::vector<double>& D, double d, double max_diff);

/// Relative-error options.
struct RelativeErrorOptions {
  std::vector<double> distances_m = {50.0, 100.0, 150.0, 200.0};  ///< sub-trajectory lengths d (m), > 0
  double max_diff_ratio = 0.2;  ///< pair accepted if |D_j − (D_i + d)| < ratio·d (rpg default 0.2)
  std::size_t min_pairs = 2;    ///< fewer pairs give an empty result (rpg: "Too few samples", < 2)
};

/// Relative errors at one distance.
struct RelativeErrorAtDistance {
  double distance_m = 0.0;            ///< nominal d (m)
  /// Pairs evaluated (empty if fewer than min_pairs); rte_percent.n counts them. Empty also when made by
  /// StreamedEvaluation (streamed_evaluation.h), which keeps the statistics only, as are the per-pair vectors.
  std::vector<IndexPair> pairs;
  std::vector<double> trans_m;        ///< ‖t(E)‖ per pair (m), E = (T_gt,i⁻¹ T_gt,j)⁻¹ (T_est,i⁻¹ T_est,j)
  std::vector<double> trans_percent;  ///< RTE: ‖t(E)‖ / d · 100 (nominal d) per pair (%)
  std::vector<double> rot_deg;        ///< RRE: angle(R_E) per pair (deg)
  ErrorStatistics rte_percent;        ///< statistics of trans_percent
  ErrorStatistics rre_deg;            ///< statistics of rot_deg
  ErrorStatistics trans_stats_m;      ///< statistics of trans_m
};

/// evo's default RPE pairs for `-d d -u m` without --all_pairs (filters.filter_pairs_by_path): walking along
/// `poses`, an id is emitted each time the path accumulated since the previous id reaches >= d; pairs are
/// consecutive ids (id_k, id_{k+1}). The first segment [0, id_0] is never evaluated and pairs span >= d.
/// evo measures this path on the (aligned) estimate; pass the estimate's poses.
std::vector<IndexPair> evoConsecutivePairs(const std::vector<StampedPose>& poses, double d);

/// The relative error of one pair (i, j): E = (T_gt,i⁻¹ T_gt,j)⁻¹ (T_est,i⁻¹ T_est,j), the estimate's relative
/// translation multiplied by `scale`; what relativeErrorsOfPairs computes for each of its pairs.
struct RelativePairError {
  double trans_m = 0.0;        ///< ‖t(E)‖ (m)
  double trans_percent = 0.0;  ///< ‖t(E)‖ / d · 100 (%)
  double rot_deg = 0.0;        ///< angle(R_E) (deg)
};
/// The RTE (%) of a relative translation error of `trans_m` metres over the nominal distance `d` (m):
/// trans_m / d · 100; the one expression for relativePairError and StreamedEvaluation (which keeps trans_m only).
inline double relativeTranslationPercent(double trans_m, double d) { return trans_m / d * 100.0; }

RelativePairError relativePairError(const StampedPose& truth_i, const StampedPose& truth_j, const StampedPose& est_i,
                                    const StampedPose& est_j, double scale, double d);

/// Relative errors of the given pairs at nominal distance d (see RelativeErrorAtDistance; no min_pairs rule).
RelativeErrorAtDistance relativeErrorsOfPairs(const std::vector<StampedPose>& truth,
                                              const std::vector<StampedPose>& est, double scale, double d,
                                              std::vector<IndexPair> pairs);

/// evo's default (consecutive, estimate path) RPE, as an IC-GVINS-era evo (< v1.22, no --pairs_from_reference)
/// computes it, for comparison with published tables: pairs from evoConsecutivePairs on the estimate with
/// its positions scaled by `scale`, errors as relativeErrorsOfPairs. One result per distance.
std::vector<RelativeErrorAtDistance> relativeErrorsEvoConsecutive(const std::vector<StampedPose>& truth,
                                                                  const std::vector<StampedPose>& est, double scale,
                                                                  const std::vector<double>& distances_m);

/// Relative errors of associated (paired, same length) poses. Pairs come from the truth path. The
/// estimate's relative translation is multiplied by `scale` (the sim3 alignment scale; 1 otherwise) — no
/// other part of the alignment affects relative errors. One result per options.distances_m entry.
std::vector<RelativeErrorAtDistance> relativeErrors(const std::vector<StampedPose>& truth,
                                                    const std::vector<StampedPose>& est, double scale = 1.0,
                                                    const RelativeErrorOptions& options = {});

}  // namespace gvins::tools
