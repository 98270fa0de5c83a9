#pragma once
/// The perfect-tracking ablation on a rendered camera (gvins/estimator/frontend/track_oracle.h): passes a
/// CameraMeasurementStream's measurements on (its config must have output_depth on) and answers the front-end with
/// the true pixel of every feature. A feature's true point is its birth pixel at the rendered depth of the nearest
/// pixel (none on the sky), placed with the true camera pose; in a later frame it is seen with that frame's true
/// pose and the true camera model, and it is hidden, for good, where the rendered depth is nearer by more than 2 %.
/// The depth of the newest few frames only is kept; the true points (one per feature born) grow with the run.

#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <unordered_map>

#include <Eigen/Geometry>

#include "gvins/common/camera_model.h"
#include "gvins/common/measurement_stream.h"
#include "gvins/estimator/frontend/track_oracle.h"
#include "gvins/simulator/camera_stream.h"

namespace gvins::tools {

class TrackTruthOracle final : public MeasurementStream, public TrackOracle {
 public:
  /// `noise_px`: σ of a Gaussian error added to each true pixel (0: exact), from `seed`.
  TrackTruthOracle(sim::CameraMeasurementStream& stream, double noise_px = 0.0, uint64_t seed = 1);
  std::optional<Measurement> next() override;
  void born(uint64_t id, TimeNs t, const Eigen::Vector2d& pixel) override;
  std::optional<Eigen::Vector2d> truePixel(uint64_t id, TimeNs t) override;

  long long bornKnown() const { return born_known_; }
  long long bornUnknown() const { return born_unknown_; }
  long long occluded() const { return occluded_; }

 private:
  /// The kept frame stamped within 1 ms of `t`, or nullptr.
  const sim::render::CameraFrame* frameAt(TimeNs t) const;

  sim::CameraMeasurementStream& stream_;
  CameraModel camera_;
  double noise_px_;
  std::mt19937_64 rng_;
  std::deque<std::shared_ptr<const sim::render::CameraFrame>> recent_;
  std::unordered_map<uint64_t, Eigen::Vector3d> points_;  ///< true scene point per feature with a known one
  long long born_known_ = 0, born_unknown_ = 0, occluded_ = 0;
};

}  // namespace gvins::tools
