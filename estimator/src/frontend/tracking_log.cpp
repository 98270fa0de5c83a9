#include "gvins/estimator/frontend/tracking_log.h"

#include <cmath>
#include <cstdio>

#include "gvins/common/error.h"

namespace gvins {

TrackingLogWriter::TrackingLogWriter(const std::string& path) : path_(path), out_(path) {
  if (!out_) throw InputError(path, 0, "", "cannot open for writing");
  out_ << "# sow_s type parallax_px features landmarks new lost rej_backward rej_ransac rej_triangulation ms\n";
}

void TrackingLogWriter::write(const FrameResult& r) {
  if (r.type == FrameType::kNone) return;
  char line[256];
  std::snprintf(line, sizeof(line), "%.9f %c %.3f %zu %d %d %d %d %d %d %.3f\n", toWeekSow(r.t).sow,
                r.type == FrameType::kKeyframe ? 'K' : 'O', std::isfinite(r.parallax_px) ? r.parallax_px : -1.0,
                r.observations.size(), r.landmarks, r.new_features, r.lost, r.rejected_backward, r.rejected_ransac,
                r.rejected_triangulation, r.timing.total_ms);
  out_ << line;
  if (!out_) throw InputError(path_, 0, "", "write failed");
}

}  // namespace gvins
