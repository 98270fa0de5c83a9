#pragma once
/// Whether the camera stood still between two times, from the features the front-end tracked: the "still" half of
/// a zero-velocity update when neither GNSS nor an odometer can say it (mode vins). A static IMU alone cannot tell
/// a stop from constant velocity; a static image can.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "gvins/common/gps_time.h"
#include "gvins/estimator/frontend/visual_frontend.h"

namespace gvins {

class ImageStillness {
 public:
  /// Frames older than `keep_s` before the newest one are forgotten.
  explicit ImageStillness(double keep_s = 3.0) : keep_ns_(secondsToNs(keep_s)) {}

  /// The tracked features of one frame (time on the IMU clock). Frames must come in time order.
  void addFrame(TimeNs t, const std::vector<FeatureObservation>& observations);
  /// The `quantile` (0..1) of the pixel displacements of the features seen both in the last frame at or before
  /// `t0` and in the last frame at or before `t1`; nullopt when either frame is missing, they are the same frame,
  /// the second is not within `max_lag_s` of `t1` (frames stopped) or fewer than `min_features` features are
  /// common to both.
  std::optional<double> displacementQuantilePx(TimeNs t0, TimeNs t1, double quantile, double max_lag_s,
                                               std::size_t min_features) const;
  void clear() { frames_.clear(); }

 private:
  struct Frame {
    TimeNs t = 0;
    std::unordered_map<uint64_t, Eigen::Vector2d> pixels;
  };
  const Frame* lastAtOrBefore(TimeNs t) const;

  TimeNs keep_ns_;
  std::deque<Frame> frames_;
};

}  // namespace gvins
