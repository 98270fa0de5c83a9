// The render cache (render_cache.h): a cached frame is byte-identical to a rendered one (image, depth, mask,
// auto-exposure state); any change of what determines a frame is a miss; a bad file is never used; the image noise
// follows seeds.camera and not the IMU/GNSS sensor seed, so a study over --seed reuses the frames.
#include "gvins/simulator/render/render_cache.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "gvins/common/rotation.h"
#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/render/camera_simulator.h"
#include "../scenario/require_gl.h"
#include "render_test_scene.h"
#include "short_camera_scenario.h"

namespace gvins::sim::render {
namespace {

namespace fs = std::filesystem;

using testing::lookNorth;

// Body pose moving along the wall; with T_b_c the camera looks at the markers.
PoseFunction bodyPose(double dx = 0.0) {
  return [dx](TimeNs t) {
    const double s = static_cast<double>(t) * 1e-9;
    return lookNorth({1.0 + 0.5 * s + dx, -0.4, 0.3}, {0.03, -0.05 + 0.2 * s, 0.08});
  };
}

// The auto-exposure makes each frame depend on the one before; a cache hit must restore that state as a render
// does.
CameraSimConfig config() { return testing::distortedAutoExposureCamera(); }

struct FrameSetup {
  std::shared_ptr<const Scene> scene;
  CameraSimConfig config = render::config();
  uint64_t seed = 7;
  TimeNs origin = 0;
  PoseFunction pose = bodyPose();
};

constexpr TimeNs kTimes[] = {100'000'000, 200'000'000, 300'000'000};

std::vector<CameraFrame> renderAll(const FrameSetup& s, const std::shared_ptr<RenderCache>& cache,
                                   RenderCache::Stats* stats = nullptr) {
  CameraSimulator sim(s.scene, s.config, s.seed, s.origin);
  sim.setRenderCache(cache);
  std::vector<CameraFrame> frames;
  for (TimeNs t : kTimes) frames.push_back(*sim.render(t, s.pose));
  if (stats != nullptr) *stats = sim.cacheStats();
  return frames;
}

void expectSameFrames(const std::vector<CameraFrame>& a, const std::vector<CameraFrame>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].image->pixels, b[i].image->pixels) << "frame " << i;
    EXPECT_EQ(a[i].depth, b[i].depth) << "frame " << i;
    EXPECT_EQ(a[i].mask, b[i].mask) << "frame " << i;
    EXPECT_EQ(a[i].exposure_ms, b[i].exposure_ms) << "frame " << i;
    EXPECT_EQ(a[i].gain, b[i].gain) << "frame " << i;
    EXPECT_TRUE(a[i].T_w_c.isApprox(b[i].T_w_c, 0.0)) << "frame " << i;
  }
}

class RenderCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    GVINS_REQUIRE_GL();
    // Folders of their own per test: CTest runs the tests of this fixture in parallel processes.
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    scene_dir_ = testing::freshDir("cache_scene_" + name);
    setup_.scene = std::make_shared<Scene>(loadScene(testing::writeMarkerScene(scene_dir_).string()));
    cache_dir_ = testing::freshDir("cache_" + name);
  }
  fs::path scene_dir_, cache_dir_;
  FrameSetup setup_;
};

TEST_F(RenderCacheTest, CachedFramesAreIdenticalToRenderedOnes) {
  const std::vector<CameraFrame> uncached = renderAll(setup_, nullptr);
  EXPECT_NE(uncached[0].exposure_ms, uncached[2].exposure_ms);  // auto-exposure moved: its state is exercised
  RenderCache::Stats first, second;
  const std::vector<CameraFrame> stored = renderAll(setup_, std::make_shared<RenderCache>(cache_dir_.string()), &first);
  EXPECT_EQ(first.hits, 0u);
  EXPECT_EQ(first.misses, 3u);
  EXPECT_EQ(first.stores, 3u);
  expectSameFrames(uncached, stored);
  // Another process's view: a new cache object on the same folder.
  const std::vector<CameraFrame> loaded = renderAll(setup_, std::make_shared<RenderCache>(cache_dir_.string()), &second);
  EXPECT_EQ(second.hits, 3u);
  EXPECT_EQ(second.misses, 0u);
  EXPECT_EQ(second.stores, 0u);
  expectSameFrames(uncached, loaded);
}

TEST_F(RenderCacheTest, AnyChangeOfTheKeyIsAMiss) {
  renderAll(setup_, std::make_shared<RenderCache>(cache_dir_.string()));
  const fs::path other_scene_dir = testing::freshDir("cache_scene_other");
  auto other_scene = std::make_shared<Scene>(
      loadScene(testing::writeMarkerScene(other_scene_dir, 0.6, true, 0.12).string()));  // wall albedo 0.1 -> 0.12
  const std::vector<std::pair<const char*, std::function<void(FrameSetup*)>>> changes = {
      {"nothing (control: must hit)", [](FrameSetup*) {}},
      {"scene contents", [&](FrameSetup* s) { s->scene = other_scene; }},
      {"truth (1 mm)", [](FrameSetup* s) { s->pose = bodyPose(1e-3); }},
      {"fx", [](FrameSetup* s) { s->config.intrinsics.fx += 0.01; }},
      {"cx", [](FrameSetup* s) { s->config.intrinsics.cx += 0.01; }},
      {"k1", [](FrameSetup* s) { s->config.intrinsics.k1 += 1e-4; }},
      {"p2", [](FrameSetup* s) { s->config.intrinsics.p2 = 1e-5; }},
      {"resolution", [](FrameSetup* s) { s->config.intrinsics.width = 162; }},
      {"extrinsic", [](FrameSetup* s) { s->config.T_b_c.translation().x() = 1e-3; }},
      {"td", [](FrameSetup* s) { s->config.td = 1e-4; }},
      {"exposure", [](FrameSetup* s) { s->config.photometric.exposure_ms = 7.0; }},
      {"gain", [](FrameSetup* s) { s->config.photometric.gain = 1.1; }},
      {"vignetting", [](FrameSetup* s) { s->config.photometric.vignetting = 0.3; }},
      {"read noise", [](FrameSetup* s) { s->config.photometric.read_noise = 5.0; }},
      {"noise off", [](FrameSetup* s) { s->config.photometric.noise = false; }},
      {"blur", [](FrameSetup* s) { s->config.blur.subframes = 2; }},
      {"rolling shutter", [](FrameSetup* s) { s->config.rolling_shutter.enabled = true; }},
      {"illumination", [](FrameSetup* s) { s->config.illumination_events.push_back({0.0, 1.0, 0.5, 0.1}); }},
      {"dynamic level", [](FrameSetup* s) { s->config.dynamic_level = DynamicLevel::kLow; }},
      {"no depth output", [](FrameSetup* s) { s->config.output_depth = false; }},
      {"texture filter", [](FrameSetup* s) { s->config.texture_filter = TextureFilter::kBilinearNearestMip; }},
      {"image-noise seed", [](FrameSetup* s) { s->seed = 8; }},
      {"time origin", [](FrameSetup* s) { s->origin = 1000; }},
  };
  for (const auto& [name, change] : changes) {
    SCOPED_TRACE(name);
    FrameSetup s = setup_;
    change(&s);
    RenderCache::Stats stats;
    const std::vector<CameraFrame> frames = renderAll(s, std::make_shared<RenderCache>(cache_dir_.string()), &stats);
    const bool control = std::string(name).rfind("nothing", 0) == 0;
    EXPECT_EQ(stats.hits, control ? 3u : 0u);
    if (!control) {
      // The frames of the changed setup, now cached, come back identical to an uncached render.
      expectSameFrames(frames, renderAll(s, nullptr));
    }
  }
}

TEST_F(RenderCacheTest, TruncatedOrCorruptFilesAreReRenderedNeverUsed) {
  const std::vector<CameraFrame> reference = renderAll(setup_, std::make_shared<RenderCache>(cache_dir_.string()));
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(cache_dir_)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  ASSERT_EQ(files.size(), 3u);  // one file per frame, no temporary left behind
  std::sort(files.begin(), files.end());
  const auto damage = [&](int how) {
    for (size_t i = 0; i < files.size(); ++i) {
      std::fstream f(files[i], std::ios::in | std::ios::out | std::ios::binary);
      if (how == 0) {
        f.close();
        fs::resize_file(files[i], fs::file_size(files[i]) - 100);  // truncated
      } else if (how == 1) {
        f.seekp(100);  // one flipped byte in the image
        f.put('\x5a');
      } else {
        f.close();
        fs::copy_file(files[(i + 1) % files.size()], files[i].string() + ".x");  // another frame's file
        fs::rename(files[i].string() + ".x", files[i]);
      }
    }
  };
  for (int how = 0; how < 3; ++how) {
    SCOPED_TRACE(how == 0 ? "truncated" : how == 1 ? "flipped byte" : "another key's file");
    damage(how);
    RenderCache::Stats stats;
    expectSameFrames(reference, renderAll(setup_, std::make_shared<RenderCache>(cache_dir_.string()), &stats));
    EXPECT_EQ(stats.corrupt, 3u);
    EXPECT_EQ(stats.hits, 0u);
    EXPECT_EQ(stats.stores, 3u);  // rewritten
    RenderCache::Stats again;
    expectSameFrames(reference, renderAll(setup_, std::make_shared<RenderCache>(cache_dir_.string()), &again));
    EXPECT_EQ(again.hits, 3u);
  }
}

TEST_F(RenderCacheTest, AnUnwritableFolderIsAClearError) {
  const fs::path file = cache_dir_ / "not_a_folder";
  std::ofstream(file) << "x";
  try {
    RenderCache cache((file / "sub").string());
    FAIL() << "accepted a cache folder below a file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not_a_folder/sub"), std::string::npos) << e.what();
  }
}

// Scenario level: --seed (the IMU/GNSS noise) leaves the frames alone, seeds.camera changes them, and a second run
// with another --seed takes every frame from the cache.
TEST(RenderCacheScenario, SensorSeedsShareFramesCameraSeedDoesNot) {
  GVINS_REQUIRE_GL();
  const auto frames = [](const Scenario& sc, RenderCache::Stats* stats = nullptr) {
    const Simulator sim(sc);
    CameraMeasurementStream stream(sim);
    std::vector<std::vector<uint8_t>> images;
    while (std::optional<Measurement> m = stream.next()) {
      if (const auto* f = std::get_if<ImageFrame>(&*m)) images.push_back(f->image->pixels);
    }
    if (stats != nullptr) *stats = stream.camera().cacheStats();
    return images;
  };
  YAML::Node yaml = test::shortCameraScenarioYaml();
  yaml["route"]["segments"][0]["length_m"] = 10;  // the shortest segment the limits allow: ~24 frames
  YAML::Emitter e;
  e << yaml;
  Scenario a = parseScenario(e.c_str(), "ci_camera_short.yaml", GVINS_SOURCE_DIR);
  EXPECT_EQ(a.camera_seed, a.world_seed);  // default: the world seed
  Scenario b = a;
  b.seed = a.seed + 1;  // what --seed does
  Scenario c = a;
  c.camera_seed = a.camera_seed + 1;  // seeds.camera
  const auto fa = frames(a);
  ASSERT_GE(fa.size(), 5u);
  EXPECT_EQ(frames(b), fa);
  EXPECT_NE(frames(c), fa);

  const fs::path dir = testing::freshDir("cache_scenario");
  a.render_cache = b.render_cache = dir.string();
  RenderCache::Stats first, second;
  EXPECT_EQ(frames(a, &first), fa);
  EXPECT_EQ(first.hits, 0u);
  EXPECT_EQ(frames(b, &second), fa);
  EXPECT_EQ(second.hits, fa.size());
  EXPECT_EQ(second.misses, 0u);
}

TEST(RenderCacheScenario, CameraSeedIsReadStrictly) {
  YAML::Node yaml = test::shortCameraScenarioYaml();
  yaml["seeds"]["camera"] = 42;
  YAML::Emitter e;
  e << yaml;
  const Scenario s = parseScenario(e.c_str(), "ci_camera_short.yaml", GVINS_SOURCE_DIR);
  EXPECT_EQ(s.camera_seed, 42u);
  EXPECT_EQ(s.world_seed, 1u);
  yaml["seeds"]["camera"] = "-3";
  YAML::Emitter bad;
  bad << yaml;
  EXPECT_THROW(parseScenario(bad.c_str(), "ci_camera_short.yaml", GVINS_SOURCE_DIR), InputError);
}

}  // namespace
}  // namespace gvins::sim::render
