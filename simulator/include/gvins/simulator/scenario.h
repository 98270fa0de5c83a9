#pragma once
/// Scenario files (scenarios/*.yaml, schema in doc/scenario_schema.md): the route, terrain, vehicle geometry,
/// sensor error profiles, GNSS schedule and faults, seeds and the accuracy the run must reach. Loaded strictly:
/// unknown keys, missing required keys and out-of-range values throw gvins::InputError naming the file, line
/// and key path. All values are converted to SI here, once.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "gvins/common/earth.h"
#include "gvins/common/gps_time.h"
#include "gvins/common/imu_noise_model.h"
#include "gvins/common/measurements.h"
#include "gvins/simulator/clock_artifacts.h"

namespace gvins::sim {

/// One route segment of a `segments` route.
struct RouteSegment {
  enum class Kind { kStraight, kArc, kStop };
  Kind kind = Kind::kStraight;
  double length = 0.0;    ///< straight: length (m)
  double radius = 0.0;    ///< arc: radius (m)
  double angle = 0.0;     ///< arc: heading change (rad), positive = right turn (clockwise seen from above, NED)
  double speed = 0.0;     ///< straight/arc: target forward speed (m/s)
  double duration = 0.0;  ///< stop: time standing still after braking (s)
};

/// Limits applied by the route planner and the driver.
struct RouteLimits {
  double max_accel = 0.5;          ///< m/s^2, longitudinal
  double max_jerk = 0.5;           ///< m/s^3
  double max_yaw_rate = 0.5;       ///< rad/s (arc speed is reduced to respect it)
  double max_yaw_accel = 0.3;      ///< rad/s^2 (sets the curvature transition length)
  double max_lateral_accel = 2.0;  ///< m/s^2 (driver: slows down in curves)
};

/// The route: segments, waypoints with a pure-pursuit driver, or replay of a recorded position track.
/// Speed variation on the straights of a segments route (opt-in; `route.speed_variation`). A driven vehicle never
/// holds its speed exactly, and a monocular camera with an IMU observes the scale only through accelerations: at
/// a constant speed nothing does. Each straight's cruise is split into cycles of `period` s; in each the speed
/// eases (within the route's limits) to vc·(1 ± a) and back, then to vc·(1 ∓ a) and back, with the same transitions
/// and holds, so the cycle adds no distance: segment lengths, curvature along the path and anything placed along
/// it (terrain, the generated world) are unchanged. a is drawn per cycle, uniform in [fraction/2, fraction], with
/// the sign, from the world seed. A real vehicle's speed varies by 7.9 % (median relative standard deviation over
/// the 20 s straight windows of ../shared/data's Wuhan RTK track).
struct RouteSpeedVariation {
  double fraction = 0.0;  ///< largest relative amplitude (0 = off)
  double period = 20.0;   ///< s per cycle (one rise and one fall)
};

struct RouteConfig {
  enum class Kind { kSegments, kWaypoints, kReplay };
  Kind kind = Kind::kSegments;
  double static_start = 20.0;                          ///< s standing still at the start (>= 10)
  double static_end = 5.0;                             ///< s standing still at the end
  double initial_heading = 0.0;                        ///< rad from north (segments, waypoints)
  Eigen::Vector2d start_ne = Eigen::Vector2d::Zero();  ///< segments: start north/east of the origin (m)
  RouteLimits limits;
  std::vector<RouteSegment> segments;         ///< kSegments
  RouteSpeedVariation speed_variation;        ///< kSegments: on the straights
  std::vector<Eigen::Vector2d> waypoints_ne;  ///< kWaypoints: north/east (m) from the origin
  double cruise_speed = 1.5;                  ///< kWaypoints: m/s
  double lookahead_min = 3.0;                 ///< driver lookahead distance floor (m)
  double lookahead_time = 1.0;                ///< driver lookahead = max(min, speed * time) (s)
  std::string replay_file;                    ///< kReplay: i2Nav .pos file, absolute or relative to the repo
  double replay_max_duration = 0.0;           ///< kReplay: s of the recording to use (0 = all)
  double replay_min_spacing = 2.0;            ///< kReplay: waypoint decimation distance (m)
};

/// One terrain feature along the path (a function of travelled distance s), on one or both sides.
struct TerrainFeature {
  enum class Kind { kSlope, kBump, kPothole };
  enum class Side { kBoth, kLeft, kRight };
  Kind kind = Kind::kBump;
  Side side = Side::kBoth;
  double at = 0.0;       ///< m of travelled distance where it starts
  double length = 0.5;   ///< m (bump/pothole length; slope: grade transition length)
  double height = 0.05;  ///< m (bump height or pothole depth, both positive)
  double grade = 0.0;    ///< slope: grade change (rise/run), e.g. 0.05 = 5 %
  double hold = 0.0;     ///< slope: m at the new grade before easing back to 0 (0 = keep the grade)
};

/// Terrain and optional vibration.
struct TerrainConfig {
  std::vector<TerrainFeature> features;
  double vibration_amplitude = 0.0;   ///< m, vertical body vibration (sum of 3 sinusoids) while moving
  double vibration_frequency = 12.0;  ///< Hz, centre frequency
};

/// Vehicle geometry and sensor mounting. Lever arms are in the body (IMU) frame FRD, m.
struct VehicleConfig {
  double wheelbase = 0.6;                                              ///< m (pitch from front/rear contacts)
  double track = 0.5;                                                  ///< m (roll from left/right contacts)
  Eigen::Vector3d antenna_lever_b = Eigen::Vector3d(0.0, 0.0, -0.5);   ///< GNSS antenna phase centre (m)
  Eigen::Vector3d odometer_lever_b = Eigen::Vector3d(-0.3, 0.0, 0.2);  ///< odometer reference point (m)
  /// Height of the IMU centre above the scene's ground at the start (m). Only places the vehicle in a rendered
  /// scene (scene point = w point + (0, 0, -imu_height)); the truth and the other sensors do not use it.
  double imu_height = 0.0;
};

/// IMU error model, per axis, SI units (the scenario keys carry their non-SI units): the noise model an estimator
/// can be told (white noise, bias instability, gyro scale factor and misalignment; shared with sensors.yaml and the
/// estimator) and the error terms it is not told.
struct ImuErrorProfile {
  std::string name = "ideal";
  /// White noise (ARW, VRW), Gauss-Markov bias σ, gyro scale-factor and misalignment σ. noise.bias_corr_time is the
  /// correlation time an estimator is told (sensors.yaml, for the assumed profile); the simulated bias processes use
  /// the per-sensor gyro_bias_gm_tau / accel_bias_gm_tau below.
  ImuNoiseModel noise;
  double gyro_bias_gm_tau = 100.0;   ///< s
  double accel_bias_gm_tau = 100.0;  ///< s
  double gyro_bias_rw = 0.0;         ///< rad/s/√s (rate random walk density)
  double accel_bias_rw = 0.0;        ///< m/s^2/√s
  double gyro_turn_on = 0.0;         ///< rad/s, σ of the constant turn-on bias
  double accel_turn_on = 0.0;        ///< m/s^2
  double accel_scale = 0.0;          ///< σ of the accelerometer scale factor error (unitless, 1e-6 = 1 ppm)
  double accel_misalignment = 0.0;   ///< rad, σ of each off-diagonal accelerometer axis misalignment
  double gyro_quantum = 0.0;         ///< rad per count of dθ (0 = none)
  double accel_quantum = 0.0;        ///< m/s per count of dv
  double gyro_g_sensitivity = 0.0;   ///< rad/s per m/s^2, σ of each diagonal term
  double gyro_saturation = 0.0;      ///< rad/s (0 = none)
  double accel_saturation = 0.0;     ///< m/s^2 (0 = none)
};

/// A named profile: adis16465, icm20602, tactical, ideal (see imu_profiles.cpp for the sources).
ImuErrorProfile imuProfile(const std::string& name);

struct ImuConfig {
  double rate = 200.0;         ///< Hz
  ImuErrorProfile truth;       ///< what the simulated sensor does
  ImuErrorProfile assumed;     ///< what sensors.yaml tells the estimator
  bool earth_rotation = true;  ///< false only for diagnostic runs
  ClockArtifacts clock;        ///< real-log artefacts of imu.txt and the in-process stream (off by default)
};

/// GNSS error size for one fix state (NED, m).
struct GnssStateError {
  double white_h = 0.0;  ///< σ horizontal white, per axis (m)
  double white_v = 0.0;  ///< σ vertical white (m)
  double gm_h = 0.0;     ///< σ horizontal Gauss-Markov (m)
  double gm_v = 0.0;     ///< σ vertical Gauss-Markov (m)
  double gm_tau = 60.0;  ///< s
};

/// A time window relative to the scenario start.
struct TimeWindow {
  double start = 0.0;   ///< s
  double length = 0.0;  ///< s
};

struct GnssJump {
  double start = 0.0, length = 1.0;                      ///< s
  Eigen::Vector3d offset_ned = Eigen::Vector3d::Zero();  ///< m, added to the true position
  double reported_std = 0.02;                            ///< m, the (wrong, small) σ reported
};

struct GnssDegraded {
  double start = 0.0, length = 0.0;  ///< s
  GnssFixState state = GnssFixState::kFloat;
};

struct GnssConfig {
  bool enabled = true;
  double rate = 1.0;  ///< Hz (1 Hz at integer GPS seconds)
  GnssStateError fixed{0.005, 0.01, 0.005, 0.01, 60.0};
  GnssStateError floating{0.05, 0.1, 0.15, 0.3, 60.0};
  GnssStateError single{0.5, 1.0, 1.0, 2.0, 120.0};
  enum class Reported { kHonest, kOptimistic, kPessimistic };
  Reported reported = Reported::kHonest;
  double reported_factor = 3.0;     ///< optimistic divides, pessimistic multiplies
  std::vector<TimeWindow> outages;  ///< expanded from explicit windows and schedules
  double no_gnss_after = -1.0;      ///< s (< 0 = never)
  std::vector<GnssJump> jumps;
  std::vector<GnssDegraded> degraded;
};

struct OdometerConfig {
  bool enabled = true;
  bool in_imu = false;             ///< true: column 8 of imu.txt, false: odometer.txt
  double rate = 50.0;              ///< Hz (when not in imu.txt)
  double scale_std = 0.01;         ///< σ of the constant scale error (unitless)
  double scale_drift_std = 0.002;  ///< σ of the Gauss-Markov scale drift
  double scale_drift_tau = 600.0;  ///< s
  double white = 0.02;             ///< m/s
  double quantum = 0.001;          ///< m/s (0 = none)
  std::vector<TimeWindow> slips;   ///< windows of wheel slip
  double slip_factor = 0.2;        ///< measured = true * (1 + factor) inside a slip window
};

/// One stretch of a generated world (world_generator.h), by travelled distance.
struct WorldEnvironment {
  /// open: field; playground: rich ground, a mound beside the route, crates and posts; campus: buildings with
  /// window grids, trees (canopy), cars, lamp posts, fences; corridor: narrow repetitive facades; tunnel: dark walls,
  /// ceiling lamps and a light zone; textureless: plain walls.
  enum class Type { kOpen, kPlayground, kCampus, kCorridor, kTunnel, kTextureless };
  Type type = Type::kOpen;
  double from = 0.0;  ///< m of travelled distance where the stretch starts
  double to = 0.0;    ///< m where it ends (> from)
  /// campus: trees over the road's sides whose canopy degrades GNSS to `canopy_state` while the vehicle is in the
  /// stretch (turned into gnss.degraded windows through s(t) by the simulator, recorded in manifest.yaml).
  bool canopy = true;
  GnssFixState canopy_state = GnssFixState::kFloat;
  double density = 1.0;  ///< objects per metre relative to the type's default (0..4)
};

/// A world generated along the route (`world:`, mutually exclusive with `scene:`); doc/world_generator.md.
struct WorldConfig {
  bool enabled = false;
  std::vector<WorldEnvironment> environments;  ///< ascending, non-overlapping; gaps are `open`
  double clear_corridor = 2.5;  ///< m: no object closer than this to any point of the route (horizontal)
  double road_width = 5.0;      ///< m, the road surface with markings following the route
  double margin = 60.0;         ///< m of ground beyond the route's bounding box
  double field_cell = 4.0;      ///< m, grid of the ground away from the road
};

/// The expected accuracy (for the scenario harness; the simulator only carries it).
struct ExpectConfig {
  double ate_position = -1.0;      ///< m, < 0 = not checked
  double ate_attitude = -1.0;      ///< rad
  double max_outage_drift = -1.0;  ///< m
  double rte_percent = -1.0;       ///< % of distance
};

/// A complete scenario.
struct Scenario {
  std::string file;  ///< where it was loaded from
  std::string name;
  std::string description;
  Geodetic origin;         ///< rad, rad, m; the start position of the IMU
  int start_week = 2200;   ///< GPS week
  double start_sow = 0.0;  ///< s, integer recommended
  TimeNs start_time = 0;   ///< derived
  /// Seed of the sensors' random streams (IMU, GNSS, odometer and the IMU clock artefacts):
  /// `seeds.sensors`, else `seeds.scenario`; `--seed N` replaces it. Changing it never changes the truth.
  uint64_t seed = 1;
  /// Seed of the rendered camera's image noise: `seeds.camera`, else `seeds.scenario`; not replaced by `--seed`, so
  /// a Monte Carlo over `--seed` (IMU/GNSS noise) sees the same frames and reuses them from a render cache.
  uint64_t camera_seed = 1;
  /// Render cache folder for this run (not a scenario key: set by `--render-cache DIR` or GVINS_RENDER_CACHE in the
  /// tools); empty = frames are always rendered. render/render_cache.h.
  std::string render_cache;
  /// Seed of the world's random streams (route, terrain, vibration, movers): `seeds.scenario`. A Monte Carlo over
  /// `seed` keeps one truth.
  uint64_t world_seed = 1;
  RouteConfig route;
  TerrainConfig terrain;
  VehicleConfig vehicle;
  ImuConfig imu;
  GnssConfig gnss;
  OdometerConfig odometer;
  ExpectConfig expect;
  /// Extension points for the camera simulator (validated by its own loader, not here). `scene` is the scene
  /// file, resolved against the repo root like the replay file (empty: no scene).
  std::string scene;
  YAML::Node camera;
  /// `world:`: a world generated along the route (instead of `scene`); world_generator.h.
  WorldConfig world;

  /// Line of every key path read from the file ("route.segments[2]", "terrain.features[0].at_m"), for errors found
  /// after loading (a segment too short, a bump beyond the end of the route). Empty for scenarios built in code.
  std::map<std::string, int> key_lines;
  /// The line of `key_path`, else of its nearest enclosing path in key_lines, else 0 (no line).
  int lineOf(const std::string& key_path) const;

  /// A time or distance from the file that must lie inside the route (checked once the route is known).
  struct InsideRoute {
    std::string key_path;
    double value = 0.0;     ///< s since the start, or m of travelled distance
    bool distance = false;  ///< true: m along the route, false: s since the start
  };
  std::vector<InsideRoute> inside_route;
};

/// Throws InputError naming the file, line and key of the first inside_route entry beyond the end of the route
/// (`duration` s, `distance` m travelled): a bump after the last metre or an outage after the last second would
/// otherwise be accepted without a word.
void checkInsideRoute(const Scenario& sc, double duration, double distance);

/// Loads and validates a scenario file. `repo_root` resolves relative replay paths (empty: the file's
/// directory's parent, i.e. the repo when the file lives in scenarios/). Throws InputError.
Scenario loadScenario(const std::string& path, const std::string& repo_root = "");
/// Parses a scenario from YAML text (`file` names it in errors).
Scenario parseScenario(const std::string& yaml_text, const std::string& file, const std::string& repo_root = "");

}  // namespace gvins::sim
