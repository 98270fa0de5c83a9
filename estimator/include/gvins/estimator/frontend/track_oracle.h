#pragma once
/// A source of the true image position of every feature the front-end tracks: the "perfect tracking" ablation.
/// With one set (VisualFrontend::setTrackOracle), the front-end keeps its own detection, track lifetimes and
/// keyframe decisions, but every tracked pixel is replaced by the true one, so what is left of an estimate's error
/// is the back-end's (and the camera model's). A simulator with a depth image implements it (tools/track_truth_oracle.h).

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "gvins/common/gps_time.h"

namespace gvins {

class TrackOracle {
 public:
  virtual ~TrackOracle() = default;
  /// A feature was detected at `pixel` (distorted image, px) in the frame stamped `t` (camera time).
  virtual void born(uint64_t id, TimeNs t, const Eigen::Vector2d& pixel) = 0;
  /// Where feature `id` truly is in the frame stamped `t`, or none when it is not visible there (occluded, outside
  /// the image) or its true point is unknown (born on the sky): the track ends.
  virtual std::optional<Eigen::Vector2d> truePixel(uint64_t id, TimeNs t) = 0;
};

}  // namespace gvins
