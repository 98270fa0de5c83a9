#include "gvins/tools/reprojection_truth.h"

#include <algorithm>
#include <cmath>

namespace gvins::tools {

std::optional<Measurement> FrameTruthRecorder::next() {
  std::optional<Measurement> m = stream_.next();
  if (m && std::holds_alternative<ImageFrame>(*m)) {
    if (const std::shared_ptr<const sim::render::CameraFrame> f = stream_.lastFrame())
      frames_[f->t] = FrameTruth{f->T_w_c, f->depth, f->mask};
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
/// The true scene point of the anchor observation: its bearing at the rendered depth of its pixel, interpolated
/// bilinearly (on the road the depth changes by percents per pixel). None on the sky, outside the image, or on a
/// depth edge (the four neighbours differ by more than 5 %: the pixel's own depth is ambiguous there).
std::optional<Eigen::Vector3d> truePoint(const ReprojectionRecord& r, const FrameTruthRecorder::FrameTruth& anchor,
                                         const CameraModel& camera) {
  Eigen::Vector2d uv;
  if (!camera.project(r.anchor_bearing, &uv) || anchor.depth.empty()) return std::nullopt;
  const long u0 = static_cast<long>(std::floor(uv.x())), v0 = static_cast<long>(std::floor(uv.y()));
  if (u0 < 0 || v0 < 0 || u0 + 1 >= camera.width() || v0 + 1 >= camera.height()) return std::nullopt;
  const auto depth = [&](long u, long v) {
    return static_cast<double>(anchor.depth[static_cast<size_t>(v) * static_cast<size_t>(camera.width()) +
                                            static_cast<size_t>(u)]);
  };
  const double d00 = depth(u0, v0), d10 = depth(u0 + 1, v0), d01 = depth(u0, v0 + 1), d11 = depth(u0 + 1, v0 + 1);
  const double lo = std::min({d00, d10, d01, d11}), hi = std::max({d00, d10, d01, d11});
  if (!(lo > 0.0) || hi > 1.05 * lo) return std::nullopt;  // sky, or a depth edge
  const double a = uv.x() - static_cast<double>(u0), b = uv.y() - static_cast<double>(v0);
  const double z = (1 - a) * (1 - b) * d00 + a * (1 - b) * d10 + (1 - a) * b * d01 + a * b * d11;
  return anchor.T_w_c * Eigen::Vector3d(r.anchor_bearing * (z / r.anchor_bearing.z()));
}
/// The anchor pixel lies on a moving object (nearest pixel of the renderer's instance mask).
bool onMovingObject(const ReprojectionRecord& r, const FrameTruthRecorder::FrameTruth& anchor,
                    const CameraModel& camera) {
  Eigen::Vector2d uv;
  if (anchor.mask.empty() || !camera.project(r.anchor_bearing, &uv)) return false;
  const long u = std::lround(uv.x()), v = std::lround(uv.y());
  if (u < 0 || v < 0 || u >= camera.width() || v >= camera.height()) return false;
  return anchor.mask[static_cast<size_t>(v) * static_cast<size_t>(camera.width()) + static_cast<size_t>(u)] != 0;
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
      f.chi2.push_back(r.chi2);
      ++f.factors;
      f.kept += r.in_second_pass;
      const bool wrong = e > threshold_px;
      if (onMovingObject(r, *anchor, camera)) {
        ++f.on_moving;
        f.wrong_on_moving += wrong;
      }
      f.wrong += wrong;
      f.wrong_kept += wrong && r.in_second_pass;
      f.right_rejected += !wrong && !r.in_second_pass;
      Eigen::Vector2d anchor_px = Eigen::Vector2d::Constant(-1.0);
      const bool anchor_in_image = camera.project(r.anchor_bearing, &anchor_px);
      f.pixels.push_back({anchor_px, predicted, tracked, (anchor->T_w_c.inverse() * *p_w).z()});
      if (!wrong && anchor_in_image) {
        const Eigen::Vector2d flow = predicted - anchor_px;
        if (flow.norm() >= ReprojectionTruthFigures::kMinFlowPx)
          f.along_flow_ratio.push_back((tracked - predicted).dot(flow) / flow.squaredNorm());
      }
    }
  }
  return f;
}

}  // namespace gvins::tools
