#pragma once
/// The INS-centric GNSS/INS estimator (IC-GVINS without vision). Synchronous and deterministic: feed
/// measurements in time order with addImu / addGnss / addOdometer; the INS mechanization at IMU rate is the
/// output (returned by addImu) and never waits for the optimizer. A time node is created at every integer
/// GNSS second (with or without a valid fix); each node triggers one window optimization, after which the
/// newest node state is fed back and the INS re-mechanizes to the newest IMU sample.

#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "gvins/common/earth.h"
#include "gvins/common/measurements.h"
#include "gvins/common/camera_model.h"
#include "gvins/estimator/frontend/ins_pose_buffer.h"
#include "gvins/estimator/frontend/visual_frontend.h"
#include "gvins/estimator/gins_config.h"
#include "gvins/estimator/gins_initializer.h"
#include "gvins/estimator/gins_window.h"
#include "gvins/estimator/gnss_consistency.h"
#include "gvins/estimator/image_stillness.h"
#include "gvins/estimator/imu_interpolation.h"
#include "gvins/estimator/imu_plausibility.h"
#include "gvins/estimator/ins_mechanization.h"

namespace gvins {

/// The real-time output at one IMU sample.
struct GinsOutput {
  NavState nav;    ///< INS state at the IMU time (IMU centre, w frame)
  ImuBias bias;    ///< bias used by the INS (from the newest optimized node)
};

/// Counts of what happened to the input (statistics.txt footer, and tests).
struct GinsCounters {
  int gnss_received = 0;
  int gnss_used = 0;
  int gnss_rejected_sigma_zero = 0;
  int gnss_rejected_not_finite = 0;
  int gnss_rejected_std = 0;         ///< σ above gnss.max_std_m
  int gnss_rejected_off_grid = 0;    ///< not within gnss.snap_s of an integer second
  int gnss_rejected_late = 0;        ///< arrived after its node was created
  /// Inconsistent with its predecessors (and, once running, with the INS prediction): doc "GNSS outliers".
  int gnss_rejected_outlier = 0;
  int gnss_sigma_floored = 0;        ///< σ raised to gnss.min_std_m (fix kept)
  int gnss_downweighted = 0;         ///< chi-square test inflations
  int nodes = 0;
  int nodes_without_gnss = 0;
  int optimizations = 0;
  int imu_gaps = 0;
  int odometer_received = 0;
  int odometer_rejected = 0;      ///< speeds not finite or beyond odometer.max_speed_m_per_s (a corrupted record)
  int imu_samples_rejected = 0;   ///< implausible increments (beyond imu_checks ranges) replaced by held rates
  int imu_duplicates_skipped = 0;  ///< records repeated exactly (same stamp and increments), skipped as the readers do
  int imu_lost_samples = 0;       ///< nominal samples missing in gaps whose increments were lost
  double imu_lost_s = 0.0;        ///< total time without measured increments in those gaps (s)
  int imu_gaps_not_bridged = 0;   ///< gaps longer than imu_checks.max_gap_s (each re-initializes when running)
  int reinitializations = 0;      ///< restarts of the initializer after running (gap or GNSS disagreement)
  int reinit_gnss_disagreement = 0;  ///< of which after persistent disagreement with GNSS
  // Camera (modes vins and gvins)
  int frames_received = 0;
  int frames_processed = 0;          ///< given to the front-end
  int frames_before_init = 0;        ///< dropped: the INS was not running yet
  /// Processed frames with fewer than GinsEstimator::kFewFeatures tracked features: a dark, blocked or textureless
  /// view, in which the camera constrains little.
  int frames_few_features = 0;
  int keyframes = 0;                 ///< keyframe nodes created
  /// Keyframes and observation frames with no node: not after the newest node (negative td), or within
  /// node_min_spacing_s after a second's node (the first fix after a gap, which does not wait for them).
  int keyframes_dropped = 0;
  int observation_frames = 0;        ///< observation frames from the front-end (with or without a pose)
  int observation_nodes = 0;         ///< observation-frame nodes created (posed observation frames)
  /// Of which merged away after their optimization (the others stayed and were marginalized: GinsWindow::addNode).
  int observation_nodes_removed = 0;
  int gnss_unused_vins = 0;          ///< mode vins: fixes after the initial GNSS period, not used
  /// Integer seconds without a fix that got no node because a camera node lay within node_min_spacing_s.
  int second_nodes_skipped = 0;
  /// Fixes attached to a keyframe node within node_min_spacing_s of their second instead of a node of their own
  /// (moved along the velocity, σ × 1.2; also counted in gnss_used).
  int gnss_attached = 0;
};

/// The estimator.
class GinsEstimator {
 public:
  /// A frame with fewer tracked features than this is counted in GinsCounters::frames_few_features.
  static constexpr std::size_t kFewFeatures = 20;
  /// `frame_origin`: the w-frame origin; absent: the first accepted GNSS fix (DESIGN §3).
  explicit GinsEstimator(const GinsConfig& config, std::optional<Geodetic> frame_origin = std::nullopt);

  /// One IMU sample. Returns the INS output at s.t once initialized. Throws InputError when time goes backwards.
  std::optional<GinsOutput> addImu(const ImuSample& s);
  /// One GNSS fix (may create a node and run an optimization). Throws InputError when time goes backwards.
  void addGnss(const GnssFix& fix);
  /// One odometer sample (its speed is attached to following IMU samples).
  void addOdometer(const OdometerSample& s);
  /// Fuses a camera (modes vins and gvins): its model, the extrinsic T_b_c and time offset td (s, t_imu = t_cam +
  /// td) from sensors.yaml, and the front-end settings. Call before the first measurement.
  void enableCamera(const CameraModel& camera, const Eigen::Isometry3d& T_b_c, double td_s,
                    const FrontendConfig& frontend);
  /// One camera frame (image loaded), in time order with the other measurements. The frame waits until the
  /// INS has passed its exposure time t + td; the INS output never waits for it. Ignored in mode gins.
  void addImage(const ImageFrame& frame);
  bool hasCamera() const { return frontend_ != nullptr; }
  /// The front-end (nullptr without a camera), with the configuration enableCamera resolved.
  const VisualFrontend* frontend() const { return frontend_.get(); }
  /// The perfect-tracking ablation for the front-end (VisualFrontend::setTrackOracle); after enableCamera.
  void setTrackOracle(TrackOracle* oracle) {
    if (frontend_) frontend_->setTrackOracle(oracle);
  }

  GinsStatus status() const { return initializer_.status(); }
  const GinsCounters& counters() const { return counters_; }
  const LocalFrame* frame() const { return frame_ ? &*frame_ : nullptr; }
  const GinsWindow& window() const { return window_; }
  const GinsConfig& config() const { return config_; }
  const std::vector<ImuGap>& imuGaps() const { return imu_.gaps(); }

  /// Called after every optimization with its statistics and the newest node.
  std::function<void(const OptimizationStats&, const WindowNode&)> on_optimization;
  /// Called with the front-end's result for every frame it processed (modes vins and gvins): features tracked and
  /// landmarks per frame, for reports (the paper's Fig. 11 counts the landmarks of the latest keyframe).
  std::function<void(const FrameResult&)> on_frame;

 private:
  /// One accepted fix waiting for the IMU to reach its epoch before it goes to the initializer.
  struct InitEpoch {
    NodeGnss gnss;
    std::optional<Eigen::Vector3d> v_w;  ///< GNSS velocity in w
  };
  /// Feeds queued epochs to the initializer once the IMU covers them (IMU stamps off the GNSS second grid end
  /// just before or after the epoch), and starts the window when it succeeds.
  void processInitEpochs();
  /// Drops the window and restarts the initializer (moving start allowed); fixes not yet used are queued again.
  void reinitialize();
  /// After an optimization: counts consecutive fixes the newest node disagrees with by far (reinit keys).
  bool disagreesWithGnss(const NodeGnss& g) const;
  /// Adds to `pre` (interval (t0, t1]) the uncertainty of every bridged IMU gap inside it (imu_checks gap σ over
  /// the lost time); returns whether the interval holds a gap.
  bool addGapUncertainty(Preintegration* pre, TimeNs t0, TimeNs t1) const;
  void createDueNodes();
  /// With a camera, the fix of second t goes to a keyframe node within node_min_spacing_s of t instead of a node
  /// of its own: the newest node if it is one, else the first frame exposed in [t, t + ahead) that the front-end
  /// makes a keyframe (IC-GVINS's attach). Returns whether the second is done (attached, or its node created ahead
  /// of an observation-frame node); false: it needs its own node.
  bool placeFixNearCameraNode(TimeNs t, const NodeGnss& g, TimeNs ahead);
  /// `g` moved from its second t_fix to node time t_node along the INS velocity, σ × 1.2 when they differ.
  NodeGnss fixAtNodeTime(const NodeGnss& g, TimeNs t_fix, TimeNs t_node) const;
  /// Creates the node at t and optimizes; with `frame`, the node is a keyframe or an observation-frame node with
  /// that front-end result; `g` is the node's fix, measured at second `g_second` (default: t).
  void createNode(TimeNs t, const FrameResult* frame, std::optional<NodeGnss> g,
                  std::optional<TimeNs> g_second = std::nullopt);
  /// Creates the node of GNSS second t, with its fix if one is pending (the pending fixes up to t are consumed).
  void createSecondNode(TimeNs t);
  /// The window's optimization after a node was added or a fix attached, and its feedback (INS, front-end,
  /// re-initialization on persistent disagreement with `g`); `second`: the GNSS second it is run for.
  void optimizeAndFeedBack(const std::optional<NodeGnss>& g, std::optional<TimeNs> second);
  /// Gives the waiting frames whose exposure the IMU covers and that come before `before` (normally the next
  /// GNSS-second node) to the front-end; keyframes and observation frames become nodes.
  void processFrames(TimeNs before);
  void processFrame(const ImageFrame& frame);
  /// The front-end's result for `frame`, counted and given to the stillness test; no node.
  FrameResult trackFrame(const ImageFrame& frame);
  /// Whether a posed keyframe or observation frame at IMU time t can become a node (after the newest one);
  /// counts keyframes_dropped otherwise.
  bool frameMakesNode(const FrameResult& r, TimeNs t);
  /// After a keyframe optimization: landmark positions, culled landmarks and the calibration to the front-end.
  void feedBackToFrontend(const OptimizationStats& st);
  /// The node interval [last.t, t] is at rest (ZUPT): static by the IMU test and still by GNSS or odometer.
  bool intervalAtRest(const ImuInterval& iv, const WindowNode& last, const std::optional<NodeGnss>& g, TimeNs t) const;
  /// Finite and within odometer.max_speed_m_per_s.
  bool plausibleOdometerSpeed(double speed) const;
  void remechanizeFrom(const NavState& s, const ImuBias& b);
  /// The sample as the INS mechanizes it: with estimate_gyro_errors, its rotation corrected by the window's
  /// gyro error matrix K (dθ = (I − K)(dθ_meas − b_g dt) + b_g dt, the bias removed later by the mechanization,
  /// as the preintegration does); otherwise unchanged. A sample with dt <= 0 (no previous sample) is unchanged.
  ImuSample forMechanization(const ImuSample& x) const;
  /// Outlier gate of a running estimator: false when `g` at `t_node` fails both the INS-prediction test and
  /// the consecutive-fix test (doc/gins_estimator.md, "GNSS outliers").
  bool passesOutlierGate(TimeNs t_node, const NodeGnss& g);
  PreintegrationParams preintegrationParams(const Eigen::Vector3d& p_start, bool odometer) const;

  GinsConfig config_;
  std::optional<Geodetic> fixed_origin_;
  std::optional<LocalFrame> frame_;
  std::unique_ptr<InsMechanization> ins_mech_;
  GinsInitializer initializer_;
  GinsWindow window_;
  ImuBuffer imu_;
  GinsCounters counters_;

  bool initialized_ = false;
  NavState ins_;
  ImuBias ins_bias_;
  ImuSample ins_prev_;                  ///< sample before the INS time (coning/sculling), dt = 0 if none
  TimeNs next_node_t_ = 0;
  std::map<TimeNs, NodeGnss> pending_gnss_;              ///< accepted fixes by node time
  std::map<TimeNs, NodeGnss> init_gnss_;  ///< accepted fixes before initialization (for a start at a static epoch)
  std::map<TimeNs, InitEpoch> init_queue_;  ///< accepted fixes not yet given to the initializer
  ImuPlausibilityFilter plausibility_;
  int disagreeing_fixes_ = 0;  ///< consecutive fixes failing the reinit test
  std::optional<TimeNs> last_imu_t_, last_gnss_t_, last_odo_t_;
  Eigen::Vector3d last_imu_dtheta_ = Eigen::Vector3d::Zero(), last_imu_dvel_ = Eigen::Vector3d::Zero();
  std::optional<OdometerSample> last_odo_;
  std::deque<GnssPoint> recent_gnss_;  ///< the newest received valid fixes (outlier gate, accepted or not)
  size_t gaps_seen_ = 0;
  bool last_interval_static_ = false;  ///< the newest node interval passed the at-rest test
  bool previous_interval_static_ = false;  ///< the interval before it did (the one ending at the node before)
  bool last_interval_across_gap_ = false;  ///< the newest node interval holds a bridged IMU gap
  // Camera
  std::unique_ptr<VisualFrontend> frontend_;
  std::optional<WindowCameraSetup> camera_setup_;
  InsPoseBuffer ins_poses_{10.0, 0.1};  ///< the front-end's pose prior: the INS at every IMU sample
  ImageStillness image_stillness_;      ///< tracked pixels of recent frames: the camera's "still" test for ZUPT
  std::deque<ImageFrame> frames_;        ///< waiting for the IMU to pass t + td
  TimeNs td_ns_ = 0;
  TimeNs init_t_ = 0;  ///< epoch the initializer took the window's heading from (mode vins: GNSS period start)
  /// The newest second whose fix went to the window with a camera (GinsEstimator::createDueNodes looks ahead for
  /// a keyframe only when the fix of the second before it went too).
  std::optional<TimeNs> last_fix_second_;
};

}  // namespace gvins
