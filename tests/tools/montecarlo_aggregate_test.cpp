// Aggregation of a Monte Carlo study from hand-made per-seed files: exact statistics, failure and divergence
// counts, ANEES against chi-square quantiles from a table, byte-stable summaries; and the chi-square and
// percentile functions it stands on.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "gvins/common/error.h"
#include "gvins/tools/chi_square.h"
#include "gvins/tools/error_statistics.h"
#include "gvins/tools/montecarlo/aggregate.h"
#include "gvins/tools/montecarlo/compare.h"
#include "gvins/tools/montecarlo/seed_result.h"
#include "gvins/tools/montecarlo/study.h"
#include "../common/scratch_dir.h"

namespace gvins::tools {
namespace {

namespace fs = std::filesystem;
using montecarlo::SeedResult;
using montecarlo::SeedStatus;
using montecarlo::StudySettings;

// Chi-square quantiles from a published table (NIST/SEMATECH e-Handbook of Statistical Methods, §1.3.6.7.4,
// "Critical Values of the Chi-Square Distribution"; 3 decimals there, more from R's qchisq for the check).
TEST(ChiSquare, QuantilesMatchTheTable) {
  EXPECT_NEAR(chiSquareQuantile(0.975, 3), 9.348, 5e-4);
  EXPECT_NEAR(chiSquareQuantile(0.025, 3), 0.216, 5e-4);
  EXPECT_NEAR(chiSquareQuantile(0.95, 1), 3.841, 5e-4);
  EXPECT_NEAR(chiSquareQuantile(0.975, 60), 83.298, 5e-4);
  EXPECT_NEAR(chiSquareQuantile(0.025, 60), 40.482, 5e-4);
  EXPECT_NEAR(chiSquareQuantile(0.99, 10), 23.209, 5e-4);
  // The exact inverse of the CDF, in the series and the continued-fraction branches alike.
  for (double dof : {1.0, 3.0, 12.0, 60.0, 300.0}) {
    for (double p : {0.001, 0.025, 0.5, 0.975, 0.999}) {
      EXPECT_NEAR(chiSquareCdf(chiSquareQuantile(p, dof), dof), p, 1e-12) << "dof " << dof << " p " << p;
    }
  }
  // χ²(2) has the closed form F(x) = 1 − exp(−x/2).
  EXPECT_NEAR(chiSquareCdf(3.0, 2), 1.0 - std::exp(-1.5), 1e-15);
}

TEST(ChiSquare, AneesBoundsOfTwentyRunsOfThreeDof) {
  // 20 runs x 3 DoF: [χ²_0.025(60), χ²_0.975(60)] / 20 (Bar-Shalom et al. 2001, §5.4.2).
  const AneesBounds b = aneesBounds(3, 20);
  EXPECT_NEAR(b.lower, 40.482 / 20, 5e-4 / 20);
  EXPECT_NEAR(b.upper, 83.298 / 20, 5e-4 / 20);
}

TEST(Percentile, LinearInterpolationAsNumpy) {
  // numpy.percentile([3, 1, 4, 1, 5, 9, 2, 6, 5, 3], [0, 50, 95, 100]) = [1, 3.5, 7.65, 9].
  const std::vector<double> v = {3, 1, 4, 1, 5, 9, 2, 6, 5, 3};
  EXPECT_DOUBLE_EQ(percentile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile(v, 0.5), 3.5);
  EXPECT_DOUBLE_EQ(percentile(v, 0.95), 7.65);
  EXPECT_DOUBLE_EQ(percentile(v, 1.0), 9.0);
  EXPECT_DOUBLE_EQ(percentile({4.0}, 0.95), 4.0);
}

StudySettings handMadeStudy(uint64_t last_seed) {
  StudySettings s;
  s.scenario = "/nowhere/ci_test.yaml";
  s.scenario_hash = "fnv1a64:0000000000000001";
  s.mode = "gins";
  s.first_seed = 1;
  s.last_seed = last_seed;
  s.timeout_s = 100;
  return s;
}

SeedResult okSeed(uint64_t seed, double ate, std::vector<double> nees_pos, std::vector<double> times) {
  SeedResult r;
  r.seed = seed;
  r.metrics = {{"ate_m", ate}, {"are_deg", 0.1 * static_cast<double>(seed)}};
  r.nees_position = {times, nees_pos};
  r.nees_attitude = {times, std::vector<double>(times.size(), 3.0)};
  r.nees_heading = {times, std::vector<double>(times.size(), 1.0)};
  r.wall_s = 1.5 + static_cast<double>(seed);
  return r;
}

/// A study folder of hand-made files: seeds 1..4 ok (ATE 1, 2, 3, 10 m), 5 crashed, 6 diverged (ATE 100 m),
/// written in the order `order`.
std::string makeStudy(const std::string& name, const std::vector<uint64_t>& order, uint64_t last_seed = 6) {
  const std::string dir = test::scratchPath("mc_agg_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  montecarlo::writeStudy(dir, handMadeStudy(last_seed));
  for (uint64_t seed : order) {
    SeedResult r;
    switch (seed) {
      case 1:
        r = okSeed(1, 1.0, {2.0, 4.0, 6.0}, {21, 22, 23});
        break;
      case 2:
        r = okSeed(2, 2.0, {3.0, 5.0, 7.0}, {21, 22, 23});
        break;
      case 3:
        r = okSeed(3, 3.0, {4.0, 6.0, 8.0}, {21, 22, 23});
        break;
      case 4:
        r = okSeed(4, 10.0, {3.0, 1.0}, {21, 22});
        break;  // one epoch fewer: epoch 23 is not common
      case 5:
        r.seed = 5;
        r.status = SeedStatus::kCrashed;
        r.reason = "worker killed by signal 6 (Aborted)";
        break;
      case 6:
        r = okSeed(6, 100.0, {1e6, 1e6, 1e6}, {21, 22, 23});
        r.status = SeedStatus::kDiverged;
        r.reason = "position error 120.000 m above the divergence bound 10 m";
        break;
    }
    montecarlo::writeSeedResult(dir, r);
  }
  return dir;
}

TEST(MontecarloAggregate, ExactStatisticsCountsAndAnees) {
  const montecarlo::StudySummary s = montecarlo::aggregateStudy(makeStudy("exact", {1, 2, 3, 4, 5, 6}));
  EXPECT_TRUE(s.complete());
  EXPECT_FALSE(s.allOk());
  EXPECT_EQ(s.counts.at(SeedStatus::kOk), 4);
  EXPECT_EQ(s.counts.at(SeedStatus::kCrashed), 1);
  EXPECT_EQ(s.counts.at(SeedStatus::kDiverged), 1);
  EXPECT_EQ(s.failures, 1);  // the crash; a divergence is a result, counted apart
  const montecarlo::MetricSummary& ate = s.metrics.at(0);
  ASSERT_EQ(ate.name, "ate_m");
  EXPECT_EQ(ate.n, 4u);  // the diverged seed's 100 m stays out
  EXPECT_DOUBLE_EQ(ate.mean, 4.0);
  EXPECT_DOUBLE_EQ(ate.median, 2.5);
  EXPECT_DOUBLE_EQ(ate.p95, 3.0 + 0.85 * 7.0);  // rank 0.95 * 3 = 2.85 between 3 and 10
  EXPECT_DOUBLE_EQ(ate.max, 10.0);
  // ANEES of position over the 4 ok seeds at the epochs all of them have (21 s, 22 s).
  ASSERT_TRUE(s.anees_position.has_value());
  const AneesReport& p = *s.anees_position;
  EXPECT_EQ(p.runs, 4);
  ASSERT_EQ(p.anees.size(), 2u);
  EXPECT_DOUBLE_EQ(p.time_s[0], 21.0);
  EXPECT_DOUBLE_EQ(p.anees[0], (2.0 + 3.0 + 4.0 + 3.0) / 4);
  EXPECT_DOUBLE_EQ(p.anees[1], (4.0 + 5.0 + 6.0 + 1.0) / 4);
  // Bounds for 4 runs x 3 DoF: [χ²_0.025(12), χ²_0.975(12)] / 4 = [4.404, 23.337] / 4 (NIST table).
  EXPECT_NEAR(p.lower, 4.404 / 4, 5e-4 / 4);
  EXPECT_NEAR(p.upper, 23.337 / 4, 5e-4 / 4);
  EXPECT_EQ(p.inside, 2);
  EXPECT_DOUBLE_EQ(s.anees_heading->anees[0], 1.0);
  EXPECT_EQ(s.anees_heading->dof, 1);
  // The summary names both seeds that are not ok, with their logs.
  const std::string json = montecarlo::summaryJson(s);
  EXPECT_NE(json.find("\"seed\": 5, \"status\": \"crashed\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"seed\": 6, \"status\": \"diverged\""), std::string::npos) << json;
  EXPECT_NE(json.find("seeds/seed_5.log"), std::string::npos);
  EXPECT_NE(
      json.find("\"ate_m\": {\"unit\": \"m\", \"n\": 4, \"mean\": 4, \"median\": 2.5, \"p95\": 8.95, \"max\": 10}"),
      std::string::npos)
      << json;
}

TEST(MontecarloAggregate, SummaryBytesDoNotDependOnTheOrderOfTheSeeds) {
  const montecarlo::StudySummary a = montecarlo::aggregateStudy(makeStudy("order_a", {1, 2, 3, 4, 5, 6}));
  const montecarlo::StudySummary b = montecarlo::aggregateStudy(makeStudy("order_b", {6, 4, 2, 5, 3, 1}));
  EXPECT_EQ(montecarlo::summaryJson(a), montecarlo::summaryJson(b));
  EXPECT_EQ(montecarlo::summaryMarkdown(a), montecarlo::summaryMarkdown(b));
  // No wall time reaches the summary (the seeds' wall_s are 2.5 .. 7.5 s).
  EXPECT_EQ(montecarlo::summaryJson(a).find("wall"), std::string::npos);
}

TEST(MontecarloAggregate, MissingSeedsMakeTheStudyIncomplete) {
  const montecarlo::StudySummary s = montecarlo::aggregateStudy(makeStudy("missing", {1, 3}, 4));
  EXPECT_FALSE(s.complete());
  EXPECT_EQ(s.missing, (std::vector<uint64_t>{2, 4}));
  EXPECT_NE(montecarlo::summaryJson(s).find("\"missing_seeds\": [2, 4]"), std::string::npos);
}

TEST(MontecarloAggregate, ASeedOfAnotherStudyIsAnError) {
  const std::string dir = makeStudy("foreign", {1, 2, 3}, 3);
  montecarlo::writeSeedResult(dir, okSeed(9, 1.0, {}, {}));
  try {
    montecarlo::aggregateStudy(dir);
    FAIL() << "seed 9 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("seed_9.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not one of the study's seeds 1:3"), std::string::npos) << e.what();
  }
}

TEST(MontecarloSeedResult, RoundTripIsExactAndNonFiniteBecomesNull) {
  SeedResult r = okSeed(7, 0.1 + 0.2, {1.0 / 3.0, 2e-300}, {20.000001, 21});
  r.metrics["max_position_error_m"] = std::numeric_limits<double>::quiet_NaN();
  const std::string text = montecarlo::seedResultJson(r);
  EXPECT_NE(text.find("\"max_position_error_m\": null"), std::string::npos) << text;
  const SeedResult back = montecarlo::parseSeedResult(text, "seed_7.json");
  EXPECT_EQ(back.metrics.at("ate_m"), 0.1 + 0.2);
  EXPECT_TRUE(std::isnan(back.metrics.at("max_position_error_m")));
  EXPECT_EQ(back.nees_position.nees, r.nees_position.nees);
  EXPECT_EQ(back.nees_position.time_s, r.nees_position.time_s);
  EXPECT_EQ(montecarlo::seedResultJson(back), text);
}

TEST(MontecarloAggregate, RenderCacheHitRateInSummaryMarkdownAndTimingsNotInSummaryJson) {
  // A camera study of 4 seeds: seed 1 rendered all 602 frames, the others read them (hand-made counts, as the
  // workers record them).
  const std::string dir = test::scratchPath("mc_agg_cache");
  fs::remove_all(dir);
  fs::create_directories(dir);
  montecarlo::writeStudy(dir, handMadeStudy(4));
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    SeedResult r = okSeed(seed, 1.0, {3.0}, {21});
    r.render_cache_hits = seed == 1 ? 0 : 602;
    r.render_cache_misses = seed == 1 ? 602 : 0;
    montecarlo::writeSeedResult(dir, r);
  }
  const montecarlo::StudySummary s = montecarlo::aggregateStudy(dir);
  const std::string md = montecarlo::summaryMarkdown(s);
  EXPECT_NE(md.find("1806 of 2408 camera frames read from the cache (75.0 % hit rate), 602 rendered, over 4 seeds"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 1 | 0 | 602 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 4 | 602 | 0 |"), std::string::npos) << md;
  const std::string timings = montecarlo::timingsJson(s);
  EXPECT_NE(timings.find("\"render_cache_hits\": 1806"), std::string::npos) << timings;
  EXPECT_NE(timings.find("\"render_cache_misses\": 602"), std::string::npos) << timings;
  EXPECT_EQ(montecarlo::summaryJson(s).find("cache"), std::string::npos);
  // A study without a camera has no render cache section.
  EXPECT_EQ(montecarlo::summaryMarkdown(montecarlo::aggregateStudy(makeStudy("no_cache", {1, 2, 3, 4, 5, 6})))
                .find("Render cache"),
            std::string::npos);
}

TEST(MontecarloSeedResult, RenderCacheCountsRoundTripAndAreOptional) {
  SeedResult r = okSeed(3, 1.0, {2.0}, {21});
  r.render_cache_hits = 5418;
  r.render_cache_misses = 602;
  const std::string text = montecarlo::seedResultJson(r);
  const SeedResult back = montecarlo::parseSeedResult(text, "seed_3.json");
  EXPECT_EQ(back.render_cache_hits, 5418u);
  EXPECT_EQ(back.render_cache_misses, 602u);
  // A result written before the counts existed (a resumed study) reads as no lookups.
  std::string old = text;
  const size_t at = old.find("  \"render_cache\"");
  ASSERT_NE(at, std::string::npos);
  old.erase(at, old.find('\n', at) - at + 1);
  const SeedResult before = montecarlo::parseSeedResult(old, "seed_3.json");
  EXPECT_EQ(before.render_cache_hits + before.render_cache_misses, 0u);
  EXPECT_EQ(before.metrics, back.metrics);
  // A malformed count names the key.
  std::string bad = text;
  bad.replace(bad.find("5418"), 4, "-1");
  try {
    montecarlo::parseSeedResult(bad, "seed_3.json");
    FAIL() << "a negative count accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("render_cache.hits"), std::string::npos) << e.what();
  }
}

TEST(MontecarloSeedResult, BadFilesNameFileLineAndKey) {
  try {
    montecarlo::parseSeedResult("{\"seed\": 1, \"status\": \"fine\", \"reason\": \"\", \"metrics\": {}}", "s.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.json:1: status: unknown status 'fine'"), std::string::npos) << e.what();
  }
}

TEST(MontecarloStudy, DifferencesNameTheSetting) {
  StudySettings a = handMadeStudy(20), b = a;
  EXPECT_EQ(montecarlo::studyDifference(a, b), "");
  b.timeout_s = 5;  // not a result setting
  EXPECT_EQ(montecarlo::studyDifference(a, b), "");
  b.mode = "gvins";
  EXPECT_EQ(montecarlo::studyDifference(a, b), "mode: the study has gins, the command gvins");
  b = a;
  b.ablation.odometer = false;
  EXPECT_EQ(montecarlo::studyDifference(a, b), "ablation: the study has none, the command odometer off");
  b = a;
  b.last_seed = 30;
  EXPECT_EQ(montecarlo::studyDifference(a, b), "seeds: the study has 1:20, the command 1:30");
  // The study file reads back to the same settings.
  a.config = "/x/c.yaml";
  a.config_hash = "fnv1a64:00000000000000ff";
  a.ablation.outages = "30:10:0";
  a.ablation.truth_noise_scale = 2.0;
  const StudySettings back = montecarlo::parseStudy(montecarlo::studyJson(a), "study.json");
  EXPECT_EQ(montecarlo::studyDifference(a, back), "");
  EXPECT_EQ(montecarlo::studyJson(back), montecarlo::studyJson(a));
}

TEST(MontecarloStudy, ContentHashIsFnv1a) {
  // FNV-1a 64 test vectors (draft-eastlake-fnv): "" -> cbf29ce484222325, "a" -> af63dc4c8601ec8c.
  const std::string dir = test::freshScratchDir("mc_hash");
  for (const auto& [text, hash] :
       {std::pair<std::string, std::string>{"", "cbf29ce484222325"}, {"a", "af63dc4c8601ec8c"}}) {
    const std::string path = dir + "/gvins_mc_hash.txt";
    { std::ofstream(path, std::ios::binary) << text; }
    EXPECT_EQ(montecarlo::fileContentHash(path), "fnv1a64:" + hash);
  }
}

}  // namespace
}  // namespace gvins::tools

namespace gvins::tools {
namespace {

TEST(MontecarloCompare, PairedDifferencesOverTheSeedsOkInBoth) {
  const std::string dir = test::scratchPath("mc_compare");
  fs::remove_all(dir);
  // a: seeds 1..3 ok with ATE 1, 2, 3; b: seeds 1, 3 ok with ATE 0.5, 4, seed 2 crashed.
  for (const char* sub : {"a", "b"}) {
    fs::create_directories(dir + "/" + sub);
    StudySettings s = handMadeStudy(3);
    s.config = std::string("/x/") + sub + ".yaml";
    s.config_hash = sub[0] == 'a' ? "fnv1a64:000000000000000a" : "fnv1a64:000000000000000b";
    montecarlo::writeStudy(dir + "/" + sub, s);
  }
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    montecarlo::writeSeedResult(dir + "/a", okSeed(seed, static_cast<double>(seed), {}, {}));
  }
  montecarlo::writeSeedResult(dir + "/b", okSeed(1, 0.5, {}, {}));
  montecarlo::writeSeedResult(dir + "/b", okSeed(3, 4.0, {}, {}));
  SeedResult crashed;
  crashed.seed = 2;
  crashed.status = SeedStatus::kCrashed;
  montecarlo::writeSeedResult(dir + "/b", crashed);
  const montecarlo::StudyComparison c = montecarlo::compareStudies(dir);
  const montecarlo::PairedDifference& ate = c.metrics.at(0);
  ASSERT_EQ(ate.name, "ate_m");
  EXPECT_EQ(ate.n, 2u);  // seed 2 is not ok in b
  EXPECT_DOUBLE_EQ(ate.mean_a, 2.0);
  EXPECT_DOUBLE_EQ(ate.mean_b, 2.25);
  EXPECT_DOUBLE_EQ(ate.mean, 0.25);  // (-0.5 + 1) / 2
  EXPECT_DOUBLE_EQ(ate.min, -0.5);
  EXPECT_DOUBLE_EQ(ate.max, 1.0);
  EXPECT_DOUBLE_EQ(ate.std, 0.75);
  EXPECT_EQ(ate.b_lower, 1u);
  // Studies that differ in more than the configuration are not paired.
  StudySettings other = handMadeStudy(3);
  other.mode = "gvins";
  montecarlo::writeStudy(dir + "/b", other);
  EXPECT_THROW(montecarlo::compareStudies(dir), InputError);
}

}  // namespace
}  // namespace gvins::tools
