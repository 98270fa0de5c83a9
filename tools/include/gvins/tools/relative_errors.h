#pragma once
/// Relative errors over travelled distance, as defined by rpg_trajectory_evaluation (Zhang & Scaramuzza,
/// "A Tutorial on Quantitative Trajectory Evaluation for Visual(-Inertial) Odometry", IROS 2018; code
/// github.com/uzh-rpg/rpg_trajectory_evaluation, compute_relative_error and
/// compute_comparison_indices_length), equivalently evo
/// `evo_rpe tum gt est -r trans_part -d D -u m --all_pairs --pairs_from_reference -t 0.2` (×100/D for %).
/// Unlike rpg, each pair's start index is the start actually searched from: rpg indexes its list of found
/// ends by list position, which pairs every start after a data gap with a shifted end.

#include <cstddef>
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
  double distance_m = 0.0;              ///< nominal d (m)
  std::vector<IndexPair> pairs;         ///< pairs evaluated (empty if fewer than min_pairs)
  std::vector<double> trans_m;          ///< ‖t(E)‖ per pair (m), E = (T_gt,i⁻¹ T_gt,j)⁻¹ (T_est,i⁻¹ T_est,j)
  std::vector<double> trans_percent;    ///< RTE: ‖t(E)‖ / d · 100 (nominal d) per pair (%)
  std::vector<double> rot_deg;          ///< RRE: angle(R_E) per pair (deg)
  ErrorStatistics rte_percent;          ///< statistics of trans_percent
  ErrorStatistics rre_deg;              ///< statistics of rot_deg
  ErrorStatistics trans_stats_m;        ///< statistics of trans_m
};

/// Relative errors of associated (paired, same length) poses. Pairs come from the truth path. The
/// estimate's relative translation is multiplied by `scale` (the sim3 alignment scale; 1 otherwise) — no
/// other part of the alignment affects relative errors. One result per options.distances_m entry.
std::vector<RelativeErrorAtDistance> relativeErrors(const std::vector<StampedPose>& truth,
                                                    const std::vector<StampedPose>& est, double scale = 1.0,
                                                    const RelativeErrorOptions& options = {});

}  // namespace gvins::tools
