#pragma once
/// Which reprojection factors of a camera run were wrong, by the renderer's ground truth (issue: "the observations
/// the front-end measured as wrong near depth edges must be caught by the chi-square step"). A factor is a
/// landmark seen in its anchor keyframe and in a later frame (GinsConfig::record_reprojections). Its true point is
/// the anchor bearing at the rendered depth of the anchor pixel, placed with the true anchor camera pose; the
/// factor is wrong when that point, seen with the true pose of the later frame, lands more than a threshold from
/// the tracked pixel there (a track that slid across a depth edge, a feature on a moving car, a bad match).

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "gvins/common/camera_model.h"
#include "gvins/common/measurement_stream.h"
#include "gvins/estimator/gins_window.h"
#include "gvins/simulator/camera_stream.h"

namespace gvins::tools {

/// Passes a CameraMeasurementStream's measurements on and keeps, per frame, the true camera pose and the depth
/// image (the stream's config must have output_depth on; output_mask too for the moving-object counts).
class FrameTruthRecorder final : public MeasurementStream {
 public:
  explicit FrameTruthRecorder(sim::CameraMeasurementStream& stream) : stream_(stream) {}
  std::optional<Measurement> next() override;

  struct FrameTruth {
    Eigen::Isometry3d T_w_c = Eigen::Isometry3d::Identity();  ///< scene frame, at the exposure
    std::vector<float> depth;                                 ///< camera z (m), 0 = sky
    std::vector<uint16_t> mask;                               ///< moving-object id per pixel (output_mask)
  };
  /// The frame stamped within 1 ms of `stamp`, or nullptr.
  const FrameTruth* at(TimeNs stamp) const;

 private:
  sim::CameraMeasurementStream& stream_;
  std::map<TimeNs, FrameTruth> frames_;
};

struct ReprojectionTruthFigures {
  double threshold_px = 0.0;
  long long factors = 0;          ///< first-pass reprojection factors with a known true point
  long long unknown = 0;          ///< without one (anchor pixel on the sky or outside, frame not recorded)
  long long wrong = 0;            ///< of `factors`, wrong by the truth
  long long wrong_kept = 0;       ///< wrong ones the chi-square test kept for the second (final) pass
  long long right_rejected = 0;   ///< right ones it left out
  long long kept = 0;             ///< of `factors`, in the second pass
  long long on_moving = 0;        ///< of `factors`, anchored on a moving object (renderer's mask)
  long long wrong_on_moving = 0;  ///< of `wrong`, anchored on a moving object
  std::vector<double> error_px;   ///< truth error of every factor with a known true point
  std::vector<double> chi2;       ///< the chi-square statistic of the same factors (ReprojectionRecord::chi2)
  /// Tracking scale bias: for each right factor whose true image motion from the anchor is at least
  /// kMinFlowPx, the tracked pixel's error along that motion as a share of it ((tracked − true)·flow / |flow|²).
  /// A tracker that follows too little of the motion gives negative values, and a monocular estimate built on
  /// it shrinks its scale.
  std::vector<double> along_flow_ratio;
  /// Per factor with a known true point (same order as error_px): anchor pixel, true and tracked pixel in the
  /// later frame, and the true depth of the point in the anchor camera (m), for plots of where the wrong ones are.
  struct Pixels {
    Eigen::Vector2d anchor, predicted, tracked;
    double anchor_depth_m = 0.0;
  };
  std::vector<Pixels> pixels;
  static constexpr double kMinFlowPx = 10.0;
  /// Share of the factors in the final solve that are wrong.
  double wrongShareOfFinal() const { return kept > 0 ? static_cast<double>(wrong_kept) / kept : 0.0; }
  /// Share of the wrong factors that reached the final solve.
  double wrongReachingFinal() const { return wrong > 0 ? static_cast<double>(wrong_kept) / wrong : 0.0; }
};

/// Scores every recorded reprojection factor of `stats` against the recorded frames.
ReprojectionTruthFigures checkReprojections(const std::vector<OptimizationStats>& stats,
                                            const FrameTruthRecorder& frames, const CameraModel& camera,
                                            double threshold_px);

}  // namespace gvins::tools
