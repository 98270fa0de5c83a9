// CI scenario tests (label "scenario") of the scenario library's stress cases (doc/scenario_library.md): each short
// CI version is simulated (and rendered, for the camera ones) in-process, run through the estimator in its mode and
// scored by the metrics library (tools::runGinsScenario), at a sensor seed outside its stored distribution. The
// bounds are that distribution's (scenarios/bounds/NAME.MODE.yaml: seeds 1..10, worst seed × 1.5), never constants
// here; the stored file must be of the scenario as it is now (stored_bounds.h).
#include <gtest/gtest.h>

#include <string>

#include "gvins/simulator/scenario.h"
#include "gvins/tools/gins_scenario.h"
#include "require_gl.h"
#include "stored_bounds.h"

namespace gvins {
namespace {

/// The sensor seed the tests run: outside the stored distribution's 1..10, so the bound is tested on a fresh draw.
constexpr uint64_t kSeed = 11;

struct StressCase {
  const char* file;   ///< scenarios/FILE
  const char* mode;   ///< gins, or gvins (or vins) for the rendered ones
  const char* what;   ///< the stress it stands for
};

void PrintTo(const StressCase& c, std::ostream* os) { *os << c.file << " (" << c.mode << ")"; }

/// The test name of a case: its file without ".yaml" (the suite names the mode).
std::string caseName(const ::testing::TestParamInfo<StressCase>& i) {
  const std::string n = i.param.file;
  return n.substr(0, n.size() - 5);
}

class StressScenario : public ::testing::TestWithParam<StressCase> {};

TEST_P(StressScenario, MeetsTheBoundsOfItsStoredDistribution) {
  const StressCase& c = GetParam();
  if (std::string(c.mode) != "gins") GVINS_REQUIRE_GL();
  sim::Scenario sc = sim::loadScenario(testing_bounds::scenarioPath(c.file), GVINS_SOURCE_DIR);
  sc.seed = kSeed;
  const tools::GinsSeedFigures f = tools::runGinsScenario(sc, {}, 0.0, std::string(c.mode));
  ASSERT_TRUE(f.run.failure.empty()) << c.what << ": no estimate: " << f.run.failure;
  EXPECT_EQ(f.run.status, GinsStatus::kRunning) << c.what;
  EXPECT_TRUE(f.finite) << c.what;
  testing_bounds::expectWithinStoredBounds(f, c.file, c.mode);
}

INSTANTIATE_TEST_SUITE_P(
    GnssIns, StressScenario,
    ::testing::Values(StressCase{"ci_outage.yaml", "gins", "long outages (periodic 20 s)"},
                      StressCase{"ci_long_outage.yaml", "gins", "long outages (one of 60 s)"},
                      StressCase{"ci_degraded.yaml", "gins", "GNSS degraded, one wrong fix"},
                      StressCase{"ci_wrong_fixes.yaml", "gins", "GNSS wrong fixes"},
                      StressCase{"ci_gins_offgrid.yaml", "gins", "IMU clock jitter, one lost block"},
                      StressCase{"ci_imu_gaps.yaml", "gins", "IMU gaps and clock jitter"},
                      StressCase{"ci_bumps.yaml", "gins", "speed bumps and potholes"}),
    caseName);

INSTANTIATE_TEST_SUITE_P(
    Camera, StressScenario,
    ::testing::Values(StressCase{"ci_darkness.yaml", "gvins", "darkness"},
                      StressCase{"ci_textureless.yaml", "gvins", "textureless walls"},
                      StressCase{"ci_facade.yaml", "gvins", "repetitive facade"},
                      StressCase{"ci_traffic.yaml", "gvins", "heavy traffic"},
                      StressCase{"ci_camera_blackout.yaml", "gvins", "camera blackout"}),
    caseName);

// Camera scenarios on worlds generated along their route (doc/world_generator.md): turns, bumps in the geometry.
// The CI cuts of the paper routes' camera worlds run in mode gvins (CI time; the other vins bounds are checked by
// `gvins scenario --mode vins`), and the exp-2 and exp-1 cuts in mode vins too (WorldVins below).
// ci_campus_2554_world joined in session 13: with the estimator since the marginalization guard's fix, its seeds
// 11..20 all hold the bounds regenerated from seeds 1..10 (before, seeds 11 and 15 missed them;
// doc/scenario_library.md). ci_wuhan_world (the recorded Wuhan track's shipped excerpt on its
// urban world) took 36 s in ctest before the renderer's exact cell culls (doc/camera_pipeline.md "Third round");
// 16 s alone after.
INSTANTIATE_TEST_SUITE_P(
    World, StressScenario,
    ::testing::Values(StressCase{"ci_world_camera.yaml", "gvins", "generated world: a turn, a bump, canopy GNSS"},
                      StressCase{"ci_open_sky_world.yaml", "gvins", "exp-2 cut: playground, a turn, the hill"},
                      StressCase{"ci_campus_1535_world.yaml", "gvins", "exp-3a cut: campus, bump, canopy, stop, turn"},
                      StressCase{"ci_campus_2554_world.yaml", "gvins", "exp-3b cut: campus, stop, turn, canopy over a bump"},
                      StressCase{"ci_corridor_tunnel_world.yaml", "gvins", "exp-1 cut: corridor, turn, tunnel without GNSS"},
                      StressCase{"ci_wuhan_world.yaml", "gvins", "Wuhan replay cut: stop, two turns, canopy GNSS float"}),
    caseName);

// IC-VINS (GNSS for the first 5 s after the initialization only) on the exp-2 cut (open field, a turn, the hill)
// and the exp-1 cut (float GNSS in the corridor, so the heading comes from the first metres; then the turn and the
// dark tunnel): the paper's exp-1 is about exactly this, visual-inertial navigation through degenerate scenes
// without GNSS. Until session 18 a vins run ended its GNSS period at the initialization from rest, and one of 10
// seeds of each went more than 10 m off (no bound was stored); since then none of 20 (exp-1) or 10 (exp-2) does.
INSTANTIATE_TEST_SUITE_P(
    WorldVins, StressScenario,
    ::testing::Values(StressCase{"ci_open_sky_world.yaml", "vins", "exp-2 cut without GNSS after the start"},
                      StressCase{"ci_corridor_tunnel_world.yaml", "vins", "exp-1 cut without GNSS after the start"}),
    caseName);

}  // namespace
}  // namespace gvins
