// A generated world (`world:`) in a streamed simulation (doc/memory.md; doc/world_generator.md, "The route from a
// streamed truth"): its canopy windows and its ground are made from truths walked forward once, with the numbers
// the random-access searches of a whole truth give, so a streamed simulation of a world yields the whole one's
// records, GNSS degradation and world files. Scenario: scenarios/ci_campus_1535_world.yaml cut short (30 m with a
// canopy over 10-30 m, a 3 s stop at the end of it, inside a coarse ground interval; a bump; the turn; 6 m), its
// camera at 320x256 and 1 Hz; and the full ci_campus_1535_world, whose canopy ends at the very distance of its stop
// (the bracket holds the stop), ci_open_sky_world and ci_wuhan_world (a replay route).
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include "gvins/common/error.h"
#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/render/gl_context.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "gvins/simulator/truth_trajectory.h"
#include "gvins/simulator/world/route_distance.h"
#include "gvins/simulator/world/route_ground.h"
#include "gvins/simulator/world/world_generator.h"
#include "../scenario/require_gl.h"
#include "camera_stream_comparison.h"
#include "short_camera_scenario.h"

namespace gvins::sim {
namespace {

namespace fs = std::filesystem;

constexpr double kStopAtM = 30.0;  // where the short route stops, and the canopy ends

Scenario shortWorldScenario() {
  YAML::Node n = YAML::LoadFile(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_campus_1535_world.yaml");
  n["name"] = "ci_campus_1535_world_short";
  n["route"]["static_start_s"] = 10;
  n["route"]["static_end_s"] = 1;
  n["route"]["segments"][0]["length_m"] = kStopAtM;
  n["route"]["segments"][0]["speed_mps"] = 1.5;
  n["route"]["segments"][1]["duration_s"] = 3;
  n["route"]["segments"][3]["length_m"] = 6;
  n["world"]["environments"][0]["to_m"] = 10;
  n["world"]["environments"][1]["from_m"] = 10;
  n["world"]["environments"][1]["to_m"] = kStopAtM;
  n["world"]["environments"][2]["from_m"] = kStopAtM;
  n["world"]["environments"][2]["to_m"] = 48;
  test::useSmallTestCamera(n["sensors"]["camera"]);
  n["sensors"]["camera"]["rate_hz"] = 1;
  YAML::Emitter e;
  e << n;
  return parseScenario(e.c_str(), "ci_campus_1535_world_short.yaml", GVINS_SOURCE_DIR);
}

using test::sameBits;

// The random-access search the world generator used before (a bisection of s(t) over [0, duration] to 1 µs).
double randomAccessTimeAtDistance(const TruthTrajectory& truth, double s) {
  double lo = 0.0, hi = truth.duration();
  if (truth.at(hi).s < s) return hi;
  while (hi - lo > 1e-6) {
    const double t = 0.5 * (lo + hi);
    (truth.at(t).s < s ? lo : hi) = t;
  }
  return hi;
}

bool sameStations(const world::RouteGround& a, const world::RouteGround& b) {
  if (a.stations().size() != b.stations().size()) return false;
  for (size_t k = 0; k < a.stations().size(); ++k) {
    const world::GroundStation &x = a.stations()[k], &y = b.stations()[k];
    if (!(sameBits(x.s, y.s) && sameBits(x.time, y.time) && sameBits(x.lat, y.lat) && sameBits(x.lon, y.lon) &&
          sameBits(x.heading, y.heading) && sameBits(x.z_left, y.z_left) && sameBits(x.z_right, y.z_right))) {
      return false;
    }
  }
  return true;
}

std::string fileBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Every file under `dir` (relative path) with its bytes, in path order.
std::vector<std::pair<std::string, std::string>> folderFiles(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out.emplace_back(fs::relative(e.path(), dir).string(), fileBytes(e.path()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

fs::path freshDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("gvins_streamed_world_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}


class StreamedWorld : public ::testing::TestWithParam<const char*> {
 protected:
  Scenario load() const {
    const std::string name = GetParam();
    if (name == "short") return shortWorldScenario();
    return loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/" + name + ".yaml", GVINS_SOURCE_DIR);
  }
};

TEST_P(StreamedWorld, TimesAtDistancesAreTheRandomAccessBisection) {
  // One forward walk gives the bits of the bisection over [0, duration], from a whole truth and from a streamed one
  // with a 1 s window; at distances all along the route, before its start, beyond its end, and at the stop (where
  // s(t) stays put: its first instant) and the world's stretch ends.
  const Scenario sc = load();
  const TruthTrajectory whole(sc);
  std::vector<double> distances{-1.0, 0.0, whole.totalDistance(), whole.totalDistance() + 1.0};
  for (double s = 0.01; s < whole.totalDistance(); s += 0.37) distances.push_back(s);
  for (const WorldEnvironment& e : sc.world.environments) distances.insert(distances.end(), {e.from, e.to});
  // The truth's own distances every 0.5 s: the exact s of each stop and of the static start and end among them.
  for (double t = 0.0; t < whole.duration(); t += 0.5) distances.push_back(whole.at(t).s);
  std::vector<double> reference;
  for (double s : distances) reference.push_back(randomAccessTimeAtDistance(whole, s));
  const std::vector<double> from_whole = world::timesAtDistances(whole, distances);
  // The streamed truth keeps the brackets (from the table of a first walk): a table step, or a stop at the distance.
  const world::RouteDistanceTable table(TruthTrajectory(sc, nullptr, nullptr, TruthStorage::kStreamed, 1.0));
  const TruthTrajectory streamed(sc, nullptr, nullptr, TruthStorage::kStreamed,
                                 world::timesAtDistancesWindow(table, distances));
  const std::vector<double> from_streamed = world::timesAtDistances(streamed, distances);
  ASSERT_EQ(from_whole.size(), distances.size());
  ASSERT_EQ(from_streamed.size(), distances.size());
  for (size_t i = 0; i < distances.size(); ++i) {
    EXPECT_TRUE(sameBits(from_whole[i], reference[i]))
        << "s " << distances[i] << ": " << from_whole[i] << " vs " << reference[i];
    EXPECT_TRUE(sameBits(from_streamed[i], reference[i])) << "s " << distances[i];
  }
}

TEST_P(StreamedWorld, CanopyWindowsAndGroundFromStreamedTruthsAreTheWholeOnes) {
  const Scenario sc = load();
  const TruthTrajectory whole(sc);
  // The canopy windows from a truth of their own (streamed, 1 s window) and from the whole truth.
  const std::vector<GnssDegraded> a = world::canopyWindows(sc, whole);
  const std::vector<GnssDegraded> b = world::canopyWindows(sc);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(sameBits(a[i].start, b[i].start) && sameBits(a[i].length, b[i].length) && a[i].state == b[i].state);
  }
  // The ground: every station, hence the world's cache key.
  const world::RouteGround ground_whole(sc, whole);
  const world::RouteGround ground_streamed = world::routeGroundOf(sc);
  EXPECT_GT(ground_whole.stations().size(), 50u);
  EXPECT_TRUE(sameStations(ground_whole, ground_streamed));
  EXPECT_EQ(world::worldKey(sc, ground_whole).hex(), world::worldKey(sc, ground_streamed).hex());
  const size_t k = ground_whole.stations().size() / 2;
  EXPECT_TRUE(ground_whole.point(k, 0.7, 0.1) == ground_streamed.point(k, 0.7, 0.1));
}

TEST(StreamedWorld, CanopyWindowsHoldAStopLongerThanTheDefaultWindow) {
  // ci_campus_1535_world stops at the very end of its canopy (50 m): made to stop 130 s there, the bracket of that
  // end holds the stop, longer than a streamed truth's default window, and the windows come from a truth with the
  // table's window instead; the same bits as from the whole truth.
  YAML::Node n = YAML::LoadFile(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_campus_1535_world.yaml");
  n["route"]["segments"][1]["duration_s"] = 130;
  YAML::Emitter e;
  e << n;
  const Scenario sc = parseScenario(e.c_str(), "ci_campus_1535_world_long_stop.yaml", GVINS_SOURCE_DIR);
  const world::RouteDistanceTable table(TruthTrajectory(sc, nullptr, nullptr, TruthStorage::kStreamed, 1.0));
  EXPECT_GT(world::timesAtDistancesWindow(table, {20.0, 50.0}), kStreamedWindowS);
  std::vector<double> unused;
  EXPECT_FALSE(world::tryTimesAtDistances(TruthTrajectory(sc, nullptr, nullptr, TruthStorage::kStreamed), {20.0, 50.0},
                                          &unused));
  const TruthTrajectory whole(sc);
  const std::vector<GnssDegraded> a = world::canopyWindows(sc, whole);
  const std::vector<GnssDegraded> b = world::canopyWindows(sc);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_TRUE(sameBits(a[0].start, b[0].start) && sameBits(a[0].length, b[0].length));
  EXPECT_TRUE(sameBits(a[0].start, randomAccessTimeAtDistance(whole, 20.0)));
  EXPECT_TRUE(sameBits(a[0].length, randomAccessTimeAtDistance(whole, 50.0) - a[0].start));
  EXPECT_GT(a[0].length, 100.0);  // the end lies inside the stop, as the random-access bisection put it
}

INSTANTIATE_TEST_SUITE_P(Scenarios, StreamedWorld,
                         ::testing::Values("short", "ci_campus_1535_world", "ci_open_sky_world", "ci_wuhan_world"));

TEST(StreamedWorld, TheRefinementWindowHoldsAStopInsideACoarseInterval) {
  // The short route stops 3 s at 30 m, inside a coarse interval of its ground (spaced total / n, not at 30 m): the
  // refinement asks stations on both sides of the stop, so the streamed truth it walks keeps the stop.
  const Scenario sc = shortWorldScenario();
  const TruthTrajectory probe(sc, nullptr, nullptr, TruthStorage::kStreamed, 1.0);
  const world::RouteDistanceTable table(probe);
  // The stop, with the slowing down to it and the speeding up from it inside the interval (about a metre each way
  // at 0.5 m/s², 0.5 m/s³); a route without a stop needs the time of its slowest metre (the start from rest).
  EXPECT_GT(world::RouteGround::windowNeeded(sc, table), 3.0 + 2.0);
  EXPECT_LT(world::RouteGround::windowNeeded(sc, table), 3.0 + 8.0);
  const Scenario open_sky =
      loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_open_sky_world.yaml", GVINS_SOURCE_DIR);
  const world::RouteDistanceTable open_table(TruthTrajectory(open_sky, nullptr, nullptr, TruthStorage::kStreamed, 1.0));
  EXPECT_LT(world::RouteGround::windowNeeded(open_sky, open_table), 5.0);
  const TruthTrajectory whole(sc);
  const world::RouteGround ground(sc, whole);
  const size_t at_stop = ground.indexAt(kStopAtM);
  ASSERT_GT(at_stop + 1, 0u);
  ASSERT_LT(at_stop + 1, ground.stations().size());
  EXPECT_GT(ground.stations()[at_stop + 1].time - ground.stations()[at_stop].time, 3.0);
}

TEST(StreamedWorld, StreamedSimulationGivesTheWholeOnesRecordsAndWorld) {
  // A streamed simulation with a 1 s truth window: the canopy's GNSS degradation windows, every record and every
  // frame (pixels and pose), and the world (the same cache folder; generated again into another cache, the same
  // files byte for byte) are the whole simulation's.
  GVINS_REQUIRE_GL();
  const fs::path cache = freshDir("cache"), other = freshDir("other");
  ::setenv("GVINS_WORLD_CACHE", cache.c_str(), 1);
  const Simulator whole(shortWorldScenario());
  const Simulator streamed(shortWorldScenario(), {}, SimulatorStorage::kStreamed, 1.0);
  EXPECT_TRUE(streamed.data().imu.empty());
  const std::vector<GnssDegraded>& da = whole.scenario().gnss.degraded;
  const std::vector<GnssDegraded>& db = streamed.scenario().gnss.degraded;
  ASSERT_EQ(da.size(), 1u);  // the canopy stretch
  ASSERT_EQ(db.size(), da.size());
  EXPECT_TRUE(sameBits(da[0].start, db[0].start) && sameBits(da[0].length, db[0].length) && da[0].state == db[0].state);
  CameraMeasurementStream a(whole);
  CameraMeasurementStream b(streamed);
  test::StreamCounts n;
  test::expectSameCameraStreams(a, b, &n);
  if (HasFatalFailure()) return;
  const size_t records = n.records, frames = n.frames, fixes = n.fixes, float_fixes = n.float_fixes;
  EXPECT_GT(frames, 20u);
  EXPECT_GT(float_fixes, 3u);  // the canopy made the fix float there
  EXPECT_GT(fixes, float_fixes);
  EXPECT_EQ(records, whole.data().imu.size() + whole.data().gnss.size() + whole.data().odometer.size() + frames);
  // The same world: the streamed simulation, after its stream, finds the whole one's folder; made again from truths
  // of its own into another cache, its files are those bytes.
  const std::string scene_whole = scenarioSceneFile(whole);
  const std::string scene_streamed = scenarioSceneFile(streamed);
  EXPECT_EQ(scene_whole, scene_streamed);
  const world::WorldSummary again =
      world::ensureWorld(streamed.scenario(), world::routeGroundOf(streamed.scenario()), other.string());
  EXPECT_FALSE(again.from_cache);
  EXPECT_EQ(fs::path(again.scene_file).parent_path().filename(), fs::path(scene_whole).parent_path().filename());
  const auto files_whole = folderFiles(fs::path(scene_whole).parent_path());
  const auto files_again = folderFiles(fs::path(again.scene_file).parent_path());
  EXPECT_GT(files_whole.size(), 3u);
  EXPECT_TRUE(files_whole == files_again);
  ::unsetenv("GVINS_WORLD_CACHE");
  fs::remove_all(cache);
  fs::remove_all(other);
}

}  // namespace
}  // namespace gvins::sim
