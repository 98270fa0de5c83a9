// The scenario library (doc/scenario_library.md): every scenario says what it stands for (a paper experiment, a
// stress case, the main job, ...), and every one the estimator runs has its bounds in one place, the stored
// distribution scenarios/bounds/NAME.MODE.yaml, measured on the scenario file as it is now, and no expect: numbers
// beside it.
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "gvins/simulator/scenario.h"
#include "gvins/tools/montecarlo/study.h"
#include "gvins/tools/scenario_bounds.h"

namespace gvins::tools {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(GVINS_SOURCE_DIR) / "scenarios";

/// The round-trip fixture drives no estimator: it has no bounds.
bool isFixture(const std::string& stem) { return stem == "roundtrip_10min"; }

TEST(ScenarioLibrary, EveryScenarioSaysWhatItStandsFor) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kScenarios)) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().filename().string());
    const sim::Scenario sc = sim::loadScenario(e.path().string());
    bool says = false;
    for (const char* what : {"paper's experiment", "paper's camera experiments", "paper's Fig.", "Stress case",
                             "Main job", "Real route", "Consistency check", "Test fixture"}) {
      says = says || sc.description.find(what) != std::string::npos;
    }
    EXPECT_TRUE(says) << "description: " << sc.description;
    ++n;
  }
  EXPECT_GE(n, 25);
}

TEST(ScenarioLibrary, EveryScenarioHasCurrentStoredBoundsAndNoExpectBlock) {
  for (const auto& e : fs::directory_iterator(kScenarios)) {
    if (e.path().extension() != ".yaml") continue;
    const std::string stem = e.path().stem().string();
    if (isFixture(stem)) continue;
    SCOPED_TRACE(e.path().filename().string());
    const sim::Scenario sc = sim::loadScenario(e.path().string());
    EXPECT_LT(sc.expect.ate_position, 0.0) << "an expect: block beside the stored bounds";
    EXPECT_LT(sc.expect.ate_attitude, 0.0);
    EXPECT_LT(sc.expect.max_outage_drift, 0.0);
    EXPECT_LT(sc.expect.rte_percent, 0.0);
    // Its default mode: gvins with a camera, else gins (gvins scenario's default).
    const std::string mode = sc.camera.IsDefined() && !sc.camera.IsNull() ? "gvins" : "gins";
    const std::string path = boundsPath(e.path().string(), mode);
    ASSERT_TRUE(fs::exists(path)) << "no stored bounds " << path << " (tools/regenerate_bounds.sh)";
    const StoredBounds b = loadBounds(path);
    EXPECT_EQ(b.scenario_hash, montecarlo::fileContentHash(e.path().string()))
        << "the scenario changed since its bounds were derived: tools/regenerate_bounds.sh";
    EXPECT_EQ(b.scenario, sc.name);
    EXPECT_EQ(b.rule.text(), "max*1.5");
    EXPECT_FALSE(b.bounds.empty());
  }
}

TEST(ScenarioLibrary, EveryBoundsFileBelongsToAScenarioAndLoads) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kScenarios / "bounds")) {
    SCOPED_TRACE(e.path().filename().string());
    const StoredBounds b = loadBounds(e.path().string());
    EXPECT_EQ(e.path().filename().string(), fs::path(b.scenario_file).stem().string() + "." + b.mode + ".yaml");
    EXPECT_TRUE(fs::exists(kScenarios / b.scenario_file));
    ++n;
  }
  EXPECT_GE(n, 25);
}

}  // namespace
}  // namespace gvins::tools
