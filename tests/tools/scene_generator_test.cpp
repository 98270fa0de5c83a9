#include "gvins/tools/scene_generator.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "gvins/simulator/render/scene.h"

namespace gvins::tools {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> readTree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    files[fs::relative(entry.path(), root).string()] =
        std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return files;
}

fs::path generate(const std::string& name, uint64_t seed) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  generateObjects(dir.string(), seed);
  for (const std::string& scene : shippedSceneNames()) generateScene(dir.string(), scene, seed);
  return dir;
}

TEST(SceneGenerator, DeterministicAndMatchesTheShippedScenes) {
  const auto a = readTree(generate("gvins_scenegen_a", 1));
  const auto b = readTree(generate("gvins_scenegen_b", 1));
  const auto c = readTree(generate("gvins_scenegen_c", 2));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // The committed scenes/ are exactly the generator's output (seed 1): regenerable, nothing edited by hand.
  std::map<std::string, std::string> shipped = readTree(fs::path(GVINS_SOURCE_DIR) / "scenes");
  shipped.erase("README.md");
  EXPECT_EQ(shipped.size(), a.size());
  for (const auto& [file, bytes] : a) EXPECT_TRUE(shipped.count(file) && shipped[file] == bytes) << file;
}

TEST(SceneGenerator, ShippedScenesLoadWithinTheBudget) {
  for (const std::string& name : shippedSceneNames()) {
    const fs::path dir = fs::path(GVINS_SOURCE_DIR) / "scenes" / name;
    const sim::render::Scene scene = sim::render::loadScene((dir / "scene.yaml").string());
    EXPECT_LE(scene.triangleCount(), 50'000u) << name;
    // The textureless corridor (stress case "textureless walls") is plain boxes without moving objects by design.
    if (name != "plain_corridor") {
      EXPECT_GE(scene.triangleCount(), 1'000u) << name;
      EXPECT_GE(scene.moving.size(), 9u) << name;
    } else {
      EXPECT_TRUE(scene.moving.empty());
    }
    size_t bytes = 0;
    for (const auto& entry : fs::directory_iterator(dir)) bytes += entry.file_size();
    EXPECT_LE(bytes, 4u << 20) << name;  // a few MB at most
    for (const sim::render::StaticInstance& s : scene.statics) {
      for (const sim::render::Material& m : s.model->materials) {
        if (m.texture) {
          EXPECT_LE(m.texture->width, 1024) << m.texture->source;
        }
      }
    }
  }
  EXPECT_FALSE(sim::render::loadScene((fs::path(GVINS_SOURCE_DIR) / "scenes/corridor_tunnel/scene.yaml").string())
                   .light_zones.empty());
}

}  // namespace
}  // namespace gvins::tools
