#pragma once
/// Association of two trajectories by timestamp (no interpolation).

#include <cstddef>
#include <vector>

#include "gvins/common/gps_time.h"
#include "gvins/common/io/tum_trajectory.h"

namespace gvins::tools {

/// How poses of the truth and the estimate are paired.
enum class AssociationMode {
  /// evo (core/sync.py, associate_trajectories): for EVERY stamp of the trajectory with fewer poses (the
  /// estimate when both have the same count), the nearest stamp of the other one (first index on ties),
  /// accepted if |dt| <= max_dt. Not one-to-one: two stamps may map to the same pose.
  kNearest,
  /// rpg_trajectory_evaluation (associate_timestamps.py, TUM associate.py): all (est, truth) pairs with
  /// |dt| < max_dt (strict), taken greedily by increasing |dt|, one-to-one; result sorted by estimate time.
  kGreedyUnique,
};

/// Association options.
struct AssociationOptions {
  AssociationMode mode = AssociationMode::kNearest;
  TimeNs max_dt = 10'000'000;  ///< tolerance (ns); 0.01 s is evo's --t_max_diff default (rpg uses 0.02 s)
};

/// Matched index pairs, in increasing time of the trajectory the pairs were built from.
struct Association {
  std::vector<std::size_t> truth_index;  ///< index into the truth trajectory
  std::vector<std::size_t> est_index;    ///< index into the estimate, same length as truth_index
  std::size_t size() const { return truth_index.size(); }
};

/// Associates two trajectories with strictly increasing timestamps. O((N + M) log(N + M)).
Association associate(const std::vector<StampedPose>& truth, const std::vector<StampedPose>& est,
                      const AssociationOptions& options = {});

/// The poses of `poses` at `indices`, in that order.
std::vector<StampedPose> selectPoses(const std::vector<StampedPose>& poses, const std::vector<std::size_t>& indices);

}  // namespace gvins::tools
