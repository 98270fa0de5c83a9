#include "gvins/tools/reprojection_truth.h"

#include <cmath>

namespace gvins::tools {

std::optional<Measurement> FrameTruthRecorder::next() {
  std::optional<Measurement> m = stream_.next();
  if (m && std::holds_alternative<ImageFrame>(*m)) {
    if (const std::shared_ptr<const sim::render::CameraFrame> f = stream_.lastFrame())
      frames_[f->t] = FrameTruth{f->T_w_c, f->depth};
  }
  return m;
}

const FrameTruthRecorder::FrameTruth* FrameTruthRecorder::at(TimeNs stamp) const {
  constexpr TimeNs kTolerance = 1'000'000;
  auto it = frames_.lower_bound(stamp - kTolerance);
  if (it == frames_.end() || it->first > stamp + kTolerance) return nullptr;
  return &it->second;
}

namespace {
/// The true scene point of the anchor observation: its bearing at the rendered depth of its (nearest) pixel.
std::optional<Eigen::Vector3d> truePoint(const ReprojectionRecord& r, const FrameTruthRecorder::FrameTruth& anchor,
                                         const CameraModel& camera) {
  Eigen::Vector2d uv;
  if (!camera.project(r.anchor_bearing, &uv)) return std::nullopt;
  const long u = std::lround(uv.x()), v = std::lround(uv.y());
  if (u < 0 || v < 0 || u >= camera.width() || v >= camera.height() || anchor.depth.empty()) return std::nullopt;
  const double z = anchor.depth[static_cast<size_t>(v) * static_cast<size_t>(camera.width()) + static_cast<size_t>(u)];
  if (!(z > 0.0)) return std::nullopt;  // sky
  return anchor.T_w_c * Eigen::Vector3d(r.anchor_bearing * (z / r.anchor_bearing.z()));
}
}  // namespace

ReprojectionTruthFigures checkReprojections(const std::vector<OptimizationStats>& stats,
                                            const FrameTruthRecorder& frames, const CameraModel& camera,
                                            double threshold_px) {
  ReprojectionTruthFigures f;
  f.threshold_px = threshold_px;
  for (const OptimizationStats& st : stats) {
    for (const ReprojectionRecord& r : st.reprojections) {
      const FrameTruthRecorder::FrameTruth* anchor = frames.at(r.anchor_stamp);
      const FrameTruthRecorder::FrameTruth* frame = frames.at(r.frame_stamp);
      const std::optional<Eigen::Vector3d> p_w = anchor ? truePoint(r, *anchor, camera) : std::nullopt;
      Eigen::Vector2d predicted, tracked;
      if (!frame || !p_w || !camera.project(frame->T_w_c.inverse() * *p_w, &predicted) ||
          !camera.project(r.frame_bearing, &tracked)) {
        ++f.unknown;
        continue;
      }
      const double e = (predicted - tracked).norm();
      f.error_px.push_back(e);
      ++f.factors;
      f.kept += r.in_second_pass;
      const bool wrong = e > threshold_px;
      f.wrong += wrong;
      f.wrong_kept += wrong && r.in_second_pass;
      f.right_rejected += !wrong && !r.in_second_pass;
    }
  }
  return f;
}

}  // namespace gvins::tools
