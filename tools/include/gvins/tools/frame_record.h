#pragma once
/// What the front-end made of one camera frame (modes vins and gvins): one row of a report's frames.csv.

#include "gvins/common/gps_time.h"
#include "gvins/estimator/frontend/keyframe_selector.h"

namespace gvins::tools {

struct FrameRecord {
  TimeNs t = 0;                        ///< camera stamp (ns)
  FrameType type = FrameType::kNone;   ///< tracked only, keyframe or observation frame
  int features = 0;                    ///< features tracked or detected in the frame
  int landmarks = 0;                   ///< of which with a landmark (the paper's Fig. 11 at keyframes)
  /// At a keyframe: features triangulated into new landmarks, and features the triangulation test rejected (their
  /// reprojection error or depth): why a window runs out of landmarks while features are tracked.
  int new_landmarks = 0;
  int rejected_triangulation = 0;
};

}  // namespace gvins::tools
