#include "gvins/estimator/frontend/keyframe_selector.h"

namespace gvins {

KeyframeSelector::KeyframeSelector(const KeyframeConfig& config) : config_(config) { config_.validate(); }

FrameType KeyframeSelector::decide(TimeNs t, double mean_parallax_px) {
  if (!last_keyframe_ || !last_inserted_) {
    last_keyframe_ = t;
    last_inserted_ = t;
    return FrameType::kKeyframe;
  }
  const double since_inserted = nsToSeconds(t - *last_inserted_);
  if (since_inserted >= config_.min_interval_s && mean_parallax_px > config_.min_parallax_px) {
    last_keyframe_ = t;
    last_inserted_ = t;
    return FrameType::kKeyframe;
  }
  // The public implementation uses 0.95 x the interval so a frame rate jitter does not skip a whole frame.
  if (since_inserted >= 0.95 * config_.max_interval_s) {
    last_inserted_ = t;
    return FrameType::kObservation;
  }
  return FrameType::kNone;
}

void KeyframeSelector::reset() {
  last_keyframe_.reset();
  last_inserted_.reset();
}

}  // namespace gvins
