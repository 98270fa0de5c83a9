// Replays the committed fuzz corpus (tests/fuzz/corpus/<target>/: seeds and every input a fuzz run found a
// problem with) through every reader's entry point, so CI (also under ASan/UBSan) keeps what fuzzing found.
// Also checks that each YAML reader turns a list or map used as a key, a duplicate key and a file that is
// not a map into InputError (they aborted with an uncaught YAML::TypedBadConversion before).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iterator>

#include "fuzz_entry_points.h"
#include "gvins/common/error.h"
#include "gvins/common/io/yaml_strict.h"
#include "gvins/estimator/frontend/frontend_config.h"
#include "gvins/estimator/gins_config.h"
#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/scenario.h"
#include "../common/file_contents.h"

namespace gvins {
namespace {

namespace fs = std::filesystem;

TEST(FuzzCorpus, EveryTargetHasSeedsAndReplaysThemWithoutCrashing) {
  const fs::path root = fs::path(GVINS_FUZZ_CORPUS_DIR);
  std::size_t total = 0;
  std::vector<fuzz::Target> all = fuzz::fileTargets();
  all.insert(all.end(), fuzz::configTargets().begin(), fuzz::configTargets().end());
  for (const fuzz::Target& t : all) {
    const fs::path dir = root / t.name;
    ASSERT_TRUE(fs::is_directory(dir)) << dir;
    std::size_t n = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
      if (!e.is_regular_file()) continue;
      SCOPED_TRACE(e.path().string());
      const std::string bytes = test::fileBytes(e.path());
      // A crash or sanitizer report ends the test; an exception other than InputError fails it.
      EXPECT_NO_THROW(t.run(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
      ++n;
    }
    EXPECT_GT(n, 0u) << t.name << " has no corpus";
    total += n;
  }
  EXPECT_GT(total, all.size());
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

void expectError(const std::function<void()>& f, std::initializer_list<const char*> parts) {
  const std::string msg = errorOf(f);
  for (const char* p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << msg << "' lacks '" << p << "'";
}

TEST(YamlReaders, EstimatorConfigRejectsBadKeys) {
  auto parse = [](const std::string& text) { return [text] { parseGinsConfig(text, "gins.yaml"); }; };
  expectError(parse("window:\n  [1, 2]: 3\n"), {"gins.yaml:2:", "window", "not a list or a map"});
  expectError(parse("{a: 1}: 2\n"), {"gins.yaml:1:", "not a list or a map"});
  expectError(parse("output:\n  decimation: 1\noutput:\n  decimation: 2\n"),
              {"gins.yaml:3:", "output", "duplicate key", "line 1"});
  expectError(parse("output:\n  decimation: 1\n  decimation: 2\n"),
              {"gins.yaml:3:", "output.decimation", "duplicate key", "line 2"});
  expectError(parse("widnow: {}\n"), {"gins.yaml:1:", "widnow", "unknown key", "did you mean 'window'"});
  expectError(parse("- 1\n"), {"gins.yaml", "must be a map"});
  expectError(parse("window:\n\tsize: 3\n"), {"gins.yaml:2:", "YAML"});
}

TEST(YamlReaders, FrontendConfigRejectsBadKeys) {
  auto load = [](const std::string& text) {
    return [text] { loadFrontendConfig(yaml_strict::parse(text, "fe.yaml"), "fe.yaml"); };
  };
  expectError(load("detector:\n  [x]: 1\n"), {"fe.yaml:2:", "frontend.detector", "not a list or a map"});
  expectError(load("detector:\n  max_features: 100\n  max_features: 200\n"),
              {"fe.yaml:3:", "frontend.detector.max_features", "duplicate key", "line 2"});
  expectError(load("detector:\n  max_feature: 100\n"),
              {"fe.yaml:2:", "max_feature", "unknown key", "did you mean 'max_features'"});
  expectError(load("detector:\n  max_features: [1]\n"), {"fe.yaml:2:", "frontend.detector.max_features", "integer"});
  expectError(load("trackr: {}\n"), {"fe.yaml:1:", "did you mean 'tracker'"});
}

TEST(YamlReaders, ScenarioRejectsBadKeys) {
  const std::string base = test::fileBytes(fs::path(GVINS_SOURCE_DIR) / "scenarios" / "ci_gins.yaml");
  const std::string next_line = std::to_string(std::count(base.begin(), base.end(), '\n') + 1) + ":";
  auto parse = [](const std::string& text) { return [text] { sim::parseScenario(text, "sc.yaml", ""); }; };
  // The shipped file parses, so that the cases below fail for their own reason.
  EXPECT_EQ(errorOf([&] { sim::parseScenario(base, "sc.yaml", ""); }), "<no error>");
  expectError(parse(base + "[a]: 1\n"), {("sc.yaml:" + next_line).c_str(), "not a list or a map"});
  // The first `name:` is after the file's header comment: its line, counted in the shipped file.
  const std::string name_line =
      "line " + std::to_string(std::count(base.begin(), base.begin() + static_cast<std::ptrdiff_t>(base.find("\nname:")),
                                          '\n') + 2);
  expectError(parse(base + "name: u\n"), {("sc.yaml:" + next_line).c_str(), "name", "duplicate key", name_line.c_str()});
  expectError(parse(base + "expcet: {}\n"), {("sc.yaml:" + next_line).c_str(), "expcet", "did you mean 'expect'"});
  expectError(parse("[1, 2]\n"), {"sc.yaml", "map"});
}

TEST(YamlReaders, CameraConfigRejectsBadKeys) {
  auto load = [](const std::string& text) {
    return [text] { sim::render::loadCameraSimConfig(yaml_strict::parse(text, "cam.yaml"), "cam.yaml", "camera"); };
  };
  expectError(load("width: 640\n[1]: 2\n"), {"cam.yaml:2:", "camera", "not a list or a map"});
  expectError(load("width: 640\nwidth: 320\n"), {"cam.yaml:2:", "camera.width", "duplicate key", "line 1"});
  expectError(load("widht: 640\n"), {"cam.yaml:1:", "camera.widht", "did you mean 'width'"});
}

}  // namespace
}  // namespace gvins
