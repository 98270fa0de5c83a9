#pragma once
/// The sliding window of the GNSS/INS factor graph (paper eq. 3 without the visual term): time nodes at
/// integer GNSS seconds, preintegration factors between consecutive nodes, GNSS position factors (eq. 7),
/// a weak bias bound on the newest node, initial priors, and the marginalization prior. Two-step
/// optimization with a chi-square test on GNSS in between; marginalization of the oldest node when full.

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <ceres/cost_function.h>
#include <ceres/problem.h>

#include "gvins/common/nav_state.h"
#include "gvins/estimator/gins_config.h"
#include "gvins/estimator/initial_prior.h"
#include "gvins/estimator/first_estimate_factor.h"
#include "gvins/estimator/marginalization.h"
#include "gvins/estimator/pose_manifold.h"
#include "gvins/estimator/preintegration.h"
#include "gvins/estimator/visual_config.h"

namespace gvins {

/// A GNSS position attached to a node: antenna position and σ in w (m).
struct NodeGnss {
  Eigen::Vector3d p_ant_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d std_w = Eigen::Vector3d::Ones();   ///< σ used in the factor (inflated by the chi-square test)
  std::optional<Eigen::Vector3d> std_reported;       ///< σ as received (set on the first test)
  bool downweighted = false;   ///< σ inflated by the latest chi-square test
};

/// A feature measured in a keyframe: unit bearing in the camera (undistorted) and its normalized-plane velocity
/// (1/s, for the time-offset compensation of the reprojection factor).
struct FeatureMeasurement {
  Eigen::Vector3d bearing = Eigen::Vector3d::UnitZ();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
};

/// The camera frame of a keyframe or observation-frame node: every feature the front-end reported in it.
struct NodeFrame {
  uint64_t frame_id = 0;  ///< the front-end's frame id
  double td_s = 0.0;      ///< time offset the node was placed with: node time = camera stamp + td_s
  std::map<uint64_t, FeatureMeasurement> features;  ///< by feature (landmark) id
  /// An observation frame (the front-end's FrameType::kObservation, IC-GVINS paper §III.C.1): a target of the
  /// reprojection factors of landmarks anchored in earlier keyframes, never an anchor, not counted as a keyframe;
  /// its node is merged away after one optimization (GinsWindow::addNode, doc/observation_frames.md).
  bool observation = false;
};

/// A landmark of the window: inverse depth in its anchor keyframe (paper §III.D).
struct WindowLandmark {
  uint64_t anchor_frame = 0;          ///< frame id of the anchor keyframe (a node of the window)
  std::array<double, 1> rho{};        ///< inverse depth 1/z in the anchor camera (1/m)
  std::set<uint64_t> outlier_frames;  ///< keyframes whose observation culling marked as outlier
};

/// One time node: parameter blocks in Ceres layout and its optional GNSS.
struct WindowNode {
  TimeNs t = 0;
  std::array<double, 7> pose{};   ///< p_w_b (m), q_w_b (x, y, z, w)
  std::array<double, 9> sb{};     ///< v_w_b (m/s), b_g (rad/s), b_a (m/s^2)
  std::array<double, 1> scale{};  ///< odometer scale factor s (random walk between nodes)
  std::optional<NodeGnss> gnss;
  /// At rest (both IMU intervals around it static, GNSS or odometer not moving): zero-velocity factor on this
  /// node and zero-rotation factor from the previous node (GinsWindow::markAtRest).
  bool at_rest = false;
  std::optional<NodeFrame> frame;  ///< a keyframe or observation-frame node: its camera frame

  NavState nav() const;
  ImuBias bias() const;
  void set(const NavState& s, const ImuBias& b);
};

/// One reprojection factor of an optimization (GinsConfig::record_reprojections): a landmark seen in its anchor
/// keyframe and in a later frame.
struct ReprojectionRecord {
  uint64_t landmark = 0;
  TimeNs anchor_stamp = 0;  ///< camera stamp of the anchor keyframe
  TimeNs frame_stamp = 0;   ///< camera stamp of the observing frame
  Eigen::Vector3d anchor_bearing = Eigen::Vector3d::UnitZ();  ///< unit bearing in the anchor camera
  Eigen::Vector3d frame_bearing = Eigen::Vector3d::UnitZ();   ///< unit bearing in the observing camera
  bool in_second_pass = true;  ///< passed the chi-square test after the first pass
  double chi2 = 0.0;           ///< squared whitened residual after the first pass (the test's statistic)
};

/// What one optimization did (one line of statistics.txt).
struct OptimizationStats {
  TimeNs t = 0;                 ///< newest node time
  /// The integer GNSS second this optimization was run for, set by GinsEstimator: a second's own node, or the
  /// keyframe node its fix was attached to (within node_min_spacing_s of it). The epoch by which a study averages
  /// NEES over seeds whose keyframes differ; empty for a keyframe's or observation frame's own optimization.
  std::optional<TimeNs> gnss_second;
  int nodes = 0;
  int gnss_factors = 0;
  int gnss_downweighted = 0;    ///< fixes whose σ the chi-square test inflated in this optimization
  int iterations_first = 0;
  int iterations_second = 0;
  double ms_first = 0.0;
  double ms_second = 0.0;
  double ms_marginalization = 0.0;
  double cpu_ms_total = 0.0;    ///< thread CPU time of the whole optimize() (ms), robust to a loaded machine
  double final_cost = 0.0;
  int reintegrations = 0;
  bool converged = true;
  /// Covariance of the newest pose in its tangent [δp, δθ] (m², rad²), when config.compute_covariance.
  std::optional<Eigen::Matrix<double, 6, 6>> newest_pose_covariance;
  /// The estimated gyro scale-factor and misalignment matrix K after the solve, row-major (estimate_gyro_errors).
  std::optional<GyroErrors> gyro_errors;
  /// Covariance of the newest node's speed and biases [v_w_b (m/s), b_g (rad/s), b_a (m/s²)] (same condition).
  std::optional<Eigen::Matrix<double, 9, 9>> newest_speed_bias_covariance;
  // Camera (zero without one)
  int keyframes = 0;                 ///< keyframe nodes in the window (observation frames not counted)
  int observation_nodes = 0;         ///< observation-frame nodes in the window (after the marginalization)
  /// Observation-frame nodes merged away since the previous optimization (GinsWindow::addNode before this one).
  int observation_nodes_removed = 0;
  int landmarks = 0;                 ///< landmarks in the window after culling
  int visual_factors = 0;            ///< reprojection factors in the first pass
  int visual_rejected_chi2 = 0;      ///< of which left out of the second pass by the chi-square test
  int observations_culled = 0;       ///< observations marked outlier after the second pass
  double reprojection_rms_px = 0.0;  ///< RMS reprojection error of the valid observations after the solve (px)
  std::vector<uint64_t> landmarks_removed;  ///< landmark ids culled from the map (the front-end is told)
  /// Landmark ids marginalized with the oldest keyframe, their anchor (visual reanchor_landmarks false; the
  /// front-end is told to drop their tracks).
  std::vector<uint64_t> landmarks_marginalized;
  std::vector<ReprojectionRecord> reprojections;  ///< with GinsConfig::record_reprojections only
  /// The camera-IMU extrinsic T_b_c and time offset td (s) after the solve and the jump guard (camera only), and
  /// whether they were free in it (released once the window held its full count of keyframes).
  std::optional<Eigen::Isometry3d> extrinsic;
  double td_s = 0.0;
  bool calibration_estimated = false;
  bool calibration_excited = false;  ///< the window turned enough for the excitation gate (visual config)
};

/// One residual of the window: the cost function, the parameter blocks it connects and what it is. The window
/// lists its factors per node (GinsWindow::nodeFactors); the optimization and the marginalization both use that
/// list, so a new factor is added in one place.
struct WindowFactor {
  enum class Kind {
    kMarginalization,   ///< the prior left by earlier marginalizations
    kInitialPose,       ///< initial priors on the first node (until the first marginalization)
    kInitialSpeedBias,
    kInitialScale,      ///< odometer scale prior (odometer enabled)
    kGnss,              ///< GNSS position (eq. 7); robust (Huber) in the first pass
    kZeroVelocity,      ///< node at rest
    kZeroRotation,      ///< from a node to the next one at rest
    kPreintegration,    ///< IMU (and odometer) preintegration to the next node (eq. 4)
    kScaleRandomWalk,   ///< odometer scale random walk to the next node
    kBiasBound,         ///< weak absolute bias bound on the newest node
    kExtrinsicPrior,    ///< camera: prior on T_b_c and td from sensors.yaml (until the first marginalization)
    kTimeOffsetPrior,
    kReprojection,      ///< camera: reprojection of a landmark anchored at this node into a later keyframe or
                        ///< observation frame (eq. 6)
    kGyroErrorPrior,    ///< prior on the gyro scale/misalignment matrix (estimate_gyro_errors; until the first
                        ///< marginalization, then part of its prior)
  };
  Kind kind = Kind::kGnss;
  std::shared_ptr<ceres::CostFunction> cost;
  std::vector<double*> blocks;
  size_t node = 0;  ///< the node it is listed with (window index)
  uint64_t landmark = 0;  ///< kReprojection: the landmark id
  uint64_t frame = 0;     ///< kReprojection: the target frame's id
};

/// The camera as the window sees it: calibration prior and the online estimates.
struct WindowCameraSetup {
  VisualConfig config;
  Eigen::Isometry3d T_b_c = Eigen::Isometry3d::Identity();  ///< prior (sensors.yaml)
  double td_s = 0.0;                                        ///< prior (sensors.yaml)
  double focal_px = 400.0;                                  ///< f̄ = (fx + fy) / 2, for σ and the culling in px
};

/// The window. Nodes are heap-allocated so that parameter-block pointers stay valid while nodes are added
/// and removed.
class GinsWindow {
 public:
  GinsWindow(const GinsConfig& config, double odo_scale = 0.0);

  /// Starts the window with its first node and the priors on it.
  void start(TimeNs t, const NavState& state, const ImuBias& bias, const InitialPrior& prior,
             std::optional<NodeGnss> gnss);
  /// Appends a node reached by `pre` from the newest node; its initial value is pre's prediction.
  ///
  /// Observation frames: if the node that was the newest is an observation-frame node that has been through one
  /// optimization since it was appended, it is removed now (IC-GVINS: used in one optimization, then removed).
  /// Now, because only now does the preintegration after it exist: its two preintegrations are merged into one
  /// (Preintegration::merge, exact) and the node goes with all its factors (the reprojection factors targeting it
  /// are built from its frame, so they go with it); no marginalization. It stays, a non-anchor node marginalized
  /// later like any other, when it carries GNSS, is at rest (mark it with markAtRest before this call),
  /// has a parameter block kept by the marginalization prior, or the merge cannot be exact. Returns whether it
  /// was removed.
  bool addNode(std::shared_ptr<Preintegration> pre, std::optional<NodeGnss> gnss);
  /// Fuses a camera from now on (before start(); kept across start()). The extrinsic and time offset start at
  /// the prior and are estimated once the window holds config.window_keyframes keyframes (when enabled).
  void enableCamera(const WindowCameraSetup& setup);
  bool hasCamera() const { return camera_.has_value(); }
  /// Makes the newest node a keyframe (or, with frame.observation, an observation-frame node) with `frame`;
  /// `new_landmarks` (id, p_w) are landmarks the front-end triangulated at it, anchored here in the first keyframe
  /// of the window that saw them (never in an observation frame). Features with a non-finite bearing or velocity,
  /// or a bearing with z <= 0 (not in front of the camera), are dropped; a landmark with a non-finite position or a
  /// depth outside [min_depth_m, max_depth_m] in its anchor is not created.
  void attachFrame(NodeFrame frame, const std::vector<std::pair<uint64_t, Eigen::Vector3d>>& new_landmarks);
  /// Landmark positions in w (m) from the current estimates, by id.
  std::vector<std::pair<uint64_t, Eigen::Vector3d>> landmarkPositions() const;
  /// Current camera-IMU extrinsic and time offset (s).
  Eigen::Isometry3d extrinsic() const;
  double timeOffset() const { return td_[0]; }
  bool estimatingCalibration() const { return estimating_calibration_; }
  /// Total rotation of the window's keyframes (sum of the angles between consecutive ones, rad): the excitation
  /// gate of the online td (VisualConfig::calibration_min_rotation_rad).
  double keyframeRotationRad() const;
  /// Keyframe nodes in the window; observation-frame nodes are not counted.
  size_t keyframeCount() const;
  /// Observation-frame nodes in the window.
  size_t observationNodeCount() const;
  const std::map<uint64_t, WindowLandmark>& landmarks() const { return landmarks_; }

  /// Marks node i at rest (see WindowNode::at_rest); the caller has checked that the intervals on both sides of
  /// it are static. For the newest node, call it before appending the next one: addNode must know whether the
  /// node is at rest (a node at rest is not merged away).
  void markAtRest(size_t i);
  /// Two-step optimization, re-integration of preintegrations whose bias moved, then marginalization of the
  /// oldest node while the window holds more than window_size nodes.
  OptimizationStats optimize();

  size_t size() const { return nodes_.size(); }
  bool empty() const { return nodes_.empty(); }
  const WindowNode& newest() const { return *nodes_.back(); }
  const WindowNode& node(size_t i) const { return *nodes_[i]; }
  /// Node i's estimates for writing: to seed a solve from chosen states (tests start off the truth). The
  /// parameter blocks keep their addresses; the next optimize() starts from the values written.
  WindowNode& mutableNode(size_t i) { return *nodes_[i]; }
  /// The window's factors at the current estimates as the second pass of optimize() lists them: the
  /// marginalization prior first, then every node's factors (nodeFactors), without the reprojections the latest
  /// chi-square test left out (those of landmarks culled since are gone as well). No robust loss is attached: the
  /// solve puts a Huber loss (config visual.huber_delta) on the kReprojection factors. The cost functions point
  /// at this window's parameter blocks. For covariance and consistency checks, e.g. comparing the prior a
  /// marginalization leaves with the problem it replaced.
  std::vector<WindowFactor> factors() const;
  /// The linearization points of the first-estimate Jacobians (config first_estimate_jacobians): each block the
  /// marginalization prior keeps, at its value when it first entered the prior. Empty with the option off.
  const std::map<const double*, FirstEstimate>& firstEstimates() const { return first_estimates_; }
  /// The preintegration from node i to node i + 1 (i < size() − 1).
  const Preintegration& interval(size_t i) const { return *pre_[i]; }
  /// Odometer scale factor of the newest node.
  double odoScale() const { return nodes_.empty() ? initial_scale_ : nodes_.back()->scale[0]; }
  /// The gyro scale-factor and misalignment matrix K, row-major (zero unless config estimate_gyro_errors).
  GyroErrors gyroErrors() const { return Eigen::Map<const GyroErrors>(gyro_k_.data()); }

 private:
  /// The factors whose oldest node is nodes_[i], in this order: the initial priors (i = 0), GNSS, zero velocity,
  /// zero rotation to node i + 1, preintegration and odometer-scale random walk to node i + 1; the bias bound on
  /// the newest node. For i = 0 these are all the factors touching the oldest node (the marginalization's list).
  std::vector<WindowFactor> nodeFactors(size_t i) const;
  /// Every node's factors in problem order, the marginalization prior first; without the chi-square rejections
  /// of the latest test unless `first_pass`.
  std::vector<WindowFactor> listFactors(bool first_pass) const;
  /// Adds the parameter blocks and every node's factors (plus the marginalization prior) to `problem`, which
  /// must not own cost functions; returns the factors, which must outlive the problem.
  std::vector<WindowFactor> buildProblem(ceres::Problem* problem, bool first_pass,
                                         std::vector<std::pair<WindowNode*, ceres::ResidualBlockId>>* gnss_blocks,
                                         std::vector<std::pair<size_t, ceres::ResidualBlockId>>* visual_blocks);
  /// Marginalizes the oldest node; with visual reanchor_landmarks false the ids of the landmarks anchored in it,
  /// which leave the map with it, are appended to `marginalized`.
  void marginalizeOldest(std::vector<uint64_t>* marginalized);
  /// f's cost function, wrapped (FirstEstimateFactor) so that its Jacobians with respect to the blocks in
  /// first_estimates_ are taken at those values when config first_estimate_jacobians is on and f touches one.
  std::shared_ptr<ceres::CostFunction> linearizedAtFirstEstimates(const WindowFactor& f) const;
  /// Adds the slowly varying part of the GNSS error (config gnss_correlated_variance_fraction) to the position
  /// block of a newest-pose covariance [δp, δθ].
  void addCorrelatedGnssVariance(Eigen::Matrix<double, 6, 6>* pose_covariance) const;
  /// Removes observation-frame node k by merging pre_[k - 1] and pre_[k] when the guards allow (see addNode).
  bool removeObservationNode(size_t k);
  // Camera part (gins_window_visual.cpp).
  /// Reprojection factors of the landmarks anchored at node i, and the calibration priors when i = 0.
  void addVisualFactors(size_t i, std::vector<WindowFactor>* out) const;
  /// After the first pass: the reprojection factors failing the chi-square test leave the second pass.
  /// Appends factor `f` (a reprojection factor) to st->reprojections.
  void recordReprojection(const WindowFactor& f, bool kept, double chi2, OptimizationStats* st) const;
  void testReprojections(ceres::Problem& problem, const std::vector<WindowFactor>& factors,
                         const std::vector<std::pair<size_t, ceres::ResidualBlockId>>& ids, OptimizationStats* st);
  /// After the second pass: observation and landmark culling (paper §III.E), extrinsic jump guard.
  void cullLandmarks(OptimizationStats* st);
  /// An online extrinsic that moved more than the configured jump in one solve is put back (IC-GVINS's guard).
  void guardCalibration(const std::array<double, 7>& before);
  /// Whether the oldest node must go: more keyframes than the camera window, or more nodes than window_size.
  bool windowOverfull() const;
  /// Before node 0 is marginalized: landmarks anchored there that two later keyframes still see move their
  /// anchor (their factors at node 0 are left out of the marginalization, so no measurement is used twice);
  /// returns the ids of those that stay and are marginalized with the node.
  std::set<uint64_t> reanchorLandmarksOfOldest();
  const WindowNode* nodeOfFrame(uint64_t frame_id) const;
  Eigen::Vector3d landmarkInWorld(const WindowLandmark& l, uint64_t id) const;

  GinsConfig config_;
  PoseManifold manifold_;
  std::deque<std::unique_ptr<WindowNode>> nodes_;
  std::deque<std::shared_ptr<Preintegration>> pre_;   ///< pre_[i]: node i → node i + 1
  double initial_scale_ = 0.0;
  std::optional<InitialPrior> initial_prior_;         ///< on nodes_[0] until the first marginalization
  NavState prior_state_;
  ImuBias prior_bias_;
  MarginalizationPrior marg_;
  /// First-Estimate Jacobians: each block the prior keeps, at the value it had when it first entered the prior.
  std::map<const double*, FirstEstimate> first_estimates_;
  bool newest_optimized_ = false;       ///< optimize() ran since the newest node was appended
  int observation_nodes_removed_ = 0;   ///< since the previous optimize()
  // Camera
  std::optional<WindowCameraSetup> camera_;
  std::array<double, 7> ext_{};   ///< T_b_c as a pose block [t_b_c, q_b_c]
  std::array<double, 1> td_{};    ///< td (s)
  std::array<double, 9> gyro_k_{};  ///< gyro error matrix K, row-major: one block for the whole window
  bool estimating_calibration_ = false;
  bool calibration_excited_ = true;   ///< this solve's excitation gate (keyframeRotationRad against the config)
  std::map<uint64_t, WindowLandmark> landmarks_;
  std::set<std::pair<uint64_t, uint64_t>> chi2_rejected_;  ///< (landmark, frame) left out of the second pass
};

}  // namespace gvins
