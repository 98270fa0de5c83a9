#pragma once
/// Worlds generated along a scenario's route (`world:` in the scenario, doc/world_generator.md): the truth's ground
/// (slopes, bumps, potholes per wheel track and the Earth's curvature of the w frame, route_ground.h) as a road
/// ribbon with markings in a wide textured field, and per-stretch environments (open, playground, campus, corridor,
/// tunnel, textureless) whose objects all keep out of a clear corridor around every point of the route.
/// Deterministic: the same scenario gives byte-identical glTF 2.0 + .bin + PNG + scene.yaml. Worlds are generated
/// at first use into a cache folder named by a hash of everything that determines them.

#include <string>
#include <vector>

#include "gvins/simulator/render/render_key.h"
#include "gvins/simulator/render/scene.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/truth_trajectory.h"
#include "gvins/simulator/world/route_distance.h"
#include "gvins/simulator/world/route_ground.h"

namespace gvins::sim::world {

/// Bumped whenever the generator's output changes for the same input (part of the cache key).
inline constexpr const char* kWorldGeneratorVersion = "gvins-world-3";
/// Height (m) above the ground up to which the clear corridor must be free (a tunnel ceiling may be above it).
inline constexpr double kCorridorClearance = 4.5;

/// What a generation produced.
struct WorldSummary {
  std::string scene_file;  ///< the world's scene.yaml
  size_t triangles = 0;    ///< static triangles
  size_t stations = 0;     ///< ribbon stations along the route
  double seconds = 0.0;    ///< generation time (0 when taken from the cache)
  bool from_cache = false;
};

/// The cache key: generator version, world section, world seed, terrain, vehicle track and IMU height, and every
/// ribbon station (the route as the truth drives it, so any change of route, limits, replay file or origin counts).
render::RenderKey worldKey(const Scenario& scenario, const RouteGround& ground);

/// Writes the world of `ground` into `dir` (created; existing files overwritten). Returns what it wrote.
WorldSummary writeWorld(const RouteGround& ground, const std::string& dir);

/// The cache folder: $GVINS_WORLD_CACHE, else $XDG_CACHE_HOME/gvins/worlds, else $HOME/.cache/gvins/worlds.
std::string worldCacheRoot();

/// The scenario's generated world along `ground`, from `cache_root` (empty: worldCacheRoot()) or generated there
/// now (into a temporary folder renamed into place, so concurrent processes never see a partial world). Throws
/// InputError when the scenario has no world section or the cache cannot be written.
WorldSummary ensureWorld(const Scenario& scenario, const RouteGround& ground, const std::string& cache_root = "");
/// The same along RouteGround(scenario, truth), `truth` whole (a streamed simulation: routeGroundOf(scenario)).
WorldSummary ensureWorld(const Scenario& scenario, const TruthTrajectory& truth, const std::string& cache_root = "");

/// GNSS degraded windows (time since start) of the campus stretches with canopy: from the instant the vehicle
/// reaches `from_m` to the instant it reaches `to_m` (timesAtDistances: one forward walk of `truth`, which a
/// streamed truth must start at its beginning, with a window of timesAtDistancesWindow).
std::vector<GnssDegraded> canopyWindows(const Scenario& scenario, const TruthTrajectory& truth);
/// The same from a truth of its own (streamed, integrated twice, with the default window; only when a stop longer
/// than that lies at a stretch's very end, the table's truth and one with timesAtDistancesWindow), made only when
/// there is a canopy stretch: for a streamed simulation, whose own truth must stay at its start.
std::vector<GnssDegraded> canopyWindows(const Scenario& scenario);

/// The first instant (s since the start) the truth has travelled `s` m (the duration if never): timesAtDistances
/// (a walk of the whole route).
double timeAtDistance(const TruthTrajectory& truth, double s);

/// Checks the vehicle's footprint (wheelbase x track, up to kCorridorClearance above the ground) against the
/// static triangles of `scene` along the truth every 0.1 s. Throws InputError naming the scenario file, the `scene`
/// key's line, the time, s, the position and the mesh when the route drives through a mesh.
void checkRouteClear(const Scenario& scenario, const TruthTrajectory& truth, const render::Scene& scene);

}  // namespace gvins::sim::world
