#include "gvins/tools/trajectory_association.h"

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <tuple>

#include "gvins/common/error.h"

namespace gvins::tools {

namespace {

TimeNs absDiff(TimeNs a, TimeNs b) { return a > b ? a - b : b - a; }

// evo core/sync.py matching_time_indices: for every short stamp, argmin |t_long − t_short| (first index on
// ties), accepted if <= max_dt. Stamps are sorted, so a binary search finds the two candidates.
void nearest(const std::vector<StampedPose>& shorter, const std::vector<StampedPose>& longer, TimeNs max_dt,
             std::vector<std::size_t>& short_idx, std::vector<std::size_t>& long_idx) {
  if (longer.empty()) return;
  for (std::size_t s = 0; s < shorter.size(); ++s) {
    const TimeNs t = shorter[s].t;
    const auto it = std::lower_bound(longer.begin(), longer.end(), t,
                                     [](const StampedPose& p, TimeNs value) { return p.t < value; });
    std::size_t k = static_cast<std::size_t>(it - longer.begin());
    std::size_t best = k;
    if (k == longer.size()) {
      best = k - 1;
    } else if (k > 0 && absDiff(longer[k - 1].t, t) <= absDiff(longer[k].t, t)) {
      best = k - 1;  // tie: the first index wins
    }
    if (absDiff(longer[best].t, t) <= max_dt) {
      short_idx.push_back(s);
      long_idx.push_back(best);
    }
  }
}

}  // namespace

Association associate(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est,
                      const AssociationOptions& options) {
  GVINS_ASSERT(options.max_dt >= 0, "association tolerance must be non-negative");
  Association a;
  if (options.mode == AssociationMode::kNearest) {
    // evo: the estimate (second trajectory) is the long one only if it has strictly more poses.
    if (est.size() > truth.size()) {
      nearest(truth, est, options.max_dt, a.truth_index, a.est_index);
    } else {
      nearest(est, truth, options.max_dt, a.est_index, a.truth_index);
    }
    return a;
  }
  // Greedy one-to-one (TUM associate.py as used by rpg): candidates with |dt| < max_dt, best first.
  // Each estimate stamp only needs the truth stamps within the window, found by binary search.
  std::vector<std::tuple<TimeNs, std::size_t, std::size_t>> candidates;  // (|dt|, est, truth)
  for (std::size_t e = 0; e < est.size(); ++e) {
    const TimeNs t = est[e].t;
    auto it = std::upper_bound(truth.begin(), truth.end(), t - options.max_dt,
                               [](TimeNs value, const StampedPose& p) { return value < p.t; });
    for (; it != truth.end() && it->t < t + options.max_dt; ++it) {
      candidates.emplace_back(absDiff(it->t, t), e, static_cast<std::size_t>(it - truth.begin()));
    }
  }
  // associate.py sorts (diff, a, b) tuples, so equal |dt| are ordered by est then truth stamp.
  std::sort(candidates.begin(), candidates.end());
  std::vector<bool> est_used(est.size(), false);
  std::vector<bool> truth_used(truth.size(), false);
  std::vector<std::pair<std::size_t, std::size_t>> matches;
  for (const auto& [dt, e, g] : candidates) {
    if (est_used[e] || truth_used[g]) continue;
    est_used[e] = true;
    truth_used[g] = true;
    matches.emplace_back(e, g);
  }
  std::sort(matches.begin(), matches.end());
  for (const auto& [e, g] : matches) {
    a.est_index.push_back(e);
    a.truth_index.push_back(g);
  }
  return a;
}

std::vector<StampedPose> selectPoses(const std::vector<StampedPose>& poses, const std::vector<std::size_t>& indices) {
  std::vector<StampedPose> out;
  out.reserve(indices.size());
  for (std::size_t i : indices) {
    GVINS_ASSERT(i < poses.size(), "pose index out of range");
    out.push_back(poses[i]);
  }
  return out;
}

}  // namespace gvins::tools
