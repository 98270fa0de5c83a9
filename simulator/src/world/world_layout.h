#pragma once
// Placement of a generated world's field and objects around the route (world_generator.h): the field height under
// any point, the clear corridor test (every footprint point at least clear_corridor from every route point) and the
// objects of each environment type.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gvins/simulator/scenario.h"
#include "gvins/simulator/world/route_ground.h"
#include "gvins/simulator/world/scene_builder.h"

namespace gvins::sim::world {

class WorldLayout {
 public:
  WorldLayout(const RouteGround& ground, const WorldConfig& config, double field_drop);

  /// The field: a height field over the route's bounding box plus the margin, `field_drop` m below the slope-only
  /// terrain of the nearest route point, on the ellipsoid.
  void addField(MeshPart& part) const;
  /// The objects of one environment stretch; light zones (scene-file YAML lines) appended to `zones`.
  void addEnvironment(const WorldEnvironment& env, Builder& b, MovingList& moving, std::string* zones);
  /// Sparse distant trees along the stretches no environment covers (the `open` type).
  void addOpenStretches(Builder& b);

  /// Field height (scene z, m, down) at a horizontal scene position (bilinear in the field grid).
  double groundZ(const Eigen::Vector2d& xy) const;
  /// Distance (m, horizontal) from `xy` to the nearest route point, exact below `reach` (farther: may be larger).
  double routeDistance(const Eigen::Vector2d& xy, double reach) const;

 private:
  struct Slot {  // a position beside the route
    Eigen::Vector2d xy, forward;
    double z = 0.0;  // field height there
  };
  Slot slot(double s, double u) const;
  // An oriented box at slot `p` (half length along forward, half depth across, height up from the ground, sunk
  // `sink` m into it; a negative sink lifts it off the ground). Not added (false) when its footprint enters the
  // corridor. `bottom`: with its underside (ceilings, lamps: seen from below).
  bool box(MeshPart& part, const Slot& p, double half_length, double half_depth, double height, double uv_per_m,
           double sink = 0.3, bool check = true, bool bottom = false);
  // The light zones of a tunnel along its centre line (scene-file YAML lines): a chain of segment zones.
  static std::string tunnelLightZones(const std::vector<Slot>& centre, double half_width, double ceiling);
  bool clearRect(const Slot& p, double half_length, double half_depth) const;
  bool clearCircle(const Eigen::Vector2d& c, double r) const;
  void treeAt(Builder& b, double s, double u, double height);

  const RouteGround& g_;
  WorldConfig config_;
  double field_drop_;
  std::vector<Eigen::Vector2d> route_;  // centre points every <= 0.25 m
  std::map<std::pair<int, int>, std::vector<size_t>> cells_;
  double x0_ = 0, y0_ = 0;
  int nx_ = 1, ny_ = 1;
  double cell_ = 4.0;
  std::vector<double> field_z_;  // (nx+1) x (ny+1)
  std::vector<std::pair<double, double>> covered_;  // environment stretches
};

/// A car (4.4 x 1.8 x 1.5 m, forward +x, origin on the ground) as car.gltf in `dir`, for the moving cars.
void writeCarMesh(const std::filesystem::path& dir, uint64_t seed);

}  // namespace gvins::sim::world
