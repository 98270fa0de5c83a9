#include "gvins/simulator/world/world_generator.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <unistd.h>

#include <Eigen/Geometry>

#include "gvins/common/error.h"
#include "gvins/simulator/world/scene_builder.h"
#include "gvins/simulator/world/textures.h"
#include "world_layout.h"

namespace gvins::sim::world {

using V3 = Eigen::Vector3d;
using V2 = Eigen::Vector2d;
using Env = WorldEnvironment::Type;

namespace {

std::string num(double v) {
  char b[48];
  std::snprintf(b, sizeof(b), "%.2f", v);
  return b;
}

// The road ribbon: a strip across [-R, R] per station with vertices at the wheel tracks (u = ±track/2, where the
// terrain is exact) and the road edges, plus curbs down to the field. Segments over a bump or pothole go to `paint`
// (striped, so the feature is seen before the wheels reach it).
void addRoad(const RouteGround& g, double road_width, double curb_drop, MeshPart& road, MeshPart& paint,
             MeshPart& curb) {
  const double R = road_width / 2.0, half = g.scenario().vehicle.track / 2.0;
  const double us[4] = {-R, -half, half, R};
  const size_t n = g.stations().size();
  std::vector<std::array<V3, 4>> p(n), normals(n);
  for (size_t k = 0; k < n; ++k) {
    for (int i = 0; i < 4; ++i) p[k][static_cast<size_t>(i)] = g.point(k, us[i]);
  }
  for (size_t k = 0; k < n; ++k) {
    const size_t ka = k == 0 ? 0 : k - 1, kb = std::min(k + 1, n - 1);
    const V3 along = 0.5 * (p[kb][1] + p[kb][2]) - 0.5 * (p[ka][1] + p[ka][2]);
    for (size_t i = 0; i < 4; ++i) {
      const V3 across = p[k][std::min<size_t>(i + 1, 3)] - p[k][i == 0 ? 0 : i - 1];
      const V3 normal = along.cross(across);  // forward x right = down in NED: the upward normal is its negative
      normals[k][i] = normal.norm() > 0 ? V3(-normal.normalized()) : V3(0, 0, -1);
    }
  }
  auto painted = [&](double s) {
    for (const TerrainFeature& f : g.scenario().terrain.features) {
      if (f.kind != TerrainFeature::Kind::kSlope && s > f.at && s < f.at + f.length) return true;
    }
    return false;
  };
  for (size_t k = 1; k < n; ++k) {
    MeshPart& part = painted(0.5 * (g.stations()[k - 1].s + g.stations()[k].s)) ? paint : road;
    const auto base = static_cast<uint32_t>(part.positions.size());
    for (size_t kk : {k - 1, k}) {
      for (size_t i = 0; i < 4; ++i) {
        part.positions.push_back(p[kk][i].cast<float>());
        part.normals.push_back(normals[kk][i].cast<float>());
        part.uvs.emplace_back(static_cast<float>((us[i] + R) / (2 * R)),
                              static_cast<float>(g.stations()[kk].s / road_width));
      }
    }
    for (uint32_t i = 0; i < 3; ++i) {
      part.indices.insert(part.indices.end(), {base + i, base + 4 + i, base + 5 + i, base + i, base + 5 + i, base + i + 1});
    }
  }
  // Curbs: vertical faces from each road edge down to below the field.
  for (double side : {-1.0, 1.0}) {
    const auto base = static_cast<uint32_t>(curb.positions.size());
    for (size_t k = 0; k < n; ++k) {
      const V2 r = g.right(k);
      const V3 normal(side * r.x(), side * r.y(), 0.0);
      for (double drop : {0.0, curb_drop}) {
        curb.positions.push_back(g.point(k, side * R, drop).cast<float>());
        curb.normals.push_back(normal.cast<float>());
        curb.uvs.emplace_back(static_cast<float>(g.stations()[k].s / 2.0), static_cast<float>(drop));
      }
      if (k > 0) {
        const auto a = base + static_cast<uint32_t>(2 * (k - 1)), b = base + static_cast<uint32_t>(2 * k);
        curb.indices.insert(curb.indices.end(), {a, b, b + 1, a, b + 1, a + 1});
      }
    }
  }
}

}  // namespace

render::RenderKey worldKey(const Scenario& sc, const RouteGround& ground) {
  render::KeyHasher h;
  h.text(kWorldGeneratorVersion);
  const WorldConfig& w = sc.world;
  h.value(w.clear_corridor);
  h.value(w.road_width);
  h.value(w.margin);
  h.value(w.field_cell);
  h.value(w.environments.size());
  for (const WorldEnvironment& e : w.environments) {
    h.value(static_cast<int>(e.type));
    h.value(e.from);
    h.value(e.to);
    h.value(e.canopy);
    h.value(static_cast<int>(e.canopy_state));
    h.value(e.density);
  }
  h.value(sc.world_seed);
  h.value(sc.vehicle.track);
  h.value(sc.vehicle.imu_height);
  h.value(sc.origin.lat);
  h.value(sc.origin.lon);
  h.value(sc.origin.h);
  h.value(sc.terrain.features.size());
  for (const TerrainFeature& f : sc.terrain.features) {
    h.value(static_cast<int>(f.kind));
    h.value(static_cast<int>(f.side));
    h.value(f.at);
    h.value(f.length);
    h.value(f.height);
    h.value(f.grade);
    h.value(f.hold);
  }
  h.value(ground.stations().size());
  for (const GroundStation& g : ground.stations()) {
    h.value(g.s);
    h.value(g.lat);
    h.value(g.lon);
    h.value(g.heading);
  }
  return h.key();
}

WorldSummary writeWorld(const RouteGround& g, const std::string& dir_name) {
  const auto start = std::chrono::steady_clock::now();
  const Scenario& sc = g.scenario();
  const WorldConfig& wc = sc.world;
  const std::filesystem::path dir(dir_name);
  const std::string name = sc.name + "_world";
  Builder b(dir, "world", sc.world_seed);
  // Materials of the environment types present, in a fixed order (deterministic file list).
  std::vector<bool> present(6, false);
  for (const WorldEnvironment& e : wc.environments) present[static_cast<size_t>(e.type)] = true;
  present[static_cast<size_t>(Env::kOpen)] = true;
  auto has = [&](Env t) { return present[static_cast<size_t>(t)]; };
  b.material("ground", 1.0, [](RandomStream& r) { return groundTexture(1024, r, 0.5); });
  b.material("road", 1.0, [](RandomStream& r) { return roadTexture(512, r); });
  b.material("bump_paint", 1.0, [](RandomStream& r) { return bumpPaintTexture(256, r); });
  b.material("curb", 1.0, [](RandomStream& r) { return concreteTexture(256, r); });
  b.material("bark", 1.0, [](RandomStream& r) { return barkTexture(128, r); });
  b.material("foliage", 1.0, [](RandomStream& r) { return foliageTexture(256, r); });
  if (has(Env::kPlayground) || has(Env::kCampus)) {
    b.material("crate", 1.0, [](RandomStream& r) { return crateTexture(256, r); });
  }
  if (has(Env::kCampus)) {
    b.material("facade_a", 1.0, [](RandomStream& r) { return facadeTexture(512, 4, 4, 1.0, r); });
    b.material("facade_b", 0.85, [](RandomStream& r) { return facadeTexture(512, 3, 4, 0.7, r); });
    b.material("car_body", 1.0, [](RandomStream& r) { return vehicleTexture(256, r); });
  }
  if (has(Env::kCorridor)) {
    b.material("facade_rep", 1.0, [](RandomStream& r) { return facadeTexture(512, 4, 4, 0.0, r); });
  }
  if (has(Env::kTunnel)) b.material("concrete", 1.0, [](RandomStream& r) { return concreteTexture(512, r); });
  if (has(Env::kTunnel) || has(Env::kCampus)) b.plainMaterial("lamp", 1.0);
  if (has(Env::kTextureless)) b.plainMaterial("wall", 0.6);

  // Ground: the road on the truth's terrain; the field below it (curb_drop covers the deepest pothole).
  // The field (a linear height field of field_cell_m cells) must stay below the road: by the deepest pothole, and
  // by its chord error over a cell diagonal on the slopes' transitions (|h''| <= max S' x grade / transition, with
  // max S' = 35/16 for the septic smoothstep; chord error |h''| d² / 8).
  double deepest = 0.0, curvature = 0.0;
  for (const TerrainFeature& f : sc.terrain.features) {
    if (f.kind == TerrainFeature::Kind::kPothole) deepest = std::max(deepest, f.height);
    if (f.kind == TerrainFeature::Kind::kSlope) curvature = std::max(curvature, 35.0 / 16.0 * std::abs(f.grade) / f.length);
  }
  const double field_drop = 0.06 + deepest + curvature * 2.0 * wc.field_cell * wc.field_cell / 8.0;
  MeshPart paint;  // only written when there is a bump or pothole (an empty mesh is not valid glTF)
  addRoad(g, wc.road_width, field_drop + 0.04, b.part("road"), paint, b.part("curb"));
  if (!paint.indices.empty()) b.part("bump_paint").append(paint);
  WorldLayout layout(g, wc, field_drop);
  layout.addField(b.part("ground"));
  MovingList moving;
  std::string zones;
  for (const WorldEnvironment& e : wc.environments) layout.addEnvironment(e, b, moving, &zones);
  layout.addOpenStretches(b);
  const size_t triangles = b.write("world.gltf", kWorldGeneratorVersion);
  if (has(Env::kCampus)) writeCarMesh(dir, sc.world_seed);
  std::string header = "# Generated by the gvins world generator (" + std::string(kWorldGeneratorVersion) +
                       ", doc/world_generator.md) along the route of " + sc.name + ": " +
                       std::to_string(g.stations().size()) + " ribbon stations over " + num(g.length()) + " m, " +
                       std::to_string(triangles) + " static triangles.\n";
  std::string extra = "sky_radiance: 0.92\nsun: {direction_ned: [0.35, 0.25, 0.9], ambient: 0.45, diffuse: 0.55}\n";
  if (!zones.empty()) extra += "light_zones:\n" + zones;
  writeSceneFile(dir / "scene.yaml", header, "world.gltf", extra, moving, name);
  WorldSummary out;
  out.scene_file = (dir / "scene.yaml").string();
  out.triangles = triangles;
  out.stations = g.stations().size();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::string worldCacheRoot() {
  if (const char* d = std::getenv("GVINS_WORLD_CACHE"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/gvins/worlds";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/gvins/worlds";
  return "/tmp/gvins-worlds";
}

WorldSummary ensureWorld(const Scenario& sc, const TruthTrajectory& truth, const std::string& cache_root) {
  if (!sc.world.enabled) throw InputError(sc.file, 0, "world", "the scenario has no world section");
  return ensureWorld(sc, RouteGround(sc, truth), cache_root);
}

WorldSummary ensureWorld(const Scenario& sc, const RouteGround& ground, const std::string& cache_root) {
  namespace fs = std::filesystem;
  if (!sc.world.enabled) throw InputError(sc.file, 0, "world", "the scenario has no world section");
  const auto start = std::chrono::steady_clock::now();
  const fs::path root(cache_root.empty() ? worldCacheRoot() : cache_root);
  const fs::path dir = root / (sc.name + "-" + worldKey(sc, ground).hex());
  WorldSummary out;
  if (fs::exists(dir / "scene.yaml")) {
    out.scene_file = (dir / "scene.yaml").string();
    out.stations = ground.stations().size();
    out.from_cache = true;
    return out;
  }
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) throw InputError(root.string(), 0, "", "cannot create the world cache folder: " + ec.message());
  const fs::path tmp = root / (dir.filename().string() + ".tmp-" + std::to_string(::getpid()));
  fs::remove_all(tmp, ec);
  out = writeWorld(ground, tmp.string());
  fs::rename(tmp, dir, ec);
  if (ec) {
    // Another process finished the same world first (same bytes): keep its folder.
    fs::remove_all(tmp, ec);
    if (!fs::exists(dir / "scene.yaml")) throw InputError(dir.string(), 0, "", "cannot store the generated world");
  }
  out.scene_file = (dir / "scene.yaml").string();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

double timeAtDistance(const TruthTrajectory& truth, double s) { return timesAtDistances(truth, {s}).front(); }

namespace {
// The campus stretches with a canopy that degrades the fix.
std::vector<const WorldEnvironment*> canopyStretches(const Scenario& sc) {
  std::vector<const WorldEnvironment*> out;
  if (!sc.world.enabled) return out;
  for (const WorldEnvironment& e : sc.world.environments) {
    if (e.type == Env::kCampus && e.canopy && e.canopy_state != GnssFixState::kFixed) out.push_back(&e);
  }
  return out;
}

// The windows of `stretches` from the instants at their ends (from, to of each).
std::vector<GnssDegraded> canopyWindowsAt(const std::vector<const WorldEnvironment*>& stretches,
                                          const std::vector<double>& t) {
  std::vector<GnssDegraded> out;
  for (size_t i = 0; i < stretches.size(); ++i) {
    GnssDegraded d;
    d.start = t[2 * i];
    d.length = t[2 * i + 1] - d.start;
    d.state = stretches[i]->canopy_state;
    if (d.length > 0.0) out.push_back(d);
  }
  return out;
}
}  // namespace

std::vector<GnssDegraded> canopyWindows(const Scenario& sc, const TruthTrajectory& truth) {
  const std::vector<const WorldEnvironment*> stretches = canopyStretches(sc);
  std::vector<double> ends;  // from, to of each stretch: all found in one forward walk
  for (const WorldEnvironment* e : stretches) ends.insert(ends.end(), {e->from, e->to});
  return canopyWindowsAt(stretches, stretches.empty() ? std::vector<double>{} : timesAtDistances(truth, ends));
}

std::vector<GnssDegraded> canopyWindows(const Scenario& sc) {
  const std::vector<const WorldEnvironment*> stretches = canopyStretches(sc);
  if (stretches.empty()) return {};
  // A truth of its own, kept nowhere, whose default window (kStreamedWindowS) holds every bracket but a stop longer
  // than that at a stretch's very end; then the table's walk tells the window and a third truth keeps it.
  std::vector<double> ends;
  for (const WorldEnvironment* e : stretches) ends.insert(ends.end(), {e->from, e->to});
  std::vector<double> times;
  if (!tryTimesAtDistances(TruthTrajectory(sc, nullptr, nullptr, TruthStorage::kStreamed), ends, &times)) {
    const RouteDistanceTable table(TruthTrajectory(sc, nullptr, nullptr, TruthStorage::kStreamed, 1.0));
    times = timesAtDistances(TruthTrajectory(sc, nullptr, nullptr, TruthStorage::kStreamed,
                                             timesAtDistancesWindow(table, ends)),
                             ends);
  }
  return canopyWindowsAt(stretches, times);
}

}  // namespace gvins::sim::world
