// `gvins simulate --render-cache DIR` / GVINS_RENDER_CACHE: the frames are stored once and reused, also under another
// --seed (image noise follows seeds.camera), and the written PNGs are the same with and without the cache.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "gvins/common/error.h"
#include "gvins/tools/render_cache_option.h"
#include "gvins/tools/subcommands.h"
#include "../simulator/short_camera_scenario.h"
#include "../scenario/require_gl.h"

namespace gvins::tools {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// cam0/*.png of a dataset folder, by name.
std::map<std::string, std::string> frames(const fs::path& data) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(data / "cam0")) out[e.path().filename().string()] = slurp(e.path());
  return out;
}

size_t cacheFiles(const fs::path& dir) {
  size_t n = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.is_regular_file() && e.path().extension() == ".frame";
  return n;
}

TEST(RenderCacheCommand, OptionBeatsTheEnvironmentVariable) {
  unsetenv(kRenderCacheEnv);
  EXPECT_EQ(renderCacheFolder(std::nullopt), "");
  EXPECT_EQ(renderCacheFolder(std::string("/a")), "/a");
  setenv(kRenderCacheEnv, "/from/env", 1);
  EXPECT_EQ(renderCacheFolder(std::nullopt), "/from/env");
  EXPECT_EQ(renderCacheFolder(std::string("/a")), "/a");
  unsetenv(kRenderCacheEnv);
  sim::render::RenderCache::Stats stats;
  stats.hits = 9;
  stats.misses = 1;
  EXPECT_NE(formatRenderCacheStats("/c", stats).find("9 hits, 1 misses"), std::string::npos);
  EXPECT_NE(formatRenderCacheStats("/c", stats).find("hit rate 90.0 %"), std::string::npos);
}

TEST(RenderCacheCommand, SimulateStoresOnceAndReusesAcrossSensorSeeds) {
  GVINS_REQUIRE_GL();
  const fs::path out = fs::temp_directory_path() / "gvins_render_cache_command_test";
  fs::remove_all(out);
  fs::create_directories(out);
  YAML::Node scenario = test::shortCameraScenarioYaml();
  scenario["scene"] = std::string(GVINS_SOURCE_DIR) + "/scenes/campus/scene.yaml";
  scenario["route"]["segments"][0]["length_m"] = 10;
  const fs::path scenario_file = out / "ci_camera_short.yaml";
  {
    YAML::Emitter e;
    e << scenario;
    std::ofstream(scenario_file) << e.c_str() << "\n";
  }
  const fs::path cache = out / "cache";
  unsetenv(kRenderCacheEnv);
  ASSERT_EQ(runGvins({"simulate", scenario_file.string(), "--out", (out / "plain").string(), "--quiet"}), kExitOk);
  EXPECT_EQ(cacheFiles(cache), 0u);  // off unless asked for
  const auto plain = frames(out / "plain");
  ASSERT_GE(plain.size(), 10u);

  ASSERT_EQ(runGvins({"simulate", scenario_file.string(), "--render-cache", cache.string(), "--out",
                      (out / "first").string(), "--quiet"}),
            kExitOk);
  EXPECT_EQ(cacheFiles(cache), plain.size());
  EXPECT_EQ(frames(out / "first"), plain);
  const auto stamp = fs::last_write_time(fs::recursive_directory_iterator(cache)->path());

  // Another sensor seed through the environment variable: the same frames, all from the cache (no file rewritten).
  setenv(kRenderCacheEnv, cache.string().c_str(), 1);
  ASSERT_EQ(runGvins({"simulate", scenario_file.string(), "--seed", "5", "--out", (out / "seed5").string(), "--quiet"}),
            kExitOk);
  unsetenv(kRenderCacheEnv);
  EXPECT_EQ(cacheFiles(cache), plain.size());
  EXPECT_EQ(frames(out / "seed5"), plain);
  EXPECT_NE(slurp(out / "seed5" / "imu.txt"), slurp(out / "plain" / "imu.txt"));  // the seed did change the IMU
  EXPECT_EQ(fs::last_write_time(fs::recursive_directory_iterator(cache)->path()), stamp);
  const YAML::Node manifest = YAML::LoadFile((out / "seed5" / "manifest.yaml").string());
  EXPECT_EQ(manifest["seeds"]["sensors"].as<uint64_t>(), 5u);
  EXPECT_EQ(manifest["seeds"]["camera"].as<uint64_t>(), 1u);
  fs::remove_all(out);
}

}  // namespace
}  // namespace gvins::tools
