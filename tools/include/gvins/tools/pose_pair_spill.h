#pragma once
/// Pose pairs (truth, estimate) written to an anonymous temporary file as they come and read back in the same order
/// as often as asked (doc/memory.md, "Mode vins"): what an evaluation over the whole trajectory after the run needs
/// (mode vins's posyaw alignment, then the errors of the aligned poses) without holding the trajectory in memory.
/// The doubles are written and read as their bytes, so what comes back is bit for bit what went in.

#include <cstddef>
#include <cstdio>
#include <functional>

#include "gvins/common/io/tum_trajectory.h"

namespace gvins::tools {

class PosePairSpill {
 public:
  /// Opens the file (std::tmpfile: removed when closed, also on a crash). Throws InputError when there is none.
  PosePairSpill();
  ~PosePairSpill();
  PosePairSpill(const PosePairSpill&) = delete;
  PosePairSpill& operator=(const PosePairSpill&) = delete;

  /// Appends one pair. Throws InputError when the write fails (a full disk).
  void add(const StampedPose& truth, const StampedPose& est);
  std::size_t size() const { return n_; }
  /// Visits every pair in the order added. Throws InputError when a read fails.
  void forEach(const std::function<void(const StampedPose& truth, const StampedPose& est)>& visit) const;

 private:
  std::FILE* file_ = nullptr;
  std::size_t n_ = 0;
};

}  // namespace gvins::tools
