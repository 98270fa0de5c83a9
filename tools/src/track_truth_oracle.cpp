#include "gvins/tools/track_truth_oracle.h"

#include <algorithm>
#include <cmath>

namespace gvins::tools {

namespace {
constexpr size_t kRecentFrames = 4;
constexpr TimeNs kStampTolerance = 1'000'000;
constexpr double kMinDepthM = 0.1;  ///< a point nearer than this (or behind) is not seen

/// Rendered depth at the pixel nearest to `uv`; none on the sky or outside. Its accuracy does not matter: any depth
/// on the birth ray gives a static point, and the oracle only has to be consistent with one (a point that lands
/// behind a surface is occluded there and ends its track).
std::optional<double> depthAt(const sim::render::CameraFrame& f, const CameraModel& camera, const Eigen::Vector2d& uv) {
  const long u = std::lround(uv.x()), v = std::lround(uv.y());
  if (f.depth.empty() || u < 0 || v < 0 || u >= camera.width() || v >= camera.height()) return std::nullopt;
  const double z = f.depth[static_cast<size_t>(v) * static_cast<size_t>(camera.width()) + static_cast<size_t>(u)];
  if (!(z > 0.0)) return std::nullopt;
  return z;
}
}  // namespace

TrackTruthOracle::TrackTruthOracle(sim::CameraMeasurementStream& stream, double noise_px, uint64_t seed)
    : stream_(stream), camera_(stream.camera().camera()), noise_px_(noise_px), rng_(seed) {}

std::optional<Measurement> TrackTruthOracle::next() {
  std::optional<Measurement> m = stream_.next();
  if (m && std::holds_alternative<ImageFrame>(*m)) {
    if (std::shared_ptr<const sim::render::CameraFrame> f = stream_.lastFrame()) {
      recent_.push_back(std::move(f));
      while (recent_.size() > kRecentFrames) recent_.pop_front();
    }
  }
  return m;
}

const sim::render::CameraFrame* TrackTruthOracle::frameAt(TimeNs t) const {
  for (const auto& f : recent_)
    if (std::llabs(f->t - t) <= kStampTolerance) return f.get();
  return nullptr;
}

void TrackTruthOracle::born(uint64_t id, TimeNs t, const Eigen::Vector2d& pixel) {
  const sim::render::CameraFrame* f = frameAt(t);
  const std::optional<double> z = f ? depthAt(*f, camera_, pixel) : std::nullopt;
  if (!z) {
    ++born_unknown_;
    return;
  }
  const Eigen::Vector3d bearing = camera_.unproject(pixel);
  points_[id] = f->T_w_c * Eigen::Vector3d(bearing * (*z / bearing.z()));
  ++born_known_;
}

std::optional<Eigen::Vector2d> TrackTruthOracle::truePixel(uint64_t id, TimeNs t) {
  const auto it = points_.find(id);
  const sim::render::CameraFrame* f = frameAt(t);
  if (it == points_.end() || f == nullptr) return std::nullopt;
  const Eigen::Vector3d p_c = f->T_w_c.inverse() * it->second;
  Eigen::Vector2d uv;
  if (p_c.z() <= kMinDepthM || !camera_.project(p_c, &uv) || !camera_.inImage(uv)) return std::nullopt;
  if (const std::optional<double> seen = depthAt(*f, camera_, uv); seen && *seen < 0.98 * p_c.z()) {
    ++occluded_;
    points_.erase(it);
    return std::nullopt;
  }
  if (noise_px_ > 0.0) {
    std::normal_distribution<double> n(0.0, noise_px_);
    uv += Eigen::Vector2d(n(rng_), n(rng_));
  }
  return uv;
}

}  // namespace gvins::tools
