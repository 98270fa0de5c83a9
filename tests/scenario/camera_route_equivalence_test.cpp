// The two routes of a camera run give bit-identical results: `gvins scenario` (frames rendered in-process by
// CameraMeasurementStream, sensors from Simulator::sensors()) and `gvins simulate` + `gvins run` (frames written
// as 8-bit PNGs by writeDataset, read back by DatasetReader and loadFrameImage, sensors.yaml read back), both
// configured by runConfigForDataset + applyMode. PNG is lossless for 8-bit frames, so any difference is a route
// that disagrees (a setting, a stamp, a camera parameter written with fewer digits).
//
// ci_camera, shortened (30 m at 2.5 m/s after a 10 s static start) and at half its resolution (320x256, same field
// of view) so that rendering it twice stays cheap; 10 Hz, and the front-end's pixel thresholds halved with the
// resolution (by both routes alike), so that the camera takes part in the window as in ci_camera. Modes gvins and
// vins (vins resolves the front-end's settings and its GNSS period differently), the configurations compared too.
//
// By hand, every shipped camera scenario at full length and resolution (minutes each):
//   GVINS_ROUTE_FULL_LENGTH=1 build/release/tests/gvins_camera_scenario_tests --gtest_filter='*CameraRoute*'
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "../simulator/short_camera_scenario.h"
#include "gvins/common/io/dataset_reader.h"
#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/scenario.h"
#include "gvins/simulator/simulator.h"
#include "gvins/tools/gins_runner.h"
#include "gvins/tools/run_config.h"
#include "require_gl.h"
#include "../common/scratch_dir.h"

namespace gvins {
namespace {

sim::Scenario shortCiCamera() {
  // The shortened ci_camera of the camera wiring tests, longer and at ci_camera's frame rate and td.
  YAML::Node n = test::shortCameraScenarioYaml();
  n["route"]["segments"][0]["length_m"] = 30;
  n["route"]["segments"][0]["speed_mps"] = 2.5;
  n["route"]["static_end_s"] = 3;
  n["sensors"]["camera"]["rate_hz"] = 10;
  n["sensors"]["camera"]["td_ms"] = 0;
  YAML::Emitter e;
  e << n;
  return sim::parseScenario(e.c_str(), "ci_camera_short_320.yaml", GVINS_SOURCE_DIR);
}

/// The keyframe and triangulation parallax thresholds for half the resolution of ci_camera.
void halfResolutionThresholds(FrontendConfig* frontend) {
  frontend->keyframe.min_parallax_px /= 2.0;
  frontend->keyframe.triangulation_parallax_px /= 2.0;
}

void expectBitIdentical(const tools::GinsRunResult& a, const tools::GinsRunResult& b) {
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (size_t i = 0; i < a.trajectory.size(); ++i) {
    const StampedPose& p = a.trajectory[i];
    const StampedPose& q = b.trajectory[i];
    ASSERT_EQ(p.t, q.t) << i;
    ASSERT_EQ(std::memcmp(p.p.data(), q.p.data(), sizeof(double) * 3), 0) << "pose " << i;
    ASSERT_EQ(std::memcmp(p.q.coeffs().data(), q.q.coeffs().data(), sizeof(double) * 4), 0) << "pose " << i;
  }
}

constexpr const char* kShortCiCamera = "ci_camera_short";

/// CI: the shortened ci_camera. By hand (GVINS_ROUTE_FULL_LENGTH=1): every shipped camera scenario, whole.
std::vector<std::string> cameraScenarios() {
  if (std::getenv("GVINS_ROUTE_FULL_LENGTH") == nullptr) return {kShortCiCamera};
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::string(GVINS_SOURCE_DIR) + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const sim::Scenario sc = sim::loadScenario(e.path().string(), GVINS_SOURCE_DIR);
    if (sc.camera.IsDefined() && !sc.camera.IsNull()) names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class CameraRouteEquivalence : public ::testing::TestWithParam<std::string> {};

TEST_P(CameraRouteEquivalence, InProcessAndThroughPngsGiveBitIdenticalTrajectories) {
  GVINS_REQUIRE_GL();
  const std::string name = GetParam();
  const bool short_ci = name == kShortCiCamera;
  const sim::Simulator simulator(
      short_ci ? shortCiCamera()
               : sim::loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/" + name + ".yaml", GVINS_SOURCE_DIR));
  // Through the disk (gvins simulate), written once for both modes.
  const std::string dir = test::scratchPath("camera_route_" + name);
  std::filesystem::remove_all(dir);
  sim::writeDataset(simulator, dir);

  for (const std::string mode : {"gvins", "vins"}) {
    SCOPED_TRACE("mode " + mode);
    // In-process (gvins scenario).
    tools::RunConfig config_mem = tools::runConfigForDataset(simulator.sensors());
    tools::applyMode(&config_mem, mode, config_mem.camera.has_value());
    if (short_ci) halfResolutionThresholds(&config_mem.frontend);
    sim::CameraMeasurementStream mem(simulator);
    const tools::GinsRunResult a = tools::runGins(mem, config_mem);

    // Through the disk (gvins run), as it reads a dataset: every file streamed, configured by the reader's checks.
    DatasetReaderOptions streamed;
    streamed.keep_samples = false;
    DatasetReader reader(dir, streamed);
    tools::RunConfig config_disk = tools::runConfigForDataset(reader, std::nullopt);
    tools::applyMode(&config_disk, mode, reader.imageSummary().count > 0);
    if (short_ci) halfResolutionThresholds(&config_disk.frontend);
    const tools::GinsRunResult b = tools::runGins(reader, config_disk);

    EXPECT_EQ(tools::runConfigToYaml(config_mem), tools::runConfigToYaml(config_disk));
    EXPECT_EQ(a.status, GinsStatus::kRunning);
    // The camera took part, by both routes alike.
    EXPECT_GT(a.counters.keyframes, 5) << a.counters.frames_received << " frames, " << a.counters.frames_processed
                                       << " processed, " << a.counters.frames_before_init << " before init, "
                                       << a.counters.observation_frames << " observation frames";
    EXPECT_EQ(a.counters.keyframes, b.counters.keyframes);
    int factors = 0;
    for (const OptimizationStats& st : a.stats) factors += st.visual_factors;
    EXPECT_GT(factors, 100);
    EXPECT_EQ(a.counters.frames_processed, b.counters.frames_processed);
    EXPECT_EQ(a.counters.gnss_used, b.counters.gnss_used);  // mode vins: the same GNSS period
    EXPECT_EQ(b.images_unreadable, 0);
    EXPECT_EQ(a.counters.optimizations, b.counters.optimizations);
    ASSERT_GT(a.trajectory.size(), 300u);
    expectBitIdentical(a, b);
    std::printf("%s, mode %s: %zu poses, %d keyframes bit-identical in-process and through the PNGs\n", name.c_str(),
                mode.c_str(), a.trajectory.size(), a.counters.keyframes);
  }
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, CameraRouteEquivalence, ::testing::ValuesIn(cameraScenarios()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace gvins
