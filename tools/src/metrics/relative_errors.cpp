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

void DistancePairFinder::add(double D, std::vector<IndexPair>* pairs) {
  held_.push_back(D);
  const std::size_t k = base_ + held_.size() - 1;
  // The first k with D_k >= D_i + d (lower_bound's index) settles start i. Targets do not decrease with i, so
  // the starts settle in order and the first one still short of its target stops the others.
  while (next_start_ <= k && D >= at(next_start_) + d_) {
    settle(next_start_, k, true, pairs);
    ++next_start_;
  }
  while (base_ < next_start_) {
    held_.pop_front();
    ++base_;
  }
}

void DistancePairFinder::finish(std::vector<IndexPair>* pairs) {
  const std::size_t n = base_ + held_.size();
  for (; next_start_ < n; ++next_start_) settle(next_start_, n, false, pairs);
  held_.clear();
  base_ = n;
}

void DistancePairFinder::settle(std::size_t i, std::size_t k, bool has_right, std::vector<IndexPair>* pairs) const {
  const double target = at(i) + d_;
  // err(j) = fl(|D_j − target|). Rounded subtraction is monotone in D_j, so err is non-increasing for
  // D_j < target and non-decreasing for D_j >= target: the minimum is at k−1 or at k, where k is the
  // first index with D_j >= target.
  bool found = false;
  std::size_t best = 0;
  double best_err = max_diff_;
  if (k > i) {
    // Left side [i, k): err non-increasing; its minimum err(k−1) is first reached at the earliest j with
    // err(j) <= err(k−1) — found by binary search, which covers plateaus and rounding ties.
    const double left_err = std::fabs(at(k - 1) - target);
    std::size_t lo = i;
    std::size_t hi = k - 1;
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (std::fabs(at(mid) - target) <= left_err) {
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
  if (has_right) {
    const double right_err = std::fabs(at(k) - target);
    if (right_err < best_err) {
      best = k;
      found = true;
    }
  }
  if (found) pairs->push_back({i, best});
}

std::vector<IndexPair> findDistancePairs(const std::vector<double>& D, double d, double max_diff) {
  std::vector<IndexPair> pairs;
  DistancePairFinder finder(d, max_diff);
  for (double x : D) finder.add(x, &pairs);
  finder.finish(&pairs);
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

RelativePairError relativePairError(const StampedPose& truth_i, const StampedPose& truth_j, const StampedPose& est_i,
                                    const StampedPose& est_j, double scale, double d) {
  const Eigen::Isometry3d dT_gt = toIsometry(truth_i).inverse() * toIsometry(truth_j);
  Eigen::Isometry3d dT_est = toIsometry(est_i).inverse() * toIsometry(est_j);
  dT_est.translation() *= scale;
  const Eigen::Isometry3d E = dT_gt.inverse() * dT_est;
  RelativePairError e;
  e.trans_m = E.translation().norm();
  e.trans_percent = relativeTranslationPercent(e.trans_m, d);
  const Eigen::Quaterniond qE(E.linear());
  const double angle = 2.0 * std::atan2(qE.vec().norm(), std::fabs(qE.w()));
  e.rot_deg = angle * kRadToDeg;
  return e;
}

RelativeErrorAtDistance relativeErrorsOfPairs(const std::vector<StampedPose>& truth,
                                              const std::vector<StampedPose>& est, double scale, double d,
                                              std::vector<IndexPair> pairs) {
  GVINS_ASSERT(truth.size() == est.size(), "relative errors need associated (paired) trajectories");
  RelativeErrorAtDistance r;
  r.distance_m = d;
  for (const IndexPair& pr : pairs) {
    GVINS_ASSERT(pr.i <= pr.j && pr.j < truth.size(), "pair index out of range");
    const RelativePairError e = relativePairError(truth[pr.i], truth[pr.j], est[pr.i], est[pr.j], scale, d);
    r.trans_m.push_back(e.trans_m);
    r.trans_percent.push_back(e.trans_percent);
    r.rot_deg.push_back(e.rot_deg);
  }
  r.pairs = std::move(pairs);
  r.rte_percent = computeStatistics(r.trans_percent);
  r.rre_deg = computeStatistics(r.rot_deg);
  r.trans_stats_m = computeStatistics(r.trans_m);
  return r;
}

std::vector<IndexPair> evoConsecutivePairs(const std::vector<StampedPose>& poses, double d) {
  std::vector<std::size_t> ids;
  double path = 0.0;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    path += (poses[k].p - poses[k - 1].p).norm();
    if (path >= d) {
      ids.push_back(k);
      path = 0.0;
    }
  }
  std::vector<IndexPair> pairs;
  for (std::size_t k = 1; k < ids.size(); ++k) pairs.push_back({ids[k - 1], ids[k]});
  return pairs;
}

std::vector<RelativeErrorAtDistance> relativeErrorsEvoConsecutive(const std::vector<StampedPose>& truth,
                                                                  const std::vector<StampedPose>& est, double scale,
                                                                  const std::vector<double>& distances_m) {
  std::vector<StampedPose> scaled = est;
  for (StampedPose& p : scaled) p.p *= scale;
  std::vector<RelativeErrorAtDistance> results;
  for (double d : distances_m) {
    if (!(d > 0.0) || !std::isfinite(d)) throw InputError("--distances: distances must be positive");
    results.push_back(relativeErrorsOfPairs(truth, est, scale, d, evoConsecutivePairs(scaled, d)));
  }
  return results;
}

std::vector<RelativeErrorAtDistance> relativeErrors(const std::vector<StampedPose>& truth,
                                                    const std::vector<StampedPose>& est, double scale,
                                                    const RelativeErrorOptions& options) {
  GVINS_ASSERT(truth.size() == est.size(), "relative errors need associated (paired) trajectories");
  if (!(options.max_diff_ratio > 0.0)) throw InputError("max_diff_ratio: must be positive");
  const std::vector<double> D = cumulativeDistances(truth);
  std::vector<RelativeErrorAtDistance> results;
  for (double d : options.distances_m) {
    if (!(d > 0.0) || !std::isfinite(d)) throw InputError("--distances: distances must be positive");
    std::vector<IndexPair> pairs = findDistancePairs(D, d, options.max_diff_ratio * d);
    if (pairs.size() < options.min_pairs) pairs.clear();
    results.push_back(relativeErrorsOfPairs(truth, est, scale, d, std::move(pairs)));
  }
  return results;
}

}  // namespace gvins::tools
