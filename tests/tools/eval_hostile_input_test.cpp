// `gvins eval` on mutated trajectories: every number it prints is finite or it refuses with exit 2 and a
// message naming what is wrong; out-of-range options are errors naming the option, never an abort.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_capture.h"
#include "gvins/tools/eval_command.h"
#include "../common/scratch_dir.h"

namespace gvins::tools {
namespace {

using test::CliResult;

CliResult runEval(const Args& args) { return test::runCapturing(runEvalCommand, args); }

/// A TUM file of a 1 Hz straight drive at `speed` m/s along x (0: standing still), positions shifted by `offset`.
std::string writeTum(const std::string& name, int poses, double speed, double offset = 0.0) {
  const std::string dir = test::scratchPath("eval_hostile");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "w");
  for (int i = 0; i < poses; ++i)
    std::fprintf(f, "%.3f %.17g %.17g 0 0 0 0 1\n", 1000.0 + i, speed * i + offset, offset);
  std::fclose(f);
  return path;
}

bool allFinite(const std::string& text) {
  for (const char* bad : {"inf", "nan", "INF", "NAN"})
    if (text.find(bad) != std::string::npos) return false;
  return true;
}

TEST(EvalHostileInput, HugeMaxDtIsARangeErrorNotAnAbort) {
  // Before: 1e10 s overflowed the nanosecond conversion and aborted in the association (SIGABRT).
  const std::string truth = writeTum("truth.txt", 50, 2.0);
  for (const char* v : {"1e10", "1e300", "86401"}) {
    const CliResult r = runEval({"--truth", truth, "--est", truth, "--max-dt", v});
    EXPECT_EQ(r.code, 2) << v;
    EXPECT_NE(r.err.find("--max-dt"), std::string::npos) << r.err;
  }
  EXPECT_EQ(runEval({"--truth", truth, "--est", truth, "--max-dt", "86400"}).code, 0);
}

TEST(EvalHostileInput, DegenerateTrajectoriesAreRefusedOrFinite) {
  const std::string truth = writeTum("truth.txt", 50, 2.0);
  struct Case {
    const char* what;
    std::string est;
    std::vector<std::string> extra;
  };
  const std::vector<Case> cases = {
      {"single pose", writeTum("single.txt", 1, 2.0), {}},
      {"positions of 1e300 m", writeTum("huge.txt", 50, 2.0, 1e300), {}},
      {"positions of 1e160 m", writeTum("big.txt", 50, 2.0, 1e160), {}},
      {"standing still, sim3", writeTum("still.txt", 50, 0.0), {"--align", "sim3"}},
      {"standing still, posyaw", writeTum("still.txt", 50, 0.0), {"--align", "posyaw"}},
      {"standing still, origin", writeTum("still.txt", 50, 0.0), {"--align", "origin"}},
  };
  for (const Case& c : cases) {
    Args args = {"--truth", truth, "--est", c.est};
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    for (const bool json : {false, true}) {
      Args a = args;
      if (json) a.push_back("--json");
      const CliResult r = runEval(a);
      if (r.code == 0) {
        EXPECT_TRUE(allFinite(r.out)) << c.what << " printed non-finite metrics with exit 0:\n" << r.out;
      } else {
        EXPECT_EQ(r.code, 2) << c.what;
        EXPECT_FALSE(r.err.empty()) << c.what;
      }
    }
  }
  // A single pose cannot be evaluated, whatever the association gives.
  const CliResult single = runEval({"--truth", truth, "--est", writeTum("single.txt", 1, 2.0)});
  EXPECT_EQ(single.code, 2);
  EXPECT_NE(single.err.find("only one pose"), std::string::npos) << single.err;
}

}  // namespace
}  // namespace gvins::tools
