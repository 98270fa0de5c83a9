// `gvins eval` end to end (in-process): help, table, JSON that parses back to the same numbers, exit code 2
// with file:line messages on bad input, and the shipped example files tests/data/eval/.
#include "gvins/tools/eval_command.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "cli_capture.h"
#include "eval_test_trajectories.h"
#include "gvins/common/io/tum_trajectory.h"
#include "gvins/tools/trajectory_metrics.h"
#include "../common/scratch_dir.h"

namespace gvins::tools {
namespace {

using RunResult = test::CliResult;

RunResult run(const Args& args) { return test::runCapturing(runEvalCommand, args); }

// Minimal JSON reader for the test: flattens numbers into "a.b[2].c" -> value; strings into `strings`.
class FlatJson {
 public:
  explicit FlatJson(const std::string& text) : s_(text) {
    value("");
    skip();
    ok_ = ok_ && pos_ == s_.size();
  }
  bool ok() const { return ok_; }
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> strings;

 private:
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  std::string str() {
    std::string r;
    if (!eat('"')) {
      ok_ = false;
      return r;
    }
    while (pos_ < s_.size() && s_[pos_] != '"') r += s_[pos_++];
    ++pos_;
    return r;
  }
  void value(const std::string& path) {
    skip();
    if (!ok_ || pos_ >= s_.size()) {
      ok_ = false;
      return;
    }
    if (eat('{')) {
      if (eat('}')) return;
      do {
        const std::string key = str();
        if (!eat(':')) ok_ = false;
        value(path.empty() ? key : path + "." + key);
      } while (ok_ && eat(','));
      if (!eat('}')) ok_ = false;
    } else if (eat('[')) {
      if (eat(']')) return;
      int i = 0;
      do {
        value(path + "[" + std::to_string(i++) + "]");
      } while (ok_ && eat(','));
      if (!eat(']')) ok_ = false;
    } else if (s_[pos_] == '"') {
      strings[path] = str();
    } else {
      char* end = nullptr;
      const double v = std::strtod(s_.c_str() + pos_, &end);
      if (end == s_.c_str() + pos_) {
        ok_ = false;
        return;
      }
      pos_ = static_cast<std::size_t>(end - s_.c_str());
      numbers[path] = v;
    }
  }
  const std::string& s_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

std::string dataFile(const char* name) { return std::string(GVINS_TEST_DATA_DIR) + "/eval/" + name; }

std::string writeTemp(const std::string& name, const std::string& content) {
  const std::string dir = test::scratchPath("eval_command");  // kept, so one test's files stay side by side
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << content;
  return path;
}

TEST(EvalCommand, HelpExitsZero) {
  const RunResult r = run({"--help"});
  EXPECT_EQ(r.code, kExitOk);
  EXPECT_NE(r.out.find("usage: gvins eval --truth FILE --est FILE"), std::string::npos);
}

TEST(EvalCommand, ShippedExampleTable) {
  const RunResult r = run({"--truth", dataFile("truth.txt"), "--est", dataFile("estimate.txt"), "--align", "se3"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.out.find("alignment se3"), std::string::npos);
  EXPECT_NE(r.out.find("ATE (m)"), std::string::npos);
  EXPECT_NE(r.out.find("RTE 200 m (%)"), std::string::npos);
}

TEST(EvalCommand, JsonParsesBackToTheSameNumbers) {
  const RunResult r = run({"--truth", dataFile("truth.txt"), "--est", dataFile("estimate.txt"), "--align", "sim3",
                           "--json", "--outage", "357100:20", "--distances", "50,100", "--evo-rpe"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  const FlatJson j(r.out);
  ASSERT_TRUE(j.ok()) << r.out;
  // The same evaluation through the library: %.17g must give back the identical doubles.
  const auto truth = readTumTrajectory(dataFile("truth.txt"));
  const auto est = readTumTrajectory(dataFile("estimate.txt"));
  EvalOptions opt;
  opt.alignment = AlignmentMode::kSim3;
  opt.relative.distances_m = {50.0, 100.0};
  opt.outages = {{fromWeekSow(0, 357100.0), secondsToNs(20.0)}};
  opt.evo_consecutive = true;
  const EvalResult e = evaluateTrajectories(truth, est, opt);
  EXPECT_EQ(j.strings.at("alignment.mode"), "sim3");
  EXPECT_EQ(j.numbers.at("n_matched"), static_cast<double>(e.n_matched));
  EXPECT_EQ(j.numbers.at("alignment.scale"), e.transform.scale);
  EXPECT_EQ(j.numbers.at("alignment.rotation[5]"), e.transform.R(1, 2));
  EXPECT_EQ(j.numbers.at("alignment.translation[2]"), e.transform.t.z());
  EXPECT_EQ(j.numbers.at("ate_m.rmse"), e.ate_m.rmse);
  EXPECT_EQ(j.numbers.at("ate_m.median"), e.ate_m.median);
  EXPECT_EQ(j.numbers.at("ate_m.sse"), e.ate_m.sse);
  EXPECT_EQ(j.numbers.at("are_deg.max"), e.are_deg.max);
  EXPECT_EQ(j.numbers.at("attitude_deg.yaw.rmse"), e.attitude.yaw.rmse);
  EXPECT_EQ(j.numbers.at("position_unaligned_m.horizontal.rmse"), e.position_unaligned.horizontal.rmse);
  EXPECT_EQ(j.numbers.at("relative[1].distance_m"), 100.0);
  EXPECT_EQ(j.numbers.at("relative[1].pairs"), static_cast<double>(e.relative[1].pairs.size()));
  EXPECT_EQ(j.numbers.at("relative[0].rte_percent.mean"), e.relative[0].rte_percent.mean);
  EXPECT_EQ(j.numbers.at("relative[1].rre_deg.median"), e.relative[1].rre_deg.median);
  EXPECT_EQ(j.numbers.at("outages.intervals[0].max_horizontal_m"), e.outages.outages[0].max_horizontal_m);
  EXPECT_EQ(j.numbers.at("outages.intervals[0].start_s"), 357100.0);
  EXPECT_EQ(j.numbers.at("outages.rms_max_horizontal_m"), e.outages.rms_max_horizontal_m);
  EXPECT_EQ(j.numbers.at("relative_evo_consecutive[1].rte_percent.rmse"),
            e.relative_evo_consecutive[1].rte_percent.rmse);
  EXPECT_GT(e.relative[0].pairs.size(), 100u);
}

TEST(EvalCommand, BadTrajectoryFileGivesExitTwoWithFileLine) {
  const std::string bad = writeTemp("eval_bad.txt", "# t x y z qx qy qz qw\n1 0 0 0 0 0 0 1\n2 0 0 0 0 0 1\n");
  const RunResult r = run({"--truth", dataFile("truth.txt"), "--est", bad});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_NE(r.err.find(bad + ":3: expected 8 fields"), std::string::npos) << r.err;
  const std::string nan = writeTemp("eval_nan.txt", "1 0 0 0 0 0 0 1\n2 0 nan 0 0 0 0 1\n");
  const RunResult r2 = run({"--truth", nan, "--est", dataFile("estimate.txt")});
  EXPECT_EQ(r2.code, kExitUsage);
  EXPECT_NE(r2.err.find(nan + ":2: y: value is not finite"), std::string::npos) << r2.err;
  const std::string dup = writeTemp("eval_dup.txt", "1 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n");
  const RunResult r3 = run({"--truth", dup, "--est", dataFile("estimate.txt")});
  EXPECT_EQ(r3.code, kExitUsage);
  EXPECT_NE(r3.err.find(dup + ":2: t: duplicate timestamp"), std::string::npos) << r3.err;
}

TEST(EvalCommand, BadUsageGivesExitTwo) {
  EXPECT_EQ(run({"--truth", dataFile("truth.txt")}).code, kExitUsage);
  EXPECT_EQ(run({"--truth", "/nonexistent/truth.txt", "--est", dataFile("estimate.txt")}).code, kExitUsage);
  const RunResult a = run({"--truth", dataFile("truth.txt"), "--est", dataFile("estimate.txt"), "--align", "foo"});
  EXPECT_EQ(a.code, kExitUsage);
  EXPECT_NE(a.err.find("--align: unknown alignment 'foo'"), std::string::npos) << a.err;
  EXPECT_EQ(run({"--truth", dataFile("truth.txt"), "--est", dataFile("estimate.txt"), "--bogus", "1"}).code,
            kExitUsage);
  EXPECT_EQ(run({"--truth", dataFile("truth.txt"), "--est", dataFile("estimate.txt"), "--max-dt", "x"}).code,
            kExitUsage);
  EXPECT_EQ(run({"--truth", dataFile("truth.txt"), "--est", dataFile("estimate.txt"), "--distances", "50,-1"}).code,
            kExitUsage);
  // No overlap in time: nothing associates.
  const std::string far = writeTemp("eval_far.txt", "1 0 0 0 0 0 0 1\n2 1 0 0 0 0 0 1\n");
  EXPECT_EQ(run({"--truth", dataFile("truth.txt"), "--est", far}).code, kExitUsage);
}

TEST(EvalCommand, BadOutageFileNamesLineAndField) {
  const std::string f = writeTemp("eval_outages.txt", "# start duration\n357100 20\n357200 abc\n");
  const RunResult r = run({"--truth", dataFile("truth.txt"), "--est", dataFile("estimate.txt"), "--outages", f});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_NE(r.err.find(f + ":3: duration_s: not a valid number"), std::string::npos) << r.err;
  const std::string g = writeTemp("eval_outages_ok.txt", "357100 20 # first\n357230 30\n");
  const RunResult ok = run({"--truth", dataFile("truth.txt"), "--est", dataFile("estimate.txt"), "--outages", g});
  EXPECT_EQ(ok.code, kExitOk) << ok.err;
  EXPECT_NE(ok.out.find("RMS of the per-outage maxima"), std::string::npos);
}

TEST(EvalShippedData, FilesMatchTheGenerator) {
  const auto truth = testdata::makeExampleTruth();
  const auto est = testdata::makeExampleEstimate(truth);
  if (std::getenv("GVINS_WRITE_EVAL_DATA") != nullptr) {
    writeTumTrajectory(dataFile("truth.txt"), truth,
                       "gvins example truth (tests/tools/eval_test_trajectories.h): t x y z qx qy qz qw");
    writeTumTrajectory(dataFile("estimate.txt"), est,
                       "gvins example estimate (tests/tools/eval_test_trajectories.h): t x y z qx qy qz qw");
  }
  const auto truth_file = readTumTrajectory(dataFile("truth.txt"));
  const auto est_file = readTumTrajectory(dataFile("estimate.txt"));
  ASSERT_EQ(truth_file.size(), truth.size());
  ASSERT_EQ(est_file.size(), est.size());
  for (std::size_t k = 0; k < truth.size(); ++k) {
    EXPECT_EQ(truth_file[k].t, truth[k].t);
    EXPECT_LT((truth_file[k].p - truth[k].p).norm(), 1e-6);
  }
  for (std::size_t k = 0; k < est.size(); ++k) {
    EXPECT_EQ(est_file[k].t, est[k].t);
    EXPECT_LT((est_file[k].p - est[k].p).norm(), 1e-6);
    EXPECT_LT(est_file[k].q.angularDistance(est[k].q), 1e-8);
  }
}

}  // namespace
}  // namespace gvins::tools
