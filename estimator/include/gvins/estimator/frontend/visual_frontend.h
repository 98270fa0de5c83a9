#pragma once
/// The INS-aided visual front-end (IC-GVINS paper §III.C): grid Shi-Tomasi detection, LK tracking whose
/// initial flow comes from the INS pose prior (landmark projection, or rotation for features without depth),
/// backward check, fundamental-matrix RANSAC, INS-rotation-compensated keyframe selection and triangulation
/// with INS poses. Fed with images and a PoseSource; produces per-frame observations and keyframe decisions.
/// It knows nothing of the back-end: a back-end may feed refined landmarks back (updateLandmark) or cull
/// outliers (removeFeature).
///
/// Frames: camera pose T_w_c = T_w_b(t + td) · T_b_c (DESIGN §3: p_b = R_b_c p_c + t_b_c; a frame stamped t was
/// exposed at IMU time t + td). Synchronous and deterministic: the same inputs give the same outputs whatever
/// detector.num_threads is.

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "gvins/common/camera_model.h"
#include "gvins/common/gps_time.h"
#include "gvins/common/measurements.h"
#include "gvins/estimator/frontend/affine_refiner.h"
#include "gvins/estimator/frontend/feature_detector.h"
#include "gvins/estimator/frontend/feature_tracker.h"
#include "gvins/estimator/frontend/frontend_config.h"
#include "gvins/estimator/frontend/keyframe_selector.h"
#include "gvins/estimator/frontend/pose_source.h"
#include "gvins/estimator/frontend/track_oracle.h"
#include "gvins/estimator/frontend/triangulator.h"

namespace gvins {

/// One feature seen in a frame.
struct FeatureObservation {
  uint64_t id = 0;                                        ///< feature (and landmark) id, unique per front-end
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();        ///< measured pixel (distorted image, px)
  Eigen::Vector3d bearing = Eigen::Vector3d::UnitZ();     ///< unit bearing, camera frame (undistorted)
  Eigen::Vector2d normalized = Eigen::Vector2d::Zero();   ///< (x/z, y/z) of the bearing
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();     ///< d(normalized)/dt (1/s), for td compensation
  Eigen::Vector2d pixel_velocity = Eigen::Vector2d::Zero();  ///< d(pixel)/dt (px/s)
  bool has_landmark = false;                              ///< triangulated (now or earlier)
  /// Appearance residual of the last refinement against the first-detection patch, sqrt(1 - rho^2) (0 = same;
  /// 0 when not refined: refinement disabled, birth frame, no template or window outside the image).
  double dissimilarity = 0.0;
};

/// A landmark triangulated at this keyframe, anchored in its first keyframe with inverse depth.
struct LandmarkInit {
  uint64_t id = 0;                                          ///< feature id
  uint64_t anchor_frame_id = 0;                             ///< frame id of the anchor (first) keyframe
  TimeNs anchor_time = 0;                                   ///< camera time of the anchor keyframe
  Eigen::Vector3d anchor_bearing = Eigen::Vector3d::UnitZ();///< unit bearing in the anchor camera
  double inverse_depth = 0.0;                               ///< 1 / z in the anchor camera (1/m)
  Eigen::Vector3d p_w = Eigen::Vector3d::Zero();            ///< landmark in w (m), from the INS poses
};

/// Time spent per stage (ms), as CPU time of the calling thread (detector worker threads, when configured, are
/// not included); total_wall_ms is wall-clock. For the log and the benchmark, never used for decisions.
struct FrontendTiming {
  double preprocess_ms = 0.0;     ///< histogram check and CLAHE
  double pyramid_ms = 0.0;
  double tracking_ms = 0.0;       ///< prediction, forward + backward LK, undistortion
  double refine_ms = 0.0;         ///< affine refinement against the reference patches (part of tracking_ms)
  double ransac_ms = 0.0;
  double detection_ms = 0.0;
  double triangulation_ms = 0.0;
  double total_ms = 0.0;           ///< CPU time of the whole frame
  double total_wall_ms = 0.0;      ///< wall-clock time of the whole frame
};

/// Everything the front-end says about one frame.
struct FrameResult {
  uint64_t frame_id = 0;               ///< running index of processed frames
  TimeNs t = 0;                        ///< camera time stamp (ns)
  FrameType type = FrameType::kNone;
  bool has_pose = false;               ///< the pose source gave a pose (else no prediction, no keyframe)
  bool skipped = false;                ///< rejected by the histogram check (nothing else was done)
  bool reset = false;                  ///< all tracks were lost before this frame: tracking restarted
  double parallax_px = 0.0;            ///< mean rotation-compensated parallax to the last keyframe (px)
  int tracked = 0;                     ///< tracks that survived from the previous frame
  int lost = 0;                        ///< tracks that died (LK, backward check, border, refine, RANSAC)
  int rejected_backward = 0;           ///< of which by the backward check
  int rejected_ransac = 0;             ///< of which by RANSAC
  int rejected_appearance = 0;         ///< of which by the refinement (dissimilar, degenerate, diverged, shifted)
  int new_features = 0;                ///< corners detected at this frame (keyframes only)
  int rejected_triangulation = 0;      ///< features removed as triangulation outliers
  int landmarks = 0;                   ///< observations with a landmark
  std::vector<FeatureObservation> observations;  ///< every current feature, ids ascending
  std::vector<LandmarkInit> new_landmarks;       ///< triangulated at this keyframe
  std::vector<uint64_t> removed_ids;             ///< features removed as outliers at this frame
  FrontendTiming timing;
};

class VisualFrontend {
 public:
  /// `T_b_c`: camera -> body extrinsic; `td`: camera time offset (t_imu = t_cam + td), ns.
  VisualFrontend(const FrontendConfig& config, const CameraModel& camera, const Eigen::Isometry3d& T_b_c, TimeNs td);

  /// Processes an 8-bit gray image (camera time t). Frames must come in increasing time.
  FrameResult processImage(TimeNs t, const cv::Mat& gray, const PoseSource& poses);
  /// Same for a measurement-stream frame (its image must be loaded).
  FrameResult processFrame(const ImageFrame& frame, const PoseSource& poses);

  /// New extrinsic / time offset (e.g. estimated online by the back-end); used from the next frame on.
  void setExtrinsic(const Eigen::Isometry3d& T_b_c) { T_b_c_ = T_b_c; }
  void setTimeOffset(TimeNs td) { td_ = td; }
  /// A refined landmark position (w, m) from the back-end; unknown ids are ignored.
  void updateLandmark(uint64_t id, const Eigen::Vector3d& p_w);
  /// Drops a feature the back-end found to be an outlier; unknown ids are ignored.
  void removeFeature(uint64_t id);
  /// The back-end's optimized body poses T_w_b of frames it holds as nodes (frame id, pose; any order; ids the
  /// front-end no longer records are ignored). Every recorded frame pose since the oldest keyframe is corrected
  /// to them, so that triangulation sees one consistent trajectory (see correctPoses in the .cpp for how the
  /// frames between nodes are moved). Uses the extrinsic set last.
  void correctPoses(std::vector<std::pair<uint64_t, Eigen::Isometry3d>> T_w_b_of_frames);

  const FrontendConfig& config() const { return config_; }
  /// The perfect-tracking ablation (track_oracle.h): every tracked pixel is replaced by the oracle's true one.
  /// Not owned; nullptr (the default) tracks the images.
  void setTrackOracle(TrackOracle* oracle) { oracle_ = oracle; }

 private:
  struct KeyframeObservation {
    uint64_t frame_id = 0;
    Eigen::Vector3d bearing = Eigen::Vector3d::UnitZ();
  };
  struct Track {
    uint64_t id = 0;
    cv::Point2f pixel;
    Eigen::Vector3d bearing = Eigen::Vector3d::UnitZ();
    Eigen::Vector2d normalized = Eigen::Vector2d::Zero();
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
    Eigen::Vector2d pixel_velocity = Eigen::Vector2d::Zero();
    std::vector<KeyframeObservation> keyframe_obs;  ///< front() is the anchor keyframe
    std::vector<KeyframeObservation> frame_obs;     ///< every posed frame since the anchor (for the checks)
    bool has_landmark = false;
    Eigen::Vector3d p_w = Eigen::Vector3d::Zero();
    std::shared_ptr<const AffineTemplate> reference;  ///< patch of the first detection (null: LK only)
    Eigen::Matrix2d affine = Eigen::Matrix2d::Identity();  ///< last refined linear part of the warp
    double dissimilarity = 0.0;                             ///< of the last refinement
  };
  struct KeyframeRecord {
    uint64_t frame_id = 0;
    TimeNs t = 0;
    Eigen::Isometry3d T_w_c = Eigen::Isometry3d::Identity();
  };

  bool histogramRejects(const cv::Mat& gray);
  void trackFeatures(const ImagePyramid& pyramid, const cv::Mat& image,
                     const std::optional<Eigen::Isometry3d>& T_w_c, TimeNs t, FrameResult& result);
  cv::Point2f predict(const Track& track, const std::optional<Eigen::Isometry3d>& T_w_c) const;
  bool setBearing(Track& track) const;
  double meanParallax(const Eigen::Isometry3d& T_w_c) const;
  void insertKeyframe(uint64_t frame_id, TimeNs t, const Eigen::Isometry3d& T_w_c, const cv::Mat& image,
                      FrameResult& result);
  const KeyframeRecord* findKeyframe(uint64_t frame_id) const;
  const KeyframeRecord* findFrame(uint64_t frame_id) const;

  FrontendConfig config_;
  CameraModel camera_;
  Eigen::Isometry3d T_b_c_;
  TimeNs td_;
  double focal_px_;
  FeatureDetector detector_;
  FeatureTracker tracker_;
  KeyframeSelector selector_;
  Triangulator triangulator_;
  AffineRefiner refiner_;
  cv::Ptr<cv::CLAHE> clahe_;

  std::vector<Track> tracks_;                 ///< ids ascending
  std::deque<KeyframeRecord> keyframes_;      ///< recent keyframes, oldest first
  std::deque<KeyframeRecord> frames_;         ///< posed frames since the oldest keyframe, oldest first
  ImagePyramid prev_pyramid_;
  std::optional<Eigen::Isometry3d> prev_T_w_c_;
  TimeNs prev_t_ = 0;
  bool has_prev_ = false;
  double noise_sigma_ = 0.0;  ///< pixel noise of the current frame (gray levels), when the refiner uses it
  uint64_t next_frame_id_ = 0;
  uint64_t next_feature_id_ = 0;
  double reference_mean_intensity_ = -1.0;
  int skipped_in_row_ = 0;
  TrackOracle* oracle_ = nullptr;
};

}  // namespace gvins
