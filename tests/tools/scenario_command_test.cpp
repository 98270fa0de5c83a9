// `gvins scenario`: the exit code follows the scenario's bounds (0 held, 1 missed, 2 bad input): its stored bounds
// (scenarios/bounds/, tests/tools/scenario_bounds_test.cpp), or the expect: block of a scenario without them.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "gvins/tools/subcommands.h"
#include "cli_capture.h"

namespace gvins::tools {
namespace {

const std::string kCiGins = std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml";

/// ci_gins.yaml with an expect: line, written to a temporary file.
std::string ciGinsWithExpect(const std::string& expect_line, const std::string& name) {
  std::ifstream in(kCiGins);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  text += expect_line + "\n";  // the copy has no stored bounds beside it: its expect: block is the bounds
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gvins_scenario_command_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return file.string();
}

TEST(ScenarioCommand, ShippedCiScenarioMeetsItsBounds) { EXPECT_EQ(runGvins({"scenario", kCiGins}), kExitOk); }

/// `text` without the wall time of the run ("processed in 3.59 s (27x real time)"), which varies run to run.
std::string withoutWallTime(std::string text) {
  for (size_t at = text.find("processed in "); at != std::string::npos; at = text.find("processed in ", at + 1)) {
    text.erase(at, text.find(')', at) + 1 - at);
  }
  return text;
}

TEST(ScenarioCommand, StreamedRunPrintsWhatTheWholeSimulationPrints) {
  // Without --out a GNSS/INS scenario is simulated as it is read and scored as the run goes; with --out (here
  // without a report) it is simulated whole and scored after the run, as before. ci_outage: outages, relative
  // errors at every distance. The two print the same evaluation and the same bounds, to the last digit.
  const std::string scenario = std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_outage.yaml";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gvins_scenario_command_test" / "whole";
  std::filesystem::remove_all(dir);
  const std::vector<std::string> streamed_args = {scenario, "--seed", "2", "--json"};
  std::vector<std::string> whole_args = streamed_args;
  whole_args.insert(whole_args.end(), {"--out", dir.string(), "--no-report"});
  const test::CliResult streamed = test::runSubcommand("scenario", streamed_args);
  const test::CliResult whole = test::runSubcommand("scenario", whole_args);
  EXPECT_EQ(streamed.code, whole.code);
  EXPECT_NE(streamed.out.find("\"ate_m\""), std::string::npos) << streamed.out;
  EXPECT_EQ(withoutWallTime(streamed.out), withoutWallTime(whole.out));
}

TEST(ScenarioCommand, MissedBoundExitsWith1) {
  // 1 µm of position RMS cannot be reached with RTK noise of 5 mm.
  const std::string file = ciGinsWithExpect("expect: {ate_position_m: 0.000001}", "impossible");
  EXPECT_EQ(runGvins({"scenario", file, "--seed", "3"}), kExitAccuracy);
  const std::string loose = ciGinsWithExpect("expect: {ate_position_m: 0.5, rte_percent: 5.0}", "loose");
  EXPECT_EQ(runGvins({"scenario", loose, "--seed", "3"}), kExitOk);
}

TEST(ScenarioCommand, OutWritesTheReportUnlessToldNot) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gvins_scenario_command_test" / "report";
  std::filesystem::remove_all(dir);
  // --no-sigma: the report without covariances (no σ, no NEES figure).
  EXPECT_EQ(runGvins({"scenario", kCiGins, "--out", (dir / "a").string(), "--no-sigma"}), kExitOk);
  const YAML::Node j = YAML::LoadFile((dir / "a" / "report" / "report.json").string());
  EXPECT_FALSE(j["sigma"].as<bool>());
  std::vector<std::string> figures;
  for (const YAML::Node& f : j["figures"]) figures.push_back(f["file"].as<std::string>());
  EXPECT_EQ(figures, (std::vector<std::string>{"top_view.png", "position_error.png", "attitude_error.png",
                                               "gnss_fix.png"}));
  EXPECT_TRUE(std::filesystem::exists(dir / "a" / "report" / "report.html"));
  EXPECT_TRUE(std::filesystem::exists(dir / "a" / "report" / "nodes.csv"));
  // The stored bounds (scenarios/bounds/ci_gins.gins.yaml, by summary.json's metric names) and the metrics of the
  // printed table: the bound's ATE is the table's.
  bool found = false;
  for (const YAML::Node& c : j["checks"]) {
    EXPECT_TRUE(c["ok"].as<bool>()) << c["name"].as<std::string>();
    if (c["name"].as<std::string>() != "ate_m") continue;
    found = true;
    EXPECT_EQ(c["measured"].as<double>(), j["metrics"]["ate_m"]["rmse"].as<double>());
  }
  EXPECT_TRUE(found);
  // --no-report: the dataset and the estimate only.
  EXPECT_EQ(runGvins({"scenario", kCiGins, "--out", (dir / "b").string(), "--no-report"}), kExitOk);
  EXPECT_TRUE(std::filesystem::exists(dir / "b" / "estimate" / "trajectory.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "b" / "report"));
}

TEST(ScenarioCommand, BadInputAndUsageExitWith2) {
  EXPECT_EQ(runGvins({"scenario"}), kExitUsage);
  EXPECT_EQ(runGvins({"scenario", "/nonexistent.yaml"}), kExitUsage);
  EXPECT_EQ(runGvins({"scenario", kCiGins, "--seed", "x"}), kExitUsage);
  EXPECT_EQ(runGvins({"scenario", kCiGins, "--bogus"}), kExitUsage);
  EXPECT_EQ(runGvins({"scenario", kCiGins, "--config", "/nonexistent.yaml"}), kExitUsage);
  EXPECT_EQ(runGvins({"scenario", "--help"}), kExitOk);
}

}  // namespace
}  // namespace gvins::tools
