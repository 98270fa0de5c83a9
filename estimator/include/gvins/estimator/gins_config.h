#pragma once
/// Configuration of the GNSS/INS estimator (`gvins run --mode gins`): one plain struct with in-class defaults
/// (IC-GVINS / OB_GINS values where they exist, see doc/gins_estimator.md), loaded from YAML in datasheet units,
/// validated. Unknown keys and wrong types are errors naming the file and key path.

#include <optional>
#include <string>

#include <Eigen/Core>

#include <yaml-cpp/yaml.h>

#include "gvins/common/earth.h"
#include "gvins/common/imu_noise_model.h"
#include "gvins/common/io/config_fields.h"
#include "gvins/common/io/sensors_config.h"
#include "gvins/common/rotation.h"
#include "gvins/common/units.h"
#include "gvins/estimator/preintegration.h"
#include "gvins/estimator/visual_config.h"

namespace gvins {

/// Estimator configuration (SI inside; the YAML keys carry their units).
struct GinsConfig {
  /// w-frame origin; absent: the first accepted GNSS fix (DESIGN §3). YAML: origin {lat_deg, lon_deg, h_m}.
  std::optional<Geodetic> origin;

  // IMU
  /// Assumed noise (IC-GVINS default; a dataset's sensors.yaml replaces it). Its gyro scale-factor and
  /// misalignment σ (unitless; rad; YAML imu_noise.gyro_scale_ppm, imu_noise.gyro_misalignment_deg; 0 by
  /// default, as IC-GVINS) are used in one of two ways, by estimate_gyro_errors.
  ImuNoiseModel imu_noise = ImuNoiseModel::fromDatasheet(0.1, 0.1, 50.0, 50.0, 1.0);
  /// true: the gyro scale factors and misalignments are estimated, as one constant 3×3 matrix K for the whole run
  /// (a window block with the prior σ above: scale on the diagonal, misalignment off it; preintegration.h).
  /// false: not modelled; each preintegration interval gets their rotation variance (σ_sf² + σ_mis²)·|θ|² (θ: the
  /// interval's rotation), isotropic, which keeps a single turn from making the attitude over-confident but
  /// treats the error of consecutive intervals as independent while a scale error adds up over a turn. YAML:
  /// imu_noise.estimate_gyro_errors.
  bool estimate_gyro_errors = false;
  double imu_rate_hz = 200.0;          ///< nominal IMU rate (Hz), for gap detection
  bool earth_rotation = true;          ///< Earth rotation in INS and preintegration

  // Window and solver
  int window_size = 30;                ///< time nodes (1 s each) kept in the window (OB_GINS: 30)
  int first_pass_iterations = 5;       ///< LM iterations before the chi-square test (OB_GINS: 20/4)
  int second_pass_iterations = 15;     ///< LM iterations after it
  bool chi2_enabled = true;            ///< GNSS chi-square test between the two passes
  double chi2_threshold = 7.815;       ///< 3 DoF, 95 %
  double huber_delta = 1.0;            ///< Huber loss on GNSS in the first pass (whitened units)
  double reintegration_sigmas = 6.0;   ///< re-integrate when a bias moved > this many GM σ from its linearization
  /// First-Estimate Jacobians (first_estimate_factor.h): every factor's Jacobian with respect to a block the
  /// marginalization prior keeps is taken at the value the block had when it entered the prior. Off by default:
  /// in mode vins it changed neither the consistency (ci_camera position ANEES 1.49 with, 1.52 without) nor the
  /// accuracy beyond the seed-to-seed spread (open_sky_loop_world ATE 7.2 / 11.6 m with, 11.7 / 8.1 m without,
  /// seeds 1 / 2), for 80 % more CPU per optimization (23.8 against 13.1 ms median on ci_camera seed 11): every
  /// factor is evaluated twice. YAML window.first_estimate_jacobians.
  bool first_estimate_jacobians = false;

  // GNSS
  bool gnss_enabled = true;            ///< use GNSS fixes (a run on a dataset: on when it has GNSS; YAML gnss.enabled)
  Eigen::Vector3d gnss_lever_b = Eigen::Vector3d::Zero();  ///< antenna in body FRD (m)
  double gnss_max_std_m = 20.0;        ///< reject fixes with any σ above this (m); σ = 0 and NaN always rejected
  double gnss_snap_s = 0.025;          ///< fixes within this of an integer second attach to that node
  double node_latency_s = 0.2;         ///< a node without GNSS is created this long after its second
  /// A second without a fix gets no node when a camera node lies within this of it (s; IC-GVINS: 25 ms): two
  /// nodes milliseconds apart make the marginalization lose the weak directions to rounding (GinsEstimator).
  double node_min_spacing_s = 0.025;
  /// Floor on the reported position σ (m): a smaller σ (a receiver's 1e-10, a denormal) is raised to it before
  /// anything uses it (factor weights, chi-square tests, initialization). 5 mm is below any RTK fix's real
  /// accuracy and keeps the whitened residuals finite. YAML gnss.min_std_m.
  double gnss_min_std_m = 0.005;
  /// Share of each fix's reported variance that varies slowly (correlated over longer than the window: multipath,
  /// atmosphere). The window weighs fixes as white either way; the reported position covariance adds this share
  /// of the newest fix's variance, which the window cannot average down. 0: all white (IC-GVINS). From
  /// sensors.yaml gnss.correlated_variance_fraction; YAML gnss.correlated_variance_fraction.
  double gnss_correlated_variance_fraction = 0.0;
  /// GNSS outlier rejection (doc/gins_estimator.md, "GNSS outliers"): a fix is refused when it fails both the
  /// test against the INS prediction and the test against its two predecessors (consecutiveFixChi2). YAML
  /// gnss.outlier_rejection.
  bool gnss_outlier_rejection = true;
  double gnss_outlier_chi2 = 16.266;   ///< chi-square threshold of both tests (3 DoF, 99.9 %)
  double gnss_outlier_prediction_std_m = 1.0;  ///< σ per axis of the INS prediction one node ahead (m)
  double gnss_outlier_max_accel_m_per_s2 = 5.0;  ///< acceleration bound of the consecutive-fix test (m/s²)

  // Odometer
  /// Use the odometer term of the preintegration (a run on a dataset: on when it has an odometer; YAML
  /// odometer.enabled).
  bool odometer_enabled = false;
  OdometerParams odometer;             ///< lever arm, mounting, noise
  double odometer_scale_prior_std = 0.01;  ///< prior σ of the scale factor (ratio)
  double odometer_scale_random_walk = 1e-4;  ///< scale-factor random walk (1/√s; OB_GINS srw 100 ppm/√Hz)
  double odometer_max_age_s = 0.1;     ///< an odometer speed older than this is not used
  /// A speed beyond this (m/s; YAML odometer.max_speed_m_per_s) is a corrupted record, not used: 70 m/s (252 km/h)
  /// is beyond any wheeled robot or road vehicle this estimator is for. Before, one record of 1e6 m/s drove a
  /// ci_gins run to ATE 5 m.
  double odometer_max_speed = 70.0;

  // Initialization
  double init_min_speed_m_per_s = 0.5; ///< GNSS displacement per second needed for heading
  double init_min_static_s = 0.0;      ///< static time required before initialization (0: moving start allowed)
  /// Heading needs this many consecutive epoch intervals, each faster than init.min_speed_m_per_s and each ending
  /// in a fix consistent with its predecessors (so at least this many + 1 fixes and min_moving_epochs × 0.5 m);
  /// the initial state is computed from the first of them. YAML init.min_moving_epochs.
  int init_min_moving_epochs = 2;
  double zero_velocity_gyro_std = 0.002;   ///< rad/s
  double zero_velocity_accel_std = 0.1;    ///< m/s^2
  /// Prior σ of the GNSS-derived heading beyond what the fixes' σ explains (side slip, the turn within the
  /// interval), combined with it in a root sum of squares (YAML init.heading_std_deg).
  double init_heading_std_rad = 1.0 * kDegToRad;
  /// Start from rest: put the first node at the last static GNSS epoch (zero velocity) so that the window holds
  /// the whole start-up acceleration (heading observability); false: at the epoch that gave the heading.
  bool init_at_last_static = true;
  double init_max_backtrack_s = 10.0;      ///< the static epoch may be at most this long before the heading epoch (s)
  /// Prior σ of the initial accelerometer bias (m/s²; YAML init.accel_bias_std_mgal). 2000 mGal (2 mg) covers an
  /// ADIS16465-class part: its turn-on bias (~0.1 mg) plus the bias its ±0.05° axis misalignment (datasheet) makes
  /// of gravity (0.86 mg), which the bias state absorbs, with a margin of ~2. IC-GVINS uses its 20000 mGal bias
  /// bound here, which lets the start-up acceleration leak into pitch (doc/gins_estimator.md, "Initial accel-bias
  /// prior").
  double init_accel_bias_std_m_per_s2 = 2000.0 * kMilliGal;

  // Zero-velocity updates at stops (not in IC-GVINS; the public OB_GINS has a ZUPT option): a node whose IMU
  // intervals on both sides pass the zero-velocity test, with GNSS (or the odometer) confirming no motion,
  // gets v = 0 and, optionally, no rotation from the previous node.
  bool zupt_enabled = true;              ///< YAML zupt.enabled
  double zupt_velocity_std = 0.01;       ///< m/s (YAML zupt.velocity_std_m_per_s)
  double zupt_still_speed = 0.02;        ///< m/s: GNSS antenna / odometer slower than this = still (YAML zupt.still_speed_m_per_s)
  /// px: with a camera, the features moving less than this (zupt_still_quantile of them, between the frames at the
  /// two ends of a node interval) = still, when GNSS and odometer cannot tell (YAML zupt.still_pixels). 0.5 px is
  /// what 0.02 m/s moves a point 10 m away in 1 s at the edge of a 640-px image (f 400 px), and 3x the tracking
  /// noise of a static view.
  double zupt_still_pixels = 0.5;
  /// Which quantile of the features' displacements is held to zupt_still_pixels (YAML zupt.still_quantile). Not the
  /// median: driving towards distant features (an avenue, a corridor, the horizon) most of them hardly move, so
  /// the median read "still" at 1 m/s while decelerating, and the zero-velocity factor then pulled the estimate back
  /// by 20 cm at a stop (noise-free ci_camera, mode vins, tests/scenario/noise_free_camera_test.cpp). The near
  /// features at the image's edge move most, and 90 % of the features must stand still. In [0.5, 1): the maximum
  /// would let one feature on a passing car veto every stop.
  double zupt_still_quantile = 0.9;
  /// Zero-rotation factor between nodes at rest (YAML zupt.zero_rotation). Off by default: a vehicle creeping to
  /// a stop (a few mm/s, still turning slowly) passes the still test, and a tight zero rotation then moves the
  /// gyro bias (0.16° yaw error on the Wuhan replay with an ideal IMU).
  bool zupt_zero_rotation = false;
  double zupt_rotation_std = 1e-4;       ///< rad over one node interval (YAML zupt.rotation_std_deg)

  // Weak absolute bias bound (IC-GVINS ImuErrorFactor) on the newest node; also the initial gyro-bias prior σ of a
  // moving start.
  double bias_bound_gyro_rad_per_s = 7200.0 * kDegPerHour;  ///< YAML bias_bound.gyro_deg_per_hr
  double bias_bound_accel_m_per_s2 = 20000.0 * kMilliGal;   ///< YAML bias_bound.accel_mgal

  // IMU input checks (YAML imu_checks): what a real log may hold that a sensor cannot have measured.
  /// Measurement range per axis (rad/s, m/s^2): an increment beyond it is a corrupted record, replaced by the held
  /// rates of the last plausible sample and counted. Defaults: 2000 deg/s and 16 g, above the ranges of
  /// ADIS16465-class parts (±2000 deg/s for the -3 gyro option, ±8 g accelerometer) and of most automotive MEMS.
  /// YAML: imu_checks.gyro_range_deg_per_s, imu_checks.accel_range_g.
  double imu_gyro_range = 2000.0 * kDegToRad;
  double imu_accel_range = 16.0 * kStandardGravity;
  /// The sample after a gap covers the gap only when its mean specific force over the gap is at least this (m/s^2;
  /// a ground vehicle's accelerometer always reads about g); otherwise the gap's increments are lost and the sample
  /// holds its own interval. YAML: imu_checks.min_gap_specific_force_m_per_s2.
  double imu_gap_min_specific_force = 2.0;
  /// Longest IMU gap bridged (s); a longer one is not bridged: the estimator re-initializes from GNSS.
  /// YAML: imu_checks.max_gap_s.
  double imu_max_gap_s = 5.0;
  /// σ of what the bridged increments of a lost gap miss (m/s^2, rad/s): the specific force and rate of the vehicle
  /// away from the line through the neighbouring samples. The preintegration across the gap is de-weighted by
  /// them over the lost time. YAML: imu_checks.gap_accel_std_m_per_s2, imu_checks.gap_gyro_std_deg_per_s.
  double imu_gap_accel_std = 2.0;
  double imu_gap_gyro_std = 5.0 * kDegToRad;

  // Re-initialization (YAML reinit) when the estimate disagrees persistently with GNSS: after an optimization
  // the newest fix's residual, whitened with its reported σ, exceeds chi2.threshold × chi2_factor and is longer
  // than min_error_m, for `fixes` consecutive fixes. The window is then dropped and the initializer starts again
  // from GNSS (moving start allowed). A gap longer than imu_checks.max_gap_s also re-initializes.
  // 5 fixes and 1 m: a wrong RTK fix lasting 3 s with a 2 cm σ (ci_degraded) must not restart the estimator,
  // which then starts from those fixes (ATE 0.29 m instead of 0.11 m with 3 fixes and 0.5 m); a real divergence
  // does not end by itself.
  bool reinit_enabled = true;            ///< YAML reinit.enabled
  int reinit_fixes = 5;                  ///< YAML reinit.fixes
  double reinit_chi2_factor = 100.0;     ///< YAML reinit.chi2_factor
  double reinit_min_error_m = 1.0;       ///< YAML reinit.min_error_m

  /// Marginal covariance of the newest pose after each optimization (for consistency checks; costs time).
  /// Not a YAML key: set by tools that evaluate NEES.
  bool compute_covariance = false;
  /// Every reprojection factor of the first pass in OptimizationStats::reprojections, with whether the chi-square
  /// test kept it for the second (for checking against ground truth which wrong observations reach the final
  /// solve). Not a YAML key: set by the tools that measure it.
  bool record_reprojections = false;

  // Camera (modes vins and gvins; the calibration comes from the dataset, see GinsEstimator::enableCamera)
  /// Which sensors are fused. Not a YAML key: `gvins run --mode`, or the scenario's estimator mode.
  EstimatorMode mode = EstimatorMode::kGins;
  VisualConfig visual;                 ///< YAML section `visual`

  // Output
  int output_decimation = 10;          ///< write every N-th IMU-rate INS state (10: 20 Hz at 200 Hz)

  /// Throws InputError naming `source` and the key for values out of range.
  void validate(const std::string& source = "config") const;
};

/// The built-in defaults plus what a dataset says about its sensors (sensors.yaml): IMU rate and assumed noise,
/// the GNSS lever arm, the odometer's lever arms and mounting, the w-frame origin, and which sensors exist (GNSS and
/// odometer are enabled when their section is present). The one place where a dataset's calibration becomes an
/// estimator configuration: `gvins run` (tools::runConfigForDataset) and programs that embed the estimator call it.
GinsConfig ginsConfigFromSensors(const SensorsConfig& sensors);
/// Loads an estimator YAML file over the defaults in `base`. Throws InputError (file, line, key path).
GinsConfig loadGinsConfig(const std::string& path, const GinsConfig& base = {});
/// Parses YAML text; `source` names it in errors.
GinsConfig parseGinsConfig(const std::string& yaml_text, const std::string& source, const GinsConfig& base = {});
/// Reads a YAML map (the estimator section of a larger file) over `base`; errors name `source`, the line and the
/// key path below `section` (e.g. "estimator" gives "estimator.window.size").
GinsConfig ginsConfigFromYaml(const YAML::Node& node, const std::string& source, const GinsConfig& base,
                              const std::string& section);
/// The configuration as YAML in the loader's units (round trip through ginsConfigFromYaml).
YAML::Node toYaml(const GinsConfig& config);
/// YAML text of a configuration in the loader's units (round trip through parseGinsConfig).
std::string ginsConfigToYaml(const GinsConfig& config);

/// The YAML keys of the estimator configuration, bound to `c`: what the loader reads, GinsConfig::validate bounds
/// and the writer writes, so that a key is one row. Not in the table: `origin` (optional as a whole, but needs all
/// three of its keys; read and written by hand beside the table) and the cross-field conditions of validate().
config_fields::Table ginsConfigFields(GinsConfig& c);

}  // namespace gvins
