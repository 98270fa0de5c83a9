#pragma once
/// Ground truth of the wheeled robot: planar kinematics on the WGS84 ellipsoid (latitude, longitude, heading,
/// travelled distance; plus speed, acceleration, curvature and curvature rate when a driver steers) integrated
/// with SUNDIALS CVODE (Adams, rtol 1e-12), sampled on a fine grid with its exact derivatives, and interpolated
/// (cubic Hermite) at any time. Height, pitch and roll come from the terrain under the four wheels.
/// Everything is exact on the ellipsoid: no flat-Earth step anywhere (see doc/scenario_schema.md, "Truth model").

#include <array>
#include <deque>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gvins/common/earth.h"
#include "gvins/common/gps_time.h"
#include "gvins/simulator/scenario.h"

namespace gvins::sim {

/// The full kinematic state at one instant. b = body (IMU) FRD; n = local NED at the body; e = ECEF;
/// w = local NED at the scenario origin (Earth-fixed).
struct TruthState {
  TimeNs t = 0;                                   ///< GPS time
  double time = 0.0;                              ///< s since the scenario start
  Geodetic geo;                                   ///< rad, rad, m
  Eigen::Vector3d r_e = Eigen::Vector3d::Zero();  ///< ECEF position of the IMU (m)
  Eigen::Vector3d p_w = Eigen::Vector3d::Zero();  ///< position in w (m)
  Eigen::Vector3d v_n = Eigen::Vector3d::Zero();  ///< velocity w.r.t. Earth in n (m/s)
  Eigen::Vector3d v_w = Eigen::Vector3d::Zero();  ///< velocity w.r.t. Earth in w (m/s)
  Eigen::Vector3d v_b = Eigen::Vector3d::Zero();  ///< velocity w.r.t. Earth in b (m/s); y, z = NHC violation
  Eigen::Matrix3d R_n_b = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d R_w_b = Eigen::Matrix3d::Identity();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();         ///< roll, pitch, yaw (rad) of R_n_b
  Eigen::Vector3d omega_eb_b = Eigen::Vector3d::Zero();  ///< body rate w.r.t. Earth (rad/s), b
  Eigen::Vector3d omega_ib_b = Eigen::Vector3d::Zero();  ///< body rate w.r.t. inertial (rad/s), b
  Eigen::Vector3d f_b = Eigen::Vector3d::Zero();         ///< specific force (m/s^2), b (only with derivatives)
  Eigen::Vector3d a_w = Eigen::Vector3d::Zero();         ///< acceleration w.r.t. Earth in w (m/s^2) (derivatives)
  Eigen::Vector3d alpha_b = Eigen::Vector3d::Zero();     ///< angular acceleration dω_eb^b/dt (rad/s^2) (derivatives)
  /// Integrand of the velocity increment: ω_eb^b × v^b + R_b_n (2 ω_ie^n × v^n − g^n) (m/s^2); the specific force
  /// is d(v^b)/dt plus this, so ∫ f_b dt = [v^b] + ∫ this dt needs no acceleration.
  Eigen::Vector3d dvel_integrand = Eigen::Vector3d::Zero();
  double s = 0.0;      ///< horizontal distance travelled (m)
  double speed = 0.0;  ///< horizontal speed (m/s)
  Eigen::Quaterniond q_w_b() const { return Eigen::Quaterniond(R_w_b); }
};

/// How the truth keeps its grid (doc/memory.md, "Studies of long logs").
enum class TruthStorage {
  kWhole,     ///< every grid sample (128 bytes per 5 ms: 2.2 GB a day): any time, in any order
  /// A window of the grid that moves forward: the route is integrated once to learn its end, length and
  /// breakpoints, then again as times are asked for, keeping the last kStreamedWindowS seconds before the latest
  /// time asked. The same numbers as kWhole, bit for bit (the same integration, step by step); a time older than
  /// the window is a logic error. For one forward pass (the streamed simulation), not for random access.
  kStreamed,
};

/// How far back (s) a streamed truth answers behind the latest time asked, by default (its memory: 128 bytes per
/// 5 ms, 3 MB). The streamed simulation asks a few samples behind its newest record (the GNSS fixes are placed when
/// read, not when their epoch is drawn) and the streaming scorer at the newest output and node: seconds.
inline constexpr double kStreamedWindowS = 120.0;

/// The ground-truth trajectory of a scenario.
class TruthTrajectory {
 public:
  /// Integrates the whole route. Throws InputError for undrivable routes or a missing replay file.
  /// `progress` (optional) is called with the fraction done.
  explicit TruthTrajectory(const Scenario& scenario, void (*progress)(double, void*) = nullptr,
                           void* progress_user = nullptr, TruthStorage storage = TruthStorage::kWhole,
                           double window_s = kStreamedWindowS);
  ~TruthTrajectory();
  TruthTrajectory(const TruthTrajectory&) = delete;
  TruthTrajectory& operator=(const TruthTrajectory&) = delete;

  /// Duration (s) from the scenario start; start and end GPS times.
  double duration() const { return duration_; }
  TimeNs startTime() const { return start_time_; }
  TimeNs endTime() const;
  const LocalFrame& frame() const { return frame_; }
  /// How the grid is kept, and (kStreamed) how far back (s) it answers behind the latest time asked.
  TruthStorage storage() const { return storage_; }
  double windowS() const { return window_s_; }

  /// State at a time (s since start, clamped to [0, duration]). `derivatives` adds a_w, alpha_b and f_b by
  /// central differences of the dense output (5e-6 s step: truncation ~1e-9 relative at speed bumps, round-off ~1e-10
  /// m/s^2).
  TruthState at(double time, bool derivatives = false) const;
  TruthState atTime(TimeNs t, bool derivatives = false) const;

  /// Travelled horizontal distance (m) at the end.
  double totalDistance() const;

  /// Times (s since start) strictly inside (t0, t1), ascending, where a derivative of the truth jumps: the nodes of
  /// the dense output (the Hermite interpolant is C¹ there), the ends of the planned speed ramps, and the instants
  /// an axle crosses the end of a terrain feature or of a curvature ramp (the profiles are C³ there). Quadrature
  /// panels split at them stay exact (exactImuIncrement).
  std::vector<double> breakpoints(double t0, double t1) const;

  /// Number of CVODE steps taken (diagnostics).
  long cvodeSteps() const { return cvode_steps_; }

  struct Model;       // implementation detail (route inputs, terrain, driver), public for the CVODE callback
  class Integrator;  // the CVODE integration of the grid, one sample at a time

 private:
  TruthState evaluate(double time, const double* y) const;
  void findProfileBreaks();
  std::vector<double> profileDistances() const;
  // Sample k of the grid (kStates values and derivatives); streamed: integrates up to k and forgets old samples.
  const double* gridY(long k) const;
  const double* gridDy(long k) const;
  void advanceTo(long k) const;

  std::unique_ptr<Model> model_;
  LocalFrame frame_;
  TimeNs start_time_ = 0;
  double duration_ = 0.0;
  double grid_dt_ = 0.005;
  long samples_ = 0;            // grid samples of the whole route
  double total_distance_ = 0.0;
  std::vector<double> grid_y_;  // kStates per sample (kWhole)
  std::vector<double> grid_dy_;
  std::vector<double> profile_breaks_;  // ascending, s since start (grid nodes excluded)
  long cvode_steps_ = 0;
  // kStreamed: the second integration and the samples [window_first_, window_first_ + size) it produced so far.
  TruthStorage storage_ = TruthStorage::kWhole;
  mutable std::unique_ptr<Integrator> stream_;
  mutable std::deque<std::array<double, 8>> window_y_, window_dy_;
  mutable long window_first_ = 0;
  double window_s_ = kStreamedWindowS;
};

}  // namespace gvins::sim
