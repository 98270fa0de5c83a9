#include "gvins/tools/relative_errors.h"

#include <algorithm>
#include <cmath>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"

namespace gvins::tools {

std::vector<double> cumulativeDistances(const std::vector<StampedPose>& poses) {
  std::vector<double> D(poses.size(), 0.0);
  for (std::size_t k = 1; k < poses.size(); ++k) D[k] = D[k - 1] + (poses[k].p - poses[k - 1].p).norm();
  return D;
}

std::vector<IndexPair> findDistancePairsBruteForce(const std::vector<double>& D, double d, double max_diff) {
  std::vector<IndexPair> pairs;
  for (std::size_t i = 0; i < D.size(); ++i) {
    const double target = D[i] + d;
    double best_err = max_diff;
    bool found = false;
    std::size_t best = 0;
    for (std::size_t j = i; j < D.size(); ++j) {
      const double err = std::fabs(D[j] - target);
      if (err < best_err) {
        best_err = err;
        best = j;
        found = true;
      }
    }
    if (found) pairs.push_back({i, best});
  }
  return pairs;
}

std::vector<IndexPair> findDistancePairs(const std::vector<double>& D, double d, double max_diff) {
  std::vector<IndexPair> pairs;
  const std::size_t n = D.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double target = D[i] + d;
    // err(j) = fl(|D_j − target|). Rounded subtraction is monotone in D_j, so err is non-increasing for
    // D_j < target and non-decreasing for D_j >= target: the minimum is at k−1 or at k, where k is the
    // first index with D_j >= target.
    const std::size_t k =
        static_cast<std::size_t>(std::lower_bound(D.begin() + static_cast<std::ptrdiff_t>(i), D.end(), target) -
                                 D.begin());
    bool found = false;
    std::size_t best = 0;
    double best_err = max_diff;
    if (k > i) {
      // Left side [i, k): err non-increasing; its minimum err(k−1) is first reached at the earliest j with
      // err(j) <= err(k−1) — found by binary search, which covers plateaus and rounding ties.
      const double left_err = std::fabs(D[k - 1] - target);
      std::size_t lo = i;
      std::size_t hi = k - 1;
      while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (std::fabs(D[mid] - target) <= left_err) {
          hi = mid;
        } else {
          lo = mid + 1;
        }
      }
      if (left_err < best_err) {
        best_err = left_err;
        best = lo;
        found = true;
      }
    }
    // Right side [k, n): err non-decreasing, minimum first at k. It wins only if strictly smaller (the
    // left candidate has the smaller index).
    if (k < n) {
      const double right_err = std::fabs(D[k] - target);
      if (right_err < best_err) {
        best_err = right_err;
        best = k;
        found = true;
      }
    }
    if (found) pairs.push_back({i, best});
  }
  return pairs;
}

namespace {

Eigen::Isometry3d toIsometry(const StampedPose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = p.q.toRotationMatrix();
  T.translation() = p.p;
  return T;
}

}  // namespace

std::vector<RelativeErrorAtDistance> relativeErrors(const std::vector<StampedPose>& truth,
                                                    const std::vector<StampedPose>& est, double scale,
                                                    const RelativeErrorOptions& options) {
  GVINS_ASSERT(truth.size() == est.size(), "relative errors need associated (paired) trajectories");
  if (!(options.max_diff_ratio > 0.0)) throw InputError("max_diff_ratio: must be positive");
  const std::vector<double> D = cumulativeDistances(truth);
  std::vector<RelativeErrorAtDistance> results;
  for (double d : options.distances_m) {
    if (!(d > 0.0) || !std::isfinite(d)) throw InputError("--distances: distances must be positive");
    RelativeErrorAtDistance r;
    r.distance_m = d;
    std::vector<IndexPair> pairs = findDistancePairs(D, d, options.max_diff_ratio * d);
    if (pairs.size() < options.min_pairs) pairs.clear();
    for (const IndexPair& pr : pairs) {
      const Eigen::Isometry3d dT_gt = toIsometry(truth[pr.i]).inverse() * toIsometry(truth[pr.j]);
      Eigen::Isometry3d dT_est = toIsometry(est[pr.i]).inverse() * toIsometry(est[pr.j]);
      dT_est.translation() *= scale;
      const Eigen::Isometry3d E = dT_gt.inverse() * dT_est;
      const double t_err = E.translation().norm();
      const Eigen::Quaterniond qE(E.linear());
      const double angle = 2.0 * std::atan2(qE.vec().norm(), std::fabs(qE.w()));
      r.trans_m.push_back(t_err);
      r.trans_percent.push_back(t_err / d * 100.0);
      r.rot_deg.push_back(angle * kRadToDeg);
    }
    r.pairs = std::move(pairs);
    r.rte_percent = computeStatistics(r.trans_percent);
    r.rre_deg = computeStatistics(r.rot_deg);
    r.trans_stats_m = computeStatistics(r.trans_m);
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace gvins::tools
