#pragma once
/// Writer of `tracking.txt` (DESIGN §4): one line per keyframe (and observation frame) with time, parallax,
/// features, new/lost counts and the front-end time.

#include <fstream>
#include <string>

#include "gvins/estimator/frontend/visual_frontend.h"

namespace gvins {

class TrackingLogWriter {
 public:
  /// Opens (truncates) `path` and writes the header; throws InputError when it cannot be opened.
  explicit TrackingLogWriter(const std::string& path);

  /// Appends a line when `result` is a keyframe or an observation frame; other frames are ignored.
  /// Columns: SOW (s), type (K keyframe, O observation), parallax (px), features, landmarks, new, lost,
  /// rejected by backward check, by RANSAC, by triangulation, front-end time (ms).
  void write(const FrameResult& result);

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace gvins
