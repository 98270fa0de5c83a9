#pragma once
/// Configuration of the INS-aided visual front-end (IC-GVINS paper §III.C; parameter values from the public
/// IC-GVINS implementation's tracking constants: 200 px grid, 21x21 LK window over 3 pyramid levels, 0.5 px
/// backward check, 20 px keyframe parallax, 10 px triangulation parallax).

#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "gvins/common/io/config_fields.h"

namespace gvins {

/// Corner detection on a grid (Shi-Tomasi, per cell, with minimum separation).
struct DetectorConfig {
  int max_features = 200;          ///< target number of features in the image (split evenly over the cells)
  int grid_cell_px = 200;          ///< nominal cell size (px); cells = round(width / size) x round(height / size)
  double min_distance_px = 0.0;    ///< minimum corner separation (px); 0 = round(cell / sqrt(1.5 * quota))
  double quality_level = 0.01;     ///< Shi-Tomasi quality relative to the best corner of the cell
  int subpix_half_window_px = 2;   ///< cornerSubPix half window (px): 2 -> 5x5 window
  int subpix_max_iterations = 20;  ///< cornerSubPix iterations
  double subpix_epsilon_px = 0.01; ///< cornerSubPix convergence (px)
  int border_px = 5;               ///< no corners closer than this to the image edge (px)
  int num_threads = 1;             ///< worker threads over the cells; results never depend on it

  /// Throws InputError naming `where` and the field when a value is out of range.
  void validate(const std::string& where = "detector") const;
};

/// Pyramidal Lucas-Kanade tracking with prediction, backward check and fundamental-matrix RANSAC.
struct TrackerConfig {
  /// LK window side (px). 21 is the accurate default. 17 is the documented fast option: OpenCV's LK loops run 8
  /// pixels at a time with a scalar tail, so 17 (16 + 1) costs half of 21 (16 + 5): 1.2 vs 2.4 ms per pass for
  /// 200 points at 1280x1024 (guess a few px off); median frame 4.9 vs 7.4 ms unpredicted, 3.3 vs 5.2 ms with
  /// a ~1 px prediction residual (tests/bench/bench_frontend.cpp, one core). Measured
  /// against 21 it tracks as well or better on most figures (ray-cast corridor step rms 0.173 vs 0.174 px,
  /// accumulated 0.856 vs 0.883 px; rendered campus wrong steps 5.7 vs 7.7 %, landmarks per keyframe mean 64.8
  /// vs 59.0) but rejects fewer moving-object features before triangulation (93.8 % of 48 vs 96.7 % of 61,
  /// below 95 %) and the rendered campus step rms away from depth edges is 0.286 vs 0.268 px. 15, 19
  /// and 23 gain little speed (long scalar tails); 25 (24 + 1) costs less than 21 but tracks worse.
  int window_px = 21;
  /// LK pyramid levels above the base image (OpenCV maxLevel). Every level costs about the same per point (same
  /// window), but fewer levels leave more iterations to the base level: with a guess 1 px off, 2 levels cost as
  /// much as 3 (2.5 vs 2.4 ms per pass for 200 points); the unaided ablation needs 3.
  int max_pyramid_level = 3;
  /// LK iterations per level. Convergence (epsilon_px) ends nearly every window within a few iterations, so 10
  /// instead of 30 saves nothing measurable.
  int max_iterations = 30;
  double epsilon_px = 0.01;           ///< LK convergence (px)
  double backward_check_px = 0.5;     ///< maximum |backward(forward(x)) - x| (px)
  /// Pyramid levels of the backward pass (it starts at the original point). Fewer levels save up to 1/4 of the
  /// backward pass per level but let some wrong tracks pass (FeatureTracker.BackwardCheckRejectsOccludedFeatures
  /// fails with 1 and with 2), so the default searches as deep as the forward pass.
  int backward_max_pyramid_level = 3;
  int border_px = 5;                  ///< tracks closer than this to the image edge are dropped (px)
  double ransac_threshold_px = 1.5;   ///< fundamental-matrix RANSAC threshold (px, in undistorted pixels)
  double ransac_confidence = 0.99;    ///< RANSAC confidence
  int ransac_min_points = 15;         ///< below this many depth-less tracks RANSAC is skipped
  bool use_ins_prediction = true;     ///< predict initial flow from the INS (false: ablation, flow guess = 0)
  bool check_histogram = false;       ///< skip frames whose mean intensity changes by more than the ratio below
  double histogram_change_ratio = 0.1;///< relative change of mean intensity that makes a frame "drastic"
  /// Contrast-limited histogram equalization before tracking (the public IC-GVINS does it). Off by default:
  /// its tile-wise mapping moves with the content and measurably biases LK on rendered frames.
  bool use_clahe = false;
  double clahe_clip_limit = 3.0;      ///< CLAHE clip limit
  int clahe_tile_px = 21;             ///< CLAHE tile grid (tiles per side)

  void validate(const std::string& where = "tracker") const;
};

/// Keyframe selection and triangulation.
struct KeyframeConfig {
  double min_parallax_px = 20.0;          ///< rotation-compensated mean parallax that makes a keyframe (px)
  double max_interval_s = 0.5;            ///< after this long without a keyframe an observation frame (s; x0.95)
  double min_interval_s = 0.08;           ///< no keyframe sooner than this after the last one (s)
  double triangulation_parallax_px = 10.0;///< per-feature parallax needed before triangulation (px)
  double min_depth_m = 1.0;               ///< triangulated depth range in the anchor keyframe (m)
  double max_depth_m = 100.0;             ///< (m)
  /// Reprojection error allowed in every view (px). IC-GVINS uses 1.5 px over two views; checked over every
  /// frame since the anchor (use_all_frames), 1.0 px rejects far more moving-object points for ~9 % fewer
  /// landmarks (measured on the ray-cast corridor, see tests/estimator/frontend_visual_test.cpp).
  double max_reprojection_px = 1.0;
  int max_keyframe_history = 20;          ///< keyframe poses kept for multi-view checks
  /// Triangulate from, and check the reprojection in, every frame that tracked the feature since its anchor
  /// keyframe (not only the keyframes): a point moving along its epipolar lines (a vehicle crossing ahead of a
  /// forward-moving camera) fits two views but not many.
  bool use_all_frames = true;
  int min_triangulation_keyframes = 2;    ///< keyframes (anchor included) that must see a feature first
  /// Triangulate with the poses the back-end optimized (VisualFrontend::correctPoses, after every optimization)
  /// instead of the INS poses recorded at each frame. Unset (the default): the estimator's mode decides
  /// (GinsEstimator::enableCamera): on in vins only, where it keeps the window from starving; with GNSS it made the
  /// camera outvote the fixed RTK solution once (doc/visual_estimator.md, "Starving windows"). Set, every mode
  /// keeps it. config.yaml leaves it out while unset.
  std::optional<bool> use_backend_poses;

  void validate(const std::string& where = "keyframe") const;
};

/// Drift-free refinement of every LK track against the reference patch of its first detection (affine warp +
/// gain/bias, inverse-compositional Gauss-Newton) and appearance monitoring (Shi & Tomasi 1994 dissimilarity);
/// see affine_refiner.h. Disabled: the front-end behaves exactly as without it (ablation).
struct RefineConfig {
  /// LK alone drifts along the image flow by about 0.5 px over a track's life, and the online time offset absorbs
  /// that drift (td +8 ms on ci_camera with an exact 0; doc/visual_estimator.md, "Online calibration"). Enabled
  /// with the patch renewed at keyframes (below), td comes out at +3.6 ms and vins on a route with turns diverges
  /// on 1 of 6 seeds instead of 4. Unset (the default), the estimator's mode decides (GinsEstimator::enableCamera):
  /// on in mode vins, where the drift of LK tracks reads as a scale error that nothing corrects (a 480 m straight of
  /// open_sky_loop_world: RTE 200 m 23 → 8 %, doc/visual_estimator.md "Perfect tracking"); off in gvins, where it
  /// makes ci_darkness worse (doc/visual_frontend.md item 5): ATE median 0.018 → 0.028 m and max 0.032 → 0.074 m
  /// over the stored seeds, even with the noise-aware tests below (0.83 m without them). A front-end built
  /// directly (not by the estimator) leaves it off unless set.
  std::optional<bool> enabled;
  bool on() const { return enabled.value_or(false); }
  int window_px = 15;               ///< template side (px, odd), at full resolution
  int max_iterations = 15;          ///< Gauss-Newton iterations per frame
  /// Convergence: motion of the track position in one update (px); a track whose last update still moves it by
  /// more than 5 epsilon is rejected (no match).
  double epsilon_px = 0.01;
  /// Appearance: maximum sqrt(1 - rho^2), rho = correlation of the reference patch and the aligned patch after
  /// gain/bias (0 = identical; 0.5 = rho 0.87).
  double max_dissimilarity = 0.5;
  double max_shift_px = 2.0;        ///< maximum |refined - LK| translation (px): LK and alignment disagree
  double min_scale = 0.5;           ///< range of sqrt(det A) (template -> current scale)
  double max_scale = 3.0;
  double max_anisotropy = 2.0;      ///< maximum ratio of the singular values of A (shear / squash)
  double min_gain = 0.33;           ///< range of the photometric gain (auto-exposure, lighting)
  double max_gain = 3.0;
  /// Minimum RMS gradient in the weakest direction over the template (gray levels / px); weaker patches get no
  /// template and are tracked by LK alone.
  double min_gradient = 1.0;
  /// With `enabled`: renew every track's reference patch at each keyframe (at its refined position) instead of keeping the patch
  /// of the first detection. The warp from the last keyframe stays small, so fewer tracks fail; a track whose
  /// alignment diverges or degenerates keeps its LK position until the next keyframe renews its patch (only an
  /// appearance change or a jump away from LK drops it). Drift can then grow only by one alignment error per
  /// keyframe, not by one LK error per frame.
  bool renew_at_keyframes = true;
  /// Estimate each frame's pixel noise (image_noise.h) and let the tests see past it: the appearance test
  /// compares the correlation with the best one the two patches' noise allows, and the texture tests count only
  /// the texture above the noise. Without it, in a dark tunnel at full gain (ci_darkness) a quarter of the
  /// correctly aligned tracks fail the appearance test on noise alone and are dropped.
  bool account_for_noise = true;
  /// With account_for_noise: minimum ratio of the template's texture variance to the noise variance; a feature
  /// below it gets no template and is tracked by LK alone.
  double min_snr = 1.0;

  void validate(const std::string& where = "refine") const;
};

/// The whole front-end.
struct FrontendConfig {
  DetectorConfig detector;
  TrackerConfig tracker;
  KeyframeConfig keyframe;
  RefineConfig refine;

  void validate(const std::string& where = "frontend") const;
};

/// Fills a FrontendConfig from a YAML map with optional sub-maps `detector`, `tracker`, `keyframe`, `refine` (keys as the
/// field names above); absent keys keep their defaults, unknown keys and wrong types throw InputError naming
/// `file` and the key path. The result is validated.
FrontendConfig loadFrontendConfig(const YAML::Node& node, const std::string& file);

/// Writes every field (for the `config.yaml` written beside the results).
YAML::Node toYaml(const FrontendConfig& config);

/// The keys of the front-end configuration (paths below its section, "detector.max_features"), bound to `c`: what
/// loadFrontendConfig reads and toYaml writes. The range checks stay in the validate() methods: most of them
/// relate two fields or are not intervals (odd window sizes).
config_fields::Table frontendConfigFields(FrontendConfig& c);

}  // namespace gvins
