// The world generator (world_generator.h): the truth's terrain in the ground mesh within 1 mm at the wheel contact
// points, byte-identical output, the cache key, the clear corridor, canopy GNSS windows, refused routes through a
// fixed scene's meshes, and the world section's key errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <unistd.h>

#include "gvins/common/earth.h"
#include "gvins/common/error.h"
#include "gvins/simulator/render/scene.h"
#include "gvins/simulator/simulator.h"
#include "gvins/simulator/truth_trajectory.h"
#include "gvins/simulator/world/route_ground.h"
#include "gvins/simulator/world/world_generator.h"
#include "world_test_scenario.h"

namespace gvins::sim {
namespace {

namespace fs = std::filesystem;
using V3 = Eigen::Vector3d;

// Per process: ctest runs the tests of this file in parallel processes.
fs::path freshDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("gvins_world_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

std::map<std::string, std::string> readTree(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    out[e.path().filename().string()] = std::string(std::istreambuf_iterator<char>(in), {});
  }
  return out;
}

// Möller–Trumbore: distance along the unit ray (o, d) to the triangle, or < 0.
double rayTriangle(const V3& o, const V3& d, const V3& a, const V3& b, const V3& c) {
  const V3 e1 = b - a, e2 = c - a, p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-14) return -1.0;
  const V3 tv = o - a;
  const double u = tv.dot(p) / det;
  if (u < -1e-9 || u > 1 + 1e-9) return -1.0;
  const V3 q = tv.cross(e1);
  const double v = d.dot(q) / det;
  if (v < -1e-9 || u + v > 1 + 1e-9) return -1.0;
  return e2.dot(q) / det;
}

// Static triangles of a loaded scene in the scene frame, hashed by horizontal cell for ray queries.
class TriangleSet {
 public:
  explicit TriangleSet(const render::Scene& scene) {
    for (const render::StaticInstance& inst : scene.statics) {
      for (const render::MeshGeometry& m : inst.model->meshes) {
        for (size_t k = 0; k + 2 < m.indices.size(); k += 3) {
          std::array<V3, 3> t;
          for (int i = 0; i < 3; ++i) t[i] = inst.T_w_m * m.positions[m.indices[k + i]].cast<double>();
          const V3 lo = t[0].cwiseMin(t[1]).cwiseMin(t[2]), hi = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
          for (int x = cell(lo.x()); x <= cell(hi.x()); ++x) {
            for (int y = cell(lo.y()); y <= cell(hi.y()); ++y) cells_[{x, y}].push_back(tris_.size());
          }
          tris_.push_back(t);
        }
      }
    }
  }
  // Nearest hit distance along the ray (o, d) near-vertical, or -1.
  double cast(const V3& o, const V3& d) const {
    const auto it = cells_.find({cell(o.x()), cell(o.y())});
    double best = -1.0;
    if (it == cells_.end()) return best;
    for (size_t i : it->second) {
      const double h = rayTriangle(o, d, tris_[i][0], tris_[i][1], tris_[i][2]);
      if (h >= 0.0 && (best < 0.0 || h < best)) best = h;
    }
    return best;
  }
  size_t size() const { return tris_.size(); }

 private:
  static int cell(double v) { return static_cast<int>(std::floor(v / 2.0)); }
  std::vector<std::array<V3, 3>> tris_;
  std::map<std::pair<int, int>, std::vector<size_t>> cells_;
};

class WorldGeneratorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new Scenario(test::worldScenario());
    truth_ = new TruthTrajectory(*scenario_);
    dir_ = new fs::path(freshDir("a"));
    world::RouteGround ground(*scenario_, *truth_);
    summary_ = new world::WorldSummary(world::writeWorld(ground, dir_->string()));
    scene_ = new render::Scene(render::loadScene(summary_->scene_file));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete scene_;
    delete summary_;
    delete dir_;
    delete truth_;
    delete scenario_;
  }
  static Scenario* scenario_;
  static TruthTrajectory* truth_;
  static fs::path* dir_;
  static world::WorldSummary* summary_;
  static render::Scene* scene_;
};
Scenario* WorldGeneratorTest::scenario_ = nullptr;
TruthTrajectory* WorldGeneratorTest::truth_ = nullptr;
fs::path* WorldGeneratorTest::dir_ = nullptr;
world::WorldSummary* WorldGeneratorTest::summary_ = nullptr;
render::Scene* WorldGeneratorTest::scene_ = nullptr;

// The contact points of the truth's wheel tracks (lateral ∓track/2 of the IMU's path point, at the terrain height of
// that track below the IMU's start height) against a vertical ray through the ground mesh read back from the glTF.
TEST_F(WorldGeneratorTest, GroundMeshHasTheTruthTerrainWithinOneMillimetre) {
  const Scenario& sc = *scenario_;
  const TriangleSet tris(*scene_);
  const double H = sc.vehicle.imu_height, half = sc.vehicle.track / 2.0;
  double worst = 0.0, worst_s = 0.0;
  int rays = 0, on_features = 0;
  for (double t = 0.0; t <= truth_->duration(); t += 0.05) {
    const TruthState st = truth_->at(t);
    double zl, zr;
    world::terrainTrackHeights(sc.terrain, st.s, &zl, &zr);
    const double psi = st.rpy.z();
    const V3 right_n(-std::sin(psi), std::cos(psi), 0.0);
    for (int side = -1; side <= 1; side += 2) {
      const double z = side < 0 ? zl : zr;
      const V3 r_e = geodeticToEcef(Geodetic{st.geo.lat, st.geo.lon, sc.origin.h - H + z}) +
                     rotationEcefFromNed(st.geo.lat, st.geo.lon) * (side * half * right_n);
      const V3 expected = truth_->frame().ecefToLocal(r_e) + V3(0, 0, -H);
      const V3 down = truth_->frame().rotationWFromNed(expected).col(2);
      const double hit = tris.cast(expected - down, down);  // from 1 m above, straight down
      ASSERT_GE(hit, 0.0) << "no ground under the contact point at t = " << t;
      const double err = std::abs(hit - 1.0);
      if (err > worst) {
        worst = err;
        worst_s = st.s;
      }
      ++rays;
      if (std::abs(z) > 1e-3) ++on_features;
    }
  }
  EXPECT_LT(worst, 1e-3) << "worst at s = " << worst_s << " m";
  EXPECT_GT(on_features, 40);  // the bumps, the pothole and the hill were sampled
  // The Earth's curvature mattered: at the end (level again, ~315 m away) the truth lies d²/2R ≈ 8 mm below the
  // tangent plane of w, which a flat ground would have missed by far more than the millimetre.
  const TruthState end = truth_->at(truth_->duration());
  EXPECT_GT(end.p_w.head<2>().norm(), 300.0);
  EXPECT_GT(end.p_w.z(), 0.006);
  std::cout << "world: " << summary_->triangles << " triangles, " << summary_->stations << " stations, "
            << summary_->seconds << " s to generate; terrain checked at " << rays << " contact points, worst "
            << worst * 1e3 << " mm\n";
}

TEST_F(WorldGeneratorTest, SameScenarioGivesTheSameBytes) {
  const fs::path again = freshDir("b");
  world::RouteGround ground(*scenario_, *truth_);
  world::writeWorld(ground, again.string());
  const auto a = readTree(*dir_), b = readTree(again);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(bytes == b.at(name)) << name << " differs";
  }
  EXPECT_TRUE(a.count("world.gltf") && a.count("world.bin") && a.count("scene.yaml") && a.count("car.gltf"));
  // glTF 2.0 JSON (what Blender imports).
  EXPECT_NE(a.at("world.gltf").find("\"asset\":{\"version\":\"2.0\""), std::string::npos);
  fs::remove_all(again);
}

// Object vertices between 0.3 m and the clearance height above the road and within 4 m of the route (walls, trees,
// cars have them): how many, and how many of them are closer to the route than the corridor.
std::pair<size_t, size_t> objectVerticesNearTheRoute(const Scenario& sc, const TruthTrajectory& truth,
                                                     const render::Scene& scene) {
  world::RouteGround ground(sc, truth);
  std::map<std::pair<int, int>, std::vector<V3>> route;  // centre points by 4 m cell
  auto cell = [](const V3& p) {
    return std::make_pair(static_cast<int>(std::floor(p.x() / 4.0)), static_cast<int>(std::floor(p.y() / 4.0)));
  };
  for (size_t k = 0; k < ground.stations().size(); ++k) route[cell(ground.point(k, 0.0))].push_back(ground.point(k, 0.0));
  size_t near = 0, objects = 0;
  for (const render::StaticInstance& inst : scene.statics) {
    for (const render::MeshGeometry& m : inst.model->meshes) {
      for (const Eigen::Vector3f& pf : m.positions) {
        const V3 p = inst.T_w_m * pf.cast<double>();
        double d = 1e300, ground_z = 0.0;
        const auto [cx, cy] = cell(p);
        for (int dx = -1; dx <= 1; ++dx) {
          for (int dy = -1; dy <= 1; ++dy) {
            const auto it = route.find({cx + dx, cy + dy});
            if (it == route.end()) continue;
            for (const V3& r : it->second) {
              const double dd = (r - p).head<2>().squaredNorm();
              if (dd < d) {
                d = dd;
                ground_z = r.z();
              }
            }
          }
        }
        if (d > 16.0) continue;  // farther than a cell: clear
        const double height = ground_z - p.z();  // up from the road
        if (height < 0.3 || height > world::kCorridorClearance) continue;  // ground, curbs, ceilings
        ++objects;
        if (std::sqrt(d) < sc.world.clear_corridor - 0.01) ++near;
      }
    }
  }
  return {objects, near};
}

TEST_F(WorldGeneratorTest, CorridorAroundTheRouteIsClear) {
  // The footprint of the vehicle along the whole truth meets no static triangle (ground and road lie below it).
  EXPECT_NO_THROW(world::checkRouteClear(*scenario_, *truth_, *scene_));
  const auto [objects, near] = objectVerticesNearTheRoute(*scenario_, *truth_, *scene_);
  EXPECT_GT(objects, 100u);
  EXPECT_EQ(near, 0u);
}

TEST(WorldGenerator, CorridorStaysClearWhereAWaypointRouteCrossesItself) {
  // A waypoints route (pure-pursuit driver) through campus all along that crosses its own path three times.
  const std::string yaml =
      "name: crossing\n"
      "origin: {lat_deg: 30.46, lon_deg: 114.47, h_m: 23.0}\n"
      "start_time: {gps_week: 2200, sow_s: 357473}\n"
      "route:\n"
      "  type: waypoints\n"
      "  static_start_s: 10\n"
      "  static_end_s: 2\n"
      "  cruise_speed_mps: 3.0\n"
      "  waypoints_ne_m: [[0, 0], [60, 0], [60, 40], [0, 40], [0, -20], [30, -20], [30, 60]]\n"
      "vehicle: {imu_height_m: 0.3}\n"
      "world:\n"
      "  environments:\n"
      "    - {type: campus, from_m: 0, to_m: 400}\n"
      "sensors:\n"
      "  imu: {rate_hz: 200, truth: {profile: ideal}}\n";
  const Scenario sc = parseScenario(yaml, "crossing.yaml");
  const TruthTrajectory truth(sc);
  const fs::path dir = freshDir("crossing");
  const world::WorldSummary w = world::writeWorld(world::RouteGround(sc, truth), dir.string());
  const render::Scene scene = render::loadScene(w.scene_file);
  EXPECT_NO_THROW(world::checkRouteClear(sc, truth, scene));
  const auto [objects, near] = objectVerticesNearTheRoute(sc, truth, scene);
  EXPECT_GT(objects, 100u);
  EXPECT_EQ(near, 0u);
  fs::remove_all(dir);
}

TEST(WorldGenerator, CacheIsKeyedByTheRouteTerrainAndWorld) {
  const fs::path root = freshDir("cache");
  const Scenario sc = test::worldScenario();
  const TruthTrajectory truth(sc);
  const world::WorldSummary first = world::ensureWorld(sc, truth, root.string());
  EXPECT_FALSE(first.from_cache);
  EXPECT_GT(first.triangles, 0u);
  const world::WorldSummary second = world::ensureWorld(sc, truth, root.string());
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(first.scene_file, second.scene_file);
  // Another bump, another world.
  const Scenario bumped = test::worldScenario("    - {type: bump, at_m: 60, length_m: 0.5, height_m: 0.03}\n");
  const TruthTrajectory bumped_truth(bumped);
  const world::WorldSummary third = world::ensureWorld(bumped, bumped_truth, root.string());
  EXPECT_FALSE(third.from_cache);
  EXPECT_NE(third.scene_file, first.scene_file);
  // A wider corridor too.
  const Scenario wider = test::worldScenario("", "  road_width_m: 4\n");
  const TruthTrajectory wider_truth(wider);
  EXPECT_NE(world::ensureWorld(wider, wider_truth, root.string()).scene_file, first.scene_file);
  fs::remove_all(root);
}

TEST(WorldGenerator, CanopyDegradesGnssWhereTheTreesAre) {
  const Scenario sc = test::worldScenario();
  const TruthTrajectory truth(sc);
  const std::vector<GnssDegraded> w = world::canopyWindows(sc, truth);
  ASSERT_EQ(w.size(), 1u);  // the campus stretch (0..140 m)
  EXPECT_EQ(w[0].state, GnssFixState::kFloat);
  EXPECT_NEAR(truth.at(w[0].start).s, 0.0, 1e-3);
  EXPECT_NEAR(truth.at(w[0].start + w[0].length).s, 140.0, 1e-3);
  EXPECT_LT(truth.at(w[0].start + w[0].length - 0.01).s, 140.0);
  // The simulator applies them to its GNSS.
  const Simulator sim(sc);
  ASSERT_EQ(sim.scenario().gnss.degraded.size(), 1u);
  EXPECT_DOUBLE_EQ(sim.scenario().gnss.degraded[0].start, w[0].start);
  size_t floats = 0, inside = 0;
  for (const GnssFix& f : sim.data().gnss) {
    const double t = static_cast<double>(f.t - truth.startTime()) / kNsPerSecond;
    if (t > w[0].start + 0.5 && t < w[0].start + w[0].length - 0.5) {
      ++inside;
      floats += f.state == GnssFixState::kFloat;
    }
  }
  EXPECT_GT(inside, 10u);
  EXPECT_EQ(floats, inside);
}

TEST(WorldGenerator, RouteThroughAFixedSceneMeshIsRefused) {
  // The corridor scene's west wall stands at y = -4..-3 from x = 0 to 150: drive into it at x = 50.
  const std::string yaml =
      "name: into_the_wall\n"
      "origin: {lat_deg: 30.46, lon_deg: 114.47, h_m: 23.0}\n"
      "start_time: {gps_week: 2200, sow_s: 357473}\n"
      "route:\n"
      "  type: segments\n"
      "  static_start_s: 10\n"
      "  static_end_s: 2\n"
      "  start_ned_m: [50, 0, 0]\n"
      "  initial_heading_deg: -90\n"
      "  segments:\n"
      "    - {type: straight, length_m: 8, speed_mps: 1.0}\n"
      "vehicle: {imu_height_m: 0.3}\n"
      "scene: scenes/corridor_tunnel/scene.yaml\n"
      "sensors:\n"
      "  imu: {rate_hz: 200, truth: {profile: ideal}}\n";
  const Scenario sc = parseScenario(yaml, "into_the_wall.yaml", GVINS_SOURCE_DIR);
  const TruthTrajectory truth(sc);
  const render::Scene scene = render::loadScene(sc.scene);
  try {
    world::checkRouteClear(sc, truth, scene);
    FAIL() << "the route through the wall was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("into_the_wall.yaml:13: scene:"), std::string::npos) << m;
    EXPECT_NE(m.find("corridor_tunnel.gltf"), std::string::npos) << m;
    EXPECT_NE(m.find("t = "), std::string::npos) << m;
    EXPECT_NE(m.find("s = "), std::string::npos) << m;
  }
  // The same scene along its corridor's centre line is accepted.
  const std::string ok = std::string(yaml).replace(yaml.find("[50, 0, 0]"), 10, "[10, 0, 0]").replace(
      yaml.find("-90"), 3, "0  ");
  const Scenario along = parseScenario(ok, "along.yaml", GVINS_SOURCE_DIR);
  const TruthTrajectory along_truth(along);
  EXPECT_NO_THROW(world::checkRouteClear(along, along_truth, scene));
}

TEST(WorldGenerator, EveryShippedFixedSceneScenarioDrivesClearOfItsMeshes) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(GVINS_SOURCE_DIR) / "scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const Scenario sc = loadScenario(e.path().string(), GVINS_SOURCE_DIR);
    if (sc.scene.empty()) continue;
    SCOPED_TRACE(e.path().filename().string());
    const TruthTrajectory truth(sc);
    EXPECT_NO_THROW(world::checkRouteClear(sc, truth, render::loadScene(sc.scene)));
    ++n;
  }
  EXPECT_GE(n, 10);
}

// Every shipped scenario with a world: section (the CI cuts) gives a world the scene loader reads (a short campus
// stretch once left a material without triangles: a glTF mesh without faces, which assimp refuses).
TEST(WorldGenerator, EveryShippedWorldScenarioGivesALoadableWorld) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(GVINS_SOURCE_DIR) / "scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const Scenario sc = loadScenario(e.path().string(), GVINS_SOURCE_DIR);
    if (!sc.world.enabled) continue;
    SCOPED_TRACE(e.path().filename().string());
    const TruthTrajectory truth(sc);
    const fs::path dir = freshDir("shipped_" + sc.name);
    world::RouteGround ground(sc, truth);
    const world::WorldSummary summary = world::writeWorld(ground, dir.string());
    render::Scene scene;
    EXPECT_NO_THROW(scene = render::loadScene(summary.scene_file));
    EXPECT_EQ(scene.triangleCount() > 0, true);
    fs::remove_all(dir);
    ++n;
  }
  EXPECT_GE(n, 5);  // ci_world_camera and the four cuts of the paper routes' worlds
}

// A tunnel through a 90° turn of radius 30 m: its light follows the route. Every point inside it (the walls' inner
// faces, the road, the ceiling, at every 0.25 m, joints of the zone chain included) gets exactly the tunnel's
// factor, and no point beside it (13 m from the centre line, or the turn's centre: inside the bounding box that a
// single axis-aligned zone needed) is darkened at all.
TEST(WorldGenerator, TunnelLightZonesFollowTheRouteThroughATurn) {
  const std::string yaml =
      "name: tunnel_turn\n"
      "origin: {lat_deg: 30.46, lon_deg: 114.47, h_m: 23.0}\n"
      "start_time: {gps_week: 2200, sow_s: 357473}\n"
      "route:\n"
      "  type: segments\n"
      "  static_start_s: 10\n"
      "  static_end_s: 1\n"
      "  limits: {max_accel_mps2: 1.0, max_jerk_mps3: 1.0, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}\n"
      "  segments:\n"
      "    - {type: straight, length_m: 40, speed_mps: 3.0}\n"
      "    - {type: arc, radius_m: 30, angle_deg: 90, speed_mps: 3.0}\n"
      "    - {type: straight, length_m: 40, speed_mps: 3.0}\n"
      "vehicle: {imu_height_m: 0.3}\n"
      "world:\n"
      "  clear_corridor_m: 2.5\n"
      "  environments:\n"
      "    - {type: tunnel, from_m: 20, to_m: 107}\n"
      "sensors:\n"
      "  imu: {rate_hz: 200, truth: {profile: ideal}}\n";
  const Scenario sc = parseScenario(yaml, "tunnel_turn.yaml");
  const TruthTrajectory truth(sc);
  world::RouteGround ground(sc, truth);
  const fs::path dir = freshDir("tunnel_turn");
  const render::Scene scene = render::loadScene(world::writeWorld(ground, dir.string()).scene_file);
  EXPECT_TRUE(scene.light_zones.empty());
  ASSERT_GE(scene.segment_zones.size(), 3u);  // the straights and several chords of the arc
  ASSERT_LE(scene.segment_zones.size(), 17u);
  const double factor = scene.segment_zones[0].factor;
  EXPECT_DOUBLE_EQ(factor, 0.06);
  // Walls stand at u = ±(clear_corridor + 0.2 .. 1.2); the ceiling 5.5 m above the road.
  int inside = 0, beside = 0;
  for (double s = 20.0; s <= 107.0; s += 0.25) {
    const size_t k = ground.indexAt(s);
    for (double u : {-2.7, 0.0, 2.7}) {
      for (double up : {0.0, 5.5}) {
        const V3 p = ground.point(k, u) - V3(0, 0, up);
        EXPECT_NEAR(render::segmentZonesFactor(scene.segment_zones, p), factor, 1e-12) << "s " << s << " u " << u;
        ++inside;
      }
    }
    for (double u : {-13.0, 13.0}) {
      EXPECT_EQ(render::segmentZonesFactor(scene.segment_zones, ground.point(k, u)), 1.0) << "s " << s << " u " << u;
      ++beside;
    }
  }
  EXPECT_GT(inside, 2000);
  EXPECT_GT(beside, 600);
  // The centre of the turn: 30 m from the route, inside the tunnel's bounding box.
  const size_t k0 = ground.indexAt(40.0);
  const V3 centre = ground.point(k0, 30.0);
  EXPECT_EQ(render::segmentZonesFactor(scene.segment_zones, centre), 1.0);
  // The outer corner of the turn (where a sharp corner would be): 30 (sqrt 2 - 1) = 12.4 m from the arc.
  const V3 corner = ground.point(k0, 0.0) + 30.0 * V3(ground.forward(k0).x(), ground.forward(k0).y(), 0.0);
  EXPECT_EQ(render::segmentZonesFactor(scene.segment_zones, corner), 1.0);
  fs::remove_all(dir);
}

std::string errorOf(const std::string& yaml) {
  try {
    parseScenario(yaml, "w.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(WorldGenerator, WorldSectionKeyErrorsNameFileLineAndKey) {
  const std::string base = test::worldScenarioYaml();
  auto with = [&](const std::string& from, const std::string& to) {
    std::string y = base;
    y.replace(y.find(from), from.size(), to);
    return y;
  };
  std::string e = errorOf(with("  clear_corridor_m: 2.5\n", "  clear_corridor_m: 2.5\n  colour: red\n"));
  EXPECT_NE(e.find("w.yaml:24: world.colour: unknown key"), std::string::npos) << e;
  e = errorOf(with("{type: tunnel, from_m: 190", "{type: cave, from_m: 190"));
  EXPECT_NE(e.find("world.environments[1].type"), std::string::npos) << e;
  EXPECT_NE(e.find("expected open, playground"), std::string::npos) << e;
  e = errorOf(with("{type: tunnel, from_m: 190", "{type: tunnel, from_m: 130"));
  EXPECT_NE(e.find("world.environments[1].from_m: overlaps"), std::string::npos) << e;
  e = errorOf(with("to_m: 240}", "to_m: 180}"));
  EXPECT_NE(e.find("world.environments[1].to_m: must be greater"), std::string::npos) << e;
  e = errorOf(with("world:\n", "scene: scenes/campus/scene.yaml\nworld:\n"));
  EXPECT_NE(e.find("world: give either scene"), std::string::npos) << e;
  e = errorOf(with("  clear_corridor_m: 2.5\n", "  clear_corridor_m: 2.5\n  road_width_m: 8\n"));
  EXPECT_NE(e.find("world.road_width_m: half the road"), std::string::npos) << e;
  // An environment beyond the end of the route (~424 m) is named once the route is known.
  const Scenario far = parseScenario(with("from_m: 370, to_m: 410", "from_m: 500, to_m: 510"), "w.yaml");
  try {
    const Simulator sim(far);
    FAIL() << "an environment beyond the route was accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("world.environments[4].from_m"), std::string::npos) << err.what();
  }
}

}  // namespace
}  // namespace gvins::sim
