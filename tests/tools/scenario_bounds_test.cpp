// The stored bounds (tools/scenario_bounds.h): derived from a study's distribution by their rule, written and read
// back exactly, refused when edited by hand or derived from a study with failures, and read by `gvins scenario`
// (the one source of bounds: a scenario with both a bounds file and an expect: block is refused).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../common/scratch_dir.h"
#include "gvins/common/error.h"
#include "gvins/tools/montecarlo/aggregate.h"
#include "gvins/tools/montecarlo/seed_result.h"
#include "gvins/tools/montecarlo/study.h"
#include "gvins/tools/output_files.h"
#include "gvins/tools/scenario_bounds.h"
#include "gvins/tools/subcommands.h"

namespace gvins::tools {
namespace {

namespace fs = std::filesystem;
namespace mc = montecarlo;

/// ci_gins.yaml without its comments, copied to `dir` (so that its bounds file can be placed beside it).
std::string copyScenario(const std::string& dir, const std::string& extra = "") {
  std::ifstream in(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string file = dir + "/ci_gins.yaml";
  writeTextFileAtomically(file, ss.str() + extra);
  return file;
}

/// A finished study of `scenario` in `dir`: seeds 1..n with ate_m = ate[i], are_deg = 0.1 (i + 1) and an outage
/// drift of 1 m, except for seed 2 when `drift_gap` (so that metric is not bounded).
void writeStudy(const std::string& dir, const std::string& scenario, const std::vector<double>& ate,
                mc::SeedStatus status_of_last = mc::SeedStatus::kOk, bool drift_gap = false) {
  fs::create_directories(dir);
  mc::StudySettings s;
  s.scenario = fs::absolute(scenario).string();
  s.scenario_hash = mc::fileContentHash(scenario);
  s.mode = "gins";
  s.first_seed = 1;
  s.last_seed = ate.size();
  s.timeout_s = 100;
  mc::writeStudy(dir, s);
  for (size_t i = 0; i < ate.size(); ++i) {
    mc::SeedResult r;
    r.seed = i + 1;
    r.metrics = {{"ate_m", ate[i]}, {"are_deg", 0.1 * static_cast<double>(i + 1)}};
    if (!(drift_gap && i == 1)) r.metrics["outage_drift_rms_m"] = 1.0;
    if (i + 1 == ate.size()) r.status = status_of_last;
    if (r.status != mc::SeedStatus::kOk) r.reason = "test";
    mc::writeSeedResult(dir, r);
  }
}

TEST(ScenarioBounds, RuleParsesMaxAndP95WithAFactorAboveOne) {
  ASSERT_TRUE(parseBoundsRule("max*1.5"));
  EXPECT_EQ(parseBoundsRule("max*1.5")->statistic, "max");
  EXPECT_EQ(parseBoundsRule("max*1.5")->factor, 1.5);
  EXPECT_EQ(parseBoundsRule("p95*1.2")->statistic, "p95");
  EXPECT_EQ(parseBoundsRule("p95*1.2")->text(), "p95*1.2");
  for (const char* bad : {"max*1", "max*0.9", "mean*2", "max*", "*1.5", "max1.5", "max*1.5x", "max*nan"}) {
    EXPECT_FALSE(parseBoundsRule(bad)) << bad;
  }
}

TEST(ScenarioBounds, PathIsBesideTheScenarioByFileStemAndMode) {
  EXPECT_EQ(boundsPath("/a/scenarios/ci_camera.yaml", "vins"), "/a/scenarios/bounds/ci_camera.vins.yaml");
}

TEST(ScenarioBounds, DerivedFromTheDistributionByTheRuleAndReadBackExactly) {
  const std::string dir = test::freshScratchDir("bounds_derive");
  const std::string scenario = copyScenario(dir);
  writeStudy(dir + "/study", scenario, {0.010, 0.030, 0.020, 0.025}, mc::SeedStatus::kOk, true);
  const mc::StudySummary s = mc::aggregateStudy(dir + "/study");

  const StoredBounds worst = deriveBounds(dir + "/study", s, *parseBoundsRule("max*1.5"), "abc123", "2026-12-24");
  EXPECT_EQ(worst.scenario, "ci_gins");
  EXPECT_EQ(worst.scenario_file, "ci_gins.yaml");
  EXPECT_EQ(worst.scenario_hash, mc::fileContentHash(scenario));
  EXPECT_EQ(worst.seeds, (std::vector<uint64_t>{1, 2, 3, 4}));
  EXPECT_EQ(worst.values.at("ate_m"), (std::vector<double>{0.010, 0.030, 0.020, 0.025}));
  EXPECT_DOUBLE_EQ(worst.bounds.at("ate_m"), 0.045);   // 0.030 × 1.5
  EXPECT_DOUBLE_EQ(worst.bounds.at("are_deg"), 0.6);   // 0.4 × 1.5
  EXPECT_EQ(worst.bounds.count("outage_drift_rms_m"), 0u);  // seed 2 has none: not every seed has it

  // p95 with linear interpolation at rank 0.95 × 3 = 2.85 of (0.010, 0.020, 0.025, 0.030): 0.02925; × 1.2.
  const StoredBounds p95 = deriveBounds(dir + "/study", s, *parseBoundsRule("p95*1.2"), "abc123", "2026-12-24");
  EXPECT_NEAR(p95.bounds.at("ate_m"), 0.0351, 1e-9);

  const std::string file = dir + "/bounds/ci_gins.gins.yaml";
  fs::create_directories(dir + "/bounds");
  writeTextFileAtomically(file, boundsYaml(worst));
  const StoredBounds back = loadBounds(file);
  EXPECT_EQ(back.values, worst.values);
  EXPECT_EQ(back.bounds, worst.bounds);
  EXPECT_EQ(back.seeds, worst.seeds);
  EXPECT_EQ(back.commit, "abc123");
  EXPECT_EQ(back.date, "2026-12-24");
  EXPECT_EQ(back.rule.text(), "max*1.5");
  ASSERT_TRUE(findBounds(scenario, "gins"));
  EXPECT_FALSE(findBounds(scenario, "vins"));
}

TEST(ScenarioBounds, NoBoundIsBelowTheMetricsResolution) {
  // The camera calibration metrics have a resolution (1 mm, 0.01°, 0.1 ms): a distribution of well-held priors
  // (here 0.02-0.08 mm) gets that, not worst × 1.5; a distribution above it keeps worst × 1.5; other metrics have none.
  const BoundsRule rule = *parseBoundsRule("max*1.5");
  EXPECT_DOUBLE_EQ(derivedBound("extrinsic_translation_error_m", {2e-5, 8e-5, 5e-5}, rule), 1e-3);
  EXPECT_DOUBLE_EQ(derivedBound("extrinsic_translation_error_m", {0.02, 0.01}, rule), 0.03);
  EXPECT_DOUBLE_EQ(derivedBound("extrinsic_rotation_error_deg", {0.001, 0.002}, rule), 0.01);
  EXPECT_DOUBLE_EQ(derivedBound("td_abs_error_ms", {0.01, 0.03}, rule), 0.1);
  EXPECT_DOUBLE_EQ(derivedBound("td_abs_error_ms", {5.0, 8.0}, rule), 12.0);
  EXPECT_DOUBLE_EQ(derivedBound("ate_m", {2e-5, 8e-5}, rule), 1.2e-4);
}

TEST(ScenarioBounds, NoBoundsFromAStudyWithFailuresOrTooFewSeeds) {
  const std::string dir = test::freshScratchDir("bounds_refused");
  const std::string scenario = copyScenario(dir);
  writeStudy(dir + "/diverged", scenario, {0.01, 0.02, 0.03}, mc::SeedStatus::kDiverged);
  try {
    deriveBounds(dir + "/diverged", mc::aggregateStudy(dir + "/diverged"), {}, "c", "d");
    FAIL() << "derived bounds from a study with a diverged seed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("3 (diverged)"), std::string::npos) << e.what();
  }
  writeStudy(dir + "/two", scenario, {0.01, 0.02});
  EXPECT_THROW(deriveBounds(dir + "/two", mc::aggregateStudy(dir + "/two"), {}, "c", "d"), InputError);
}

TEST(ScenarioBounds, AHandEditedBoundIsRefusedNamingItsLine) {
  const std::string dir = test::freshScratchDir("bounds_edited");
  const std::string scenario = copyScenario(dir);
  writeStudy(dir + "/study", scenario, {0.010, 0.030, 0.020});
  std::string text =
      boundsYaml(deriveBounds(dir + "/study", mc::aggregateStudy(dir + "/study"), {}, "c", "2026-12-24"));
  const size_t at = text.find("  ate_m: 0.045\n");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 15, "  ate_m: 0.09\n");  // loosened by hand
  const std::string file = dir + "/edited.yaml";
  writeTextFileAtomically(file, text);
  try {
    loadBounds(file);
    FAIL() << "a hand-edited bound was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bounds.ate_m"), std::string::npos) << what;
    EXPECT_NE(what.find("max*1.5"), std::string::npos) << what;
  }
  // An unknown metric name is an error too (names are those of summary.json).
  std::string typo = boundsYaml(deriveBounds(dir + "/study", mc::aggregateStudy(dir + "/study"), {}, "c", "d"));
  typo.replace(typo.find("  ate_m: ["), 10, "  ate_mm: [");
  writeTextFileAtomically(file, typo);
  EXPECT_THROW(loadBounds(file), InputError);
}

TEST(ScenarioBounds, CheckMissesAboveTheBoundAndAbsentMetrics) {
  StoredBounds b;
  b.bounds = {{"ate_m", 0.05}, {"outage_drift_rms_m", 1.0}};
  const std::vector<ReportCheck> c = checkStoredBounds(b, {{"ate_m", 0.04}});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].name, "ate_m");
  EXPECT_TRUE(c[0].ok());
  EXPECT_EQ(c[1].name, "outage_drift_rms_m");
  EXPECT_FALSE(c[1].ok());  // the run has no such metric: missed, not passed
  EXPECT_FALSE(checkStoredBounds(b, {{"ate_m", 0.051}, {"outage_drift_rms_m", 0.1}})[0].ok());
}

TEST(ScenarioBounds, GvinsScenarioChecksTheStoredBoundsAndRefusesASecondSource) {
  const std::string dir = test::freshScratchDir("bounds_scenario");
  const std::string scenario = copyScenario(dir);
  fs::create_directories(dir + "/bounds");
  // 1 µm of ATE cannot be reached with 5 mm RTK noise: the stored bounds are read and missed (exit 1).
  // (ci_gins has no outage: seed 2 without an outage drift leaves that metric unbounded.)
  writeStudy(dir + "/tight", scenario, {1e-6, 1e-6, 1e-6}, mc::SeedStatus::kOk, true);
  writeTextFileAtomically(dir + "/bounds/ci_gins.gins.yaml",
                          boundsYaml(deriveBounds(dir + "/tight", mc::aggregateStudy(dir + "/tight"), {}, "c", "d")));
  EXPECT_EQ(runGvins({"scenario", scenario, "--seed", "3"}), kExitAccuracy);
  // Generous stored bounds hold (exit 0).
  writeStudy(dir + "/loose", scenario, {1.0, 1.0, 1.0}, mc::SeedStatus::kOk, true);
  writeTextFileAtomically(dir + "/bounds/ci_gins.gins.yaml",
                          boundsYaml(deriveBounds(dir + "/loose", mc::aggregateStudy(dir + "/loose"), {}, "c", "d")));
  EXPECT_EQ(runGvins({"scenario", scenario, "--seed", "3"}), kExitOk);
  // The same scenario with an expect: block beside its stored bounds: two sources, refused (exit 2).
  const std::string sub = dir + "/both";
  fs::create_directories(sub + "/bounds");
  const std::string both = copyScenario(sub, "expect: {ate_position_m: 0.5}\n");
  fs::copy_file(dir + "/bounds/ci_gins.gins.yaml", sub + "/bounds/ci_gins.gins.yaml");
  EXPECT_EQ(runGvins({"scenario", both}), kExitUsage);
}

}  // namespace
}  // namespace gvins::tools
