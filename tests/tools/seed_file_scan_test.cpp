// The streaming reading of a Monte Carlo seed result (seed_file_scan.h): every file reads to exactly what the
// whole-text YAML reading gives (values bit for bit, the same errors), the lists are read as numbers with the
// rest of the file kept on its lines, and text outside plain JSON is left to the whole-text reading.
// And the ANEES accumulator that lets the aggregation hold one seed's series at a time.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "gvins/common/error.h"
#include "gvins/tools/json_text.h"
#include "gvins/tools/montecarlo/aggregate.h"
#include "gvins/tools/montecarlo/seed_file_scan.h"
#include "gvins/tools/montecarlo/seed_result.h"
#include "gvins/tools/montecarlo/study.h"
#include "gvins/tools/nees_consistency.h"
#include "../common/scratch_dir.h"

namespace gvins::tools {
namespace {

namespace fs = std::filesystem;
namespace mc = montecarlo;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

mc::SeedResult sampleSeed(uint64_t seed) {
  mc::SeedResult r;
  r.seed = seed;
  r.metrics = {{"ate_m", 0.1 + 0.2}, {"max_position_error_m", kNaN}};
  r.nees_position = {{20.000001, 21, 22.5, 1e-300}, {1.0 / 3.0, -0.0, 2e-300, 7e22}};
  r.nees_attitude = {{20.000001, 21, 22.5, 1e-300}, {kNaN, 1.5, 2.5, 3.5}};
  r.nees_heading = {{}, {}};
  r.render_cache_hits = 3;
  r.wall_s = 1.25;
  return r;
}

/// Writes `text` as seed_`seed`.json of a fresh folder and returns the folder.
std::string folderWith(const std::string& name, uint64_t seed, const std::string& text) {
  const std::string dir = test::freshScratchDir("seed_scan_" + name);
  fs::create_directories(mc::seedsDir(dir));
  std::ofstream(mc::seedResultPath(dir, seed), std::ios::binary) << text;
  return dir;
}

/// Two results are the same when their texts are: %.17g reads back to the same double, NaN is null, -0 stays -0.
void expectSame(const mc::SeedResult& a, const mc::SeedResult& b, const std::string& what) {
  EXPECT_EQ(mc::seedResultJson(a), mc::seedResultJson(b)) << what;
}

/// The files the streaming reading must read as the whole-text reading does: the writer's own, a hand-laid one
/// with lists over several lines and spaces everywhere, and forms only YAML knows (given to the whole reading).
std::vector<std::pair<std::string, std::string>> validTexts() {
  const std::string written = mc::seedResultJson(sampleSeed(4));
  // Every list over several lines, spaces before the commas and inside the brackets (no string of the file
  // has a comma or a bracket).
  std::string spread;
  for (char c : written) {
    if (c == ',') spread += " ,\n  ";
    else if (c == '[') spread += "[ \n ";
    else spread += c;
  }
  std::string yaml_comment = written;
  yaml_comment.insert(yaml_comment.find("\n") + 1, "  # a comment, which plain JSON has not\n");
  const std::string block =
      "seed: 4\nstatus: ok\nreason: ''\nmetrics: {ate_m: 1.5}\nnees:\n  position: {time_s: [1, 2], nees: [3, 4]}\n"
      "  attitude: {time_s: [1, 2], nees: [.5, ~]}\n  heading: {time_s: [], nees: []}\nwall_s: 2\n";
  std::string nulls = written;
  nulls.replace(nulls.find("20.000001000000001"), 18, "null");
  return {{"written", written}, {"spread", spread}, {"comment", yaml_comment}, {"block", block}, {"nulls", nulls}};
}

TEST(SeedFileScan, EveryFileReadsAsTheWholeText) {
  for (const auto& [name, text] : validTexts()) {
    // The plain files take the streaming way, the YAML-only ones the whole-text way: both are covered.
    std::istringstream in(text);
    EXPECT_EQ(mc::scanSeedFile(in, true).has_value(), name != "comment" && name != "block") << name;
    const mc::SeedResult whole = mc::parseSeedResult(text, "seed_4.json");
    const std::string dir = folderWith(name, 4, text);
    const std::optional<mc::SeedResult> read = mc::readSeedResult(dir, 4);
    ASSERT_TRUE(read.has_value()) << name;
    expectSame(*read, whole, name);
    // Without the series: everything else the same, the series empty.
    mc::SeedResult no_series = whole;
    no_series.nees_position = no_series.nees_attitude = no_series.nees_heading = NeesSeries{};
    expectSame(*mc::readSeedResult(dir, 4, mc::NeesReading::kSkip), no_series, name + " (skip)");
    expectSame(mc::readSeedResults(dir, mc::NeesReading::kKeep).at(4), whole, name + " (all)");
  }
}

TEST(SeedFileScan, ListsAreReadAndTheRestKeepsItsLines) {
  const std::string text =
      "{\"seed\": 2, \"status\": \"ok\", \"reason\": \"a [\\\"quoted\\\"] nees\",\n"
      " \"metrics\": {},\n"
      " \"nees\": {\"position\": {\"time_s\": [1,\n 2], \"nees\": [0.5, null]},\n"
      "  \"attitude\": {\"time_s\": [1, 2], \"nees\": [1e3, -2.5E-1]}, \"heading\": {\"time_s\": [], \"nees\": []}},\n"
      " \"wall_s\": 1}\n";
  std::istringstream in(text);
  const std::optional<mc::SeedFileScan> scan = mc::scanSeedFile(in, true);
  ASSERT_TRUE(scan.has_value());
  EXPECT_EQ(scan->skeleton,
            "{\"seed\": 2, \"status\": \"ok\", \"reason\": \"a [\\\"quoted\\\"] nees\",\n"
            " \"metrics\": {},\n"
            " \"nees\": {\"position\": {\"time_s\": [\n], \"nees\": []},\n"
            "  \"attitude\": {\"time_s\": [], \"nees\": []}, \"heading\": {\"time_s\": [], \"nees\": []}},\n"
            " \"wall_s\": 1}\n");
  EXPECT_EQ(scan->list(mc::NeesList::kPositionTime).values, (std::vector<double>{1, 2}));
  ASSERT_EQ(scan->list(mc::NeesList::kPositionNees).count, 2u);
  EXPECT_EQ(scan->list(mc::NeesList::kPositionNees).values[0], 0.5);
  EXPECT_TRUE(std::isnan(scan->list(mc::NeesList::kPositionNees).values[1]));
  EXPECT_EQ(scan->list(mc::NeesList::kAttitudeNees).values, (std::vector<double>{1000.0, -0.25}));
  EXPECT_TRUE(scan->list(mc::NeesList::kHeadingTime).found);
  EXPECT_EQ(scan->list(mc::NeesList::kHeadingTime).count, 0u);
  // Not kept: counted and checked all the same.
  std::istringstream again(text);
  const std::optional<mc::SeedFileScan> counted = mc::scanSeedFile(again, false);
  ASSERT_TRUE(counted.has_value());
  EXPECT_EQ(counted->list(mc::NeesList::kAttitudeNees).count, 2u);
  EXPECT_TRUE(counted->list(mc::NeesList::kAttitudeNees).values.empty());
  EXPECT_EQ(counted->skeleton, scan->skeleton);
}

/// `text` with `insert` put just inside the first NEES list ("time_s" of position); with at_end, before its "]".
std::string intoFirstList(const std::string& text, const std::string& insert, bool at_end = false) {
  std::string t = text;
  size_t at = t.find("\"time_s\": [");
  EXPECT_NE(at, std::string::npos) << text;
  at = at_end ? t.find(']', at) : at + 11;
  return t.insert(at, insert);
}

std::string replacedIn(std::string t, const std::string& from, const std::string& to) {
  const size_t at = t.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return t.replace(at, from.size(), to);
}

TEST(SeedFileScan, GivesUpOnWhatIsNotPlainJson) {
  const std::string ok = mc::seedResultJson(sampleSeed(1));
  const std::vector<std::pair<std::string, std::string>> texts = {
      {"block style", "seed: 1\n"},
      {"comment", replacedIn(ok, "{\n", "{ # c\n")},
      {"tab in a list", intoFirstList(ok, "\t")},
      {"YAML null", intoFirstList(ok, "~,")},
      {"infinity", intoFirstList(ok, ".inf,")},
      {"overflow", intoFirstList(ok, "1e400,")},
      {"trailing comma", intoFirstList(ok, ",", true)},
      {"empty element", intoFirstList(ok, ",")},
      {"string in a list", intoFirstList(ok, "\"20\",")},
      {"two numbers without a comma", intoFirstList(ok, "20 1,")},
      {"list given twice",
       replacedIn(ok, "\"heading\": {\"time_s\": []", "\"heading\": {\"time_s\": [], \"time_s\": []")},
      {"text after the object", ok + "{}"},
      {"unterminated", ok.substr(0, ok.size() / 2)},
  };
  for (const auto& [name, text] : texts) {
    std::istringstream in(text);
    EXPECT_FALSE(mc::scanSeedFile(in, true).has_value()) << name;
  }
  std::istringstream in(ok);
  EXPECT_TRUE(mc::scanSeedFile(in, true).has_value());
}

TEST(SeedFileScan, BadFilesGiveTheWholeTextsError) {
  const std::string ok = mc::seedResultJson(sampleSeed(5));
  const std::vector<std::pair<std::string, std::string>> texts = {
      {"overflow", intoFirstList(ok, "1e400,")},
      {"string", intoFirstList(ok, "\"x\",")},
      {"lengths", intoFirstList(ok, "1,")},
      {"twice",
       replacedIn(ok, "\"heading\": {\"time_s\": []", "\"heading\": {\"time_s\": [], \"time_s\": []")},
      {"unknown key", replacedIn(ok, "\"wall_s\"", "\"wall_ms\"")},
      {"metric", replacedIn(ok, "\"ate_m\": 0.30000000000000004", "\"ate_m\": \"high\"")},
      {"status", replacedIn(ok, "\"ok\"", "\"fine\"")},
      {"syntax", ok.substr(0, ok.size() / 2)},
  };
  for (const auto& [name, text] : texts) {
    const std::string dir = folderWith("bad_" + name, 5, text);
    std::string whole, streamed;
    try {
      mc::parseSeedResult(text, mc::seedResultPath(dir, 5));
    } catch (const InputError& e) {
      whole = e.what();
    }
    try {
      mc::readSeedResult(dir, 5);
    } catch (const InputError& e) {
      streamed = e.what();
    }
    EXPECT_FALSE(whole.empty()) << name;
    EXPECT_EQ(streamed, whole) << name;
  }
}

/// The ANEES as averageNees computed it before the accumulator: a map from epoch to count and sum.
AneesReport mapAnees(const std::vector<NeesSeries>& runs) {
  std::map<long long, std::pair<int, double>> epochs;
  for (const NeesSeries& run : runs) {
    for (size_t i = 0; i < run.nees.size(); ++i) {
      auto& e = epochs[std::llround(run.time_s[i] * 1e6)];
      ++e.first;
      e.second += run.nees[i];
    }
  }
  AneesReport r;
  r.runs = static_cast<int>(runs.size());
  for (const auto& [key, e] : epochs) {
    if (e.first != r.runs) continue;
    r.time_s.push_back(static_cast<double>(key) * 1e-6);
    r.anees.push_back(e.second / r.runs);
  }
  return r;
}

TEST(AneesAccumulator, SameBitsAsTheMapOfEpochs) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> nees(0.0, 10.0);
  std::bernoulli_distribution drop(0.1), repeat(0.02), shuffle(0.3);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<NeesSeries> runs(1 + trial % 6);
    for (NeesSeries& run : runs) {
      for (int k = 0; k < 300; ++k) {
        if (drop(rng)) continue;  // an epoch this run lacks
        const double t = 20.0 + k * 0.2 + (k % 7) * 1e-7;  // sub-µs offsets round to the same key
        run.time_s.push_back(t);
        run.nees.push_back(nees(rng));
        if (repeat(rng)) {  // an epoch twice in one run
          run.time_s.push_back(t);
          run.nees.push_back(nees(rng));
        }
      }
      if (shuffle(rng)) {  // epochs out of order
        for (size_t i = run.nees.size(); i > 1; --i) {
          const size_t j = rng() % i;
          std::swap(run.time_s[i - 1], run.time_s[j]);
          std::swap(run.nees[i - 1], run.nees[j]);
        }
      }
    }
    const AneesReport want = mapAnees(runs);
    const AneesReport got = averageNees(runs, 3);
    ASSERT_EQ(got.anees.size(), want.anees.size()) << trial;
    for (size_t i = 0; i < want.anees.size(); ++i) {
      ASSERT_EQ(got.time_s[i], want.time_s[i]) << trial << " " << i;
      ASSERT_EQ(got.anees[i], want.anees[i]) << trial << " " << i;  // the same sums in the same order: same bits
    }
    EXPECT_EQ(got.inside + got.below + got.above, static_cast<int>(want.anees.size()));
  }
}

TEST(MontecarloAggregate, AneesOfLongSeriesIsThatOfTheSeriesReadWhole) {
  // Five ok seeds of 5000 epochs each (one lacks some), a diverged one: the aggregation, which reads each file in
  // one pass and keeps one seed's series at a time, gives the ANEES of the series read through the YAML tree.
  const std::string dir = test::freshScratchDir("seed_scan_long_study");
  mc::StudySettings st;
  st.scenario = "/nowhere/long.yaml";
  st.scenario_hash = "fnv1a64:0000000000000002";
  st.mode = "gins";
  st.first_seed = 1;
  st.last_seed = 6;
  st.timeout_s = 100;
  mc::writeStudy(dir, st);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> nees(0.0, 12.0);
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    mc::SeedResult r;
    r.seed = seed;
    r.status = seed == 6 ? mc::SeedStatus::kDiverged : mc::SeedStatus::kOk;
    r.metrics = {{"ate_m", 0.01 * static_cast<double>(seed)}};
    for (int k = 0; k < 5000; ++k) {
      if (seed == 3 && k % 10 == 0) continue;
      for (NeesSeries* s : {&r.nees_position, &r.nees_attitude, &r.nees_heading}) {
        s->time_s.push_back(20.0 + k);
        s->nees.push_back(nees(rng));
      }
    }
    mc::writeSeedResult(dir, r);
  }
  std::vector<NeesSeries> pos, att, head;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    std::ifstream in(mc::seedResultPath(dir, seed), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const mc::SeedResult r = mc::parseSeedResult(text, "seed");
    pos.push_back(r.nees_position);
    att.push_back(r.nees_attitude);
    head.push_back(r.nees_heading);
  }
  const mc::StudySummary s = mc::aggregateStudy(dir);
  for (const auto& [got, runs, dof] : {std::tuple{&s.anees_position, &pos, 3}, std::tuple{&s.anees_attitude, &att, 3},
                                       std::tuple{&s.anees_heading, &head, 1}}) {
    ASSERT_TRUE(got->has_value());
    const AneesReport want = averageNees(*runs, dof);
    EXPECT_EQ((*got)->runs, 5);
    EXPECT_EQ((*got)->anees.size(), 4500u);
    EXPECT_EQ((*got)->anees, want.anees);
    EXPECT_EQ((*got)->time_s, want.time_s);
    EXPECT_EQ((*got)->mean, want.mean);
  }
  // The summary keeps no series.
  for (const auto& [seed, r] : s.results) EXPECT_TRUE(r.nees_position.nees.empty()) << seed;
}

}  // namespace
}  // namespace gvins::tools
