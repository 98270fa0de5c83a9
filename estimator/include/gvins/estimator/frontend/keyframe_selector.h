#pragma once
/// Keyframe selection (IC-GVINS paper §III.C.1): a frame whose INS-rotation-compensated mean parallax to the
/// last keyframe exceeds min_parallax_px becomes a keyframe (no sooner than min_interval_s after the previous
/// insertion); if nothing was inserted for 0.95 x max_interval_s (the public implementation's margin), the
/// frame becomes an observation frame, used once by the back-end and then removed.

#include <cstdint>
#include <optional>

#include "gvins/common/gps_time.h"
#include "gvins/estimator/frontend/frontend_config.h"

namespace gvins {

/// The front-end's decision for one frame.
enum class FrameType : uint8_t {
  kNone = 0,         ///< tracked only
  kKeyframe = 1,     ///< a new keyframe (triangulation reference, reprojection factors)
  kObservation = 2,  ///< an observation frame: one optimization, then removed by the back-end
};

class KeyframeSelector {
 public:
  explicit KeyframeSelector(const KeyframeConfig& config);

  /// Decision for a frame at camera time t with the given mean parallax (px) to the last keyframe. The first
  /// frame after construction or reset() is a keyframe.
  FrameType decide(TimeNs t, double mean_parallax_px);

  /// Forget the last keyframe (tracking lost).
  void reset();

  /// Time of the last keyframe, if any.
  std::optional<TimeNs> lastKeyframeTime() const { return last_keyframe_; }

 private:
  KeyframeConfig config_;
  std::optional<TimeNs> last_keyframe_;  ///< last keyframe (parallax reference)
  std::optional<TimeNs> last_inserted_;  ///< last keyframe or observation frame (interval timer)
};

}  // namespace gvins
