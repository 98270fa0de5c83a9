#pragma once
/// The ground along a scenario's route, as the truth defines it: stations at travelled distance s (from the
/// TruthTrajectory, so segments, waypoints and replay routes all work) with the wheel-track heights of the truth's
/// terrain, placed on the WGS84 ellipsoid and expressed in the scene frame (w shifted by (0, 0, -imu_height),
/// camera_stream.h sceneFromW). The ground at lateral offset u (m, + right of the heading) of the station at s is
/// the point at geodetic height h0 - imu_height + z(s, u), z = the left track height for u <= -track/2, the right
/// one for u >= +track/2 and linear between them (the truth's left/right wheel tracks run at u = ∓track/2).
/// Stations are spaced finely where the terrain curves or the route turns (chord error of a linear ribbon below
/// 0.3 mm in height and 2 mm sideways) and at most 1 m apart elsewhere. Made from truths walked forward (a whole
/// one, or streamed ones of its own: routeGroundOf), the same stations either way. doc/world_generator.md.

#include <vector>

#include <Eigen/Core>

#include "gvins/simulator/scenario.h"
#include "gvins/simulator/truth_trajectory.h"
#include "gvins/simulator/world/route_distance.h"

namespace gvins::sim::world {

/// Left and right wheel-track heights (m, up) of the truth's terrain at travelled distance s (the same function
/// the truth integrates, route_profile.h). `slopes_only`: only the slope features (the ground away from the road).
void terrainTrackHeights(const TerrainConfig& terrain, double s, double* z_left, double* z_right,
                         bool slopes_only = false);

/// One station of the ribbon.
struct GroundStation {
  double s = 0.0;       ///< m travelled
  double time = 0.0;    ///< s since the start, the first instant the truth reaches s
  double lat = 0.0;     ///< rad, the IMU's horizontal position at s
  double lon = 0.0;     ///< rad
  double heading = 0.0; ///< rad from north
  double z_left = 0.0;  ///< m, left track height of the terrain
  double z_right = 0.0; ///< m
};

class RouteGround {
 public:
  /// Samples the route of a whole `truth` (TruthStorage::kWhole, built from `scenario`): the table walk, then the
  /// refinement walk. Throws InputError when the route does not move.
  RouteGround(const Scenario& scenario, const TruthTrajectory& truth);
  /// Samples the route of `truth` with the s(t) `table` of the same route: `truth` is walked forward once (a
  /// streamed truth must be at its start, with a window of at least windowNeeded(scenario, table)).
  RouteGround(const Scenario& scenario, const RouteDistanceTable& table, const TruthTrajectory& truth);

  /// How far back (s) the refinement asks a truth behind the newest time asked: the longest coarse interval's time
  /// span (a stop inside one counts whole), plus a margin; at least 1 s.
  static double windowNeeded(const Scenario& scenario, const RouteDistanceTable& table);

  const std::vector<GroundStation>& stations() const { return stations_; }
  /// Ground point (scene frame, m) of station `k` at lateral offset u (m, + right), `drop` m below the terrain.
  Eigen::Vector3d point(size_t k, double u, double drop = 0.0) const;
  /// Ground height (scene z, m, down) of geodetic height h0 - imu_height + z at a scene-frame horizontal position
  /// (the Earth's curvature of the tangent-plane w frame included).
  double sceneZ(double x, double y, double z) const;
  /// Horizontal unit vectors of station k in the scene frame: along the heading and to its right.
  Eigen::Vector2d forward(size_t k) const;
  Eigen::Vector2d right(size_t k) const { return Eigen::Vector2d(-forward(k).y(), forward(k).x()); }
  /// The station index at or just before s.
  size_t indexAt(double s) const;
  double length() const { return stations_.back().s; }
  const Scenario& scenario() const { return sc_; }
  /// The w frame of the truth the stations came from.
  const LocalFrame& frame() const { return frame_; }

 private:
  GroundStation station(const TruthTrajectory& truth, double s, double t_lo, double t_hi) const;

  const Scenario& sc_;
  LocalFrame frame_;
  std::vector<GroundStation> stations_;
  std::vector<Eigen::Vector3d> centre_;  // scene-frame centre points (for forward())
  double ground_h_ = 0.0;                // h0 - imu_height
};

/// The ground of `scenario`'s route from truths of its own (TruthStorage::kStreamed, each integrated twice and
/// dropped): a simulation's streamed truth stays at its start. Memory: the table (320 B per second of route) and
/// a truth window of windowNeeded (25.6 kB per second of it), never the route's grid. The stations of
/// RouteGround(scenario, whole truth), bit for bit.
RouteGround routeGroundOf(const Scenario& scenario);

}  // namespace gvins::sim::world
