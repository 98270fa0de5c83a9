// Drawing the next frame ahead (CameraSimulator::render's t_next): the GL draw of frame N+1 is issued before frame
// N's sensor pass, so llvmpipe rasterizes it meanwhile. The frames (image, depth, mask, exposure state) must be
// those rendered one by one without it, also when the promise of the next stamp is broken, when two cameras
// alternate on one thread (two GL contexts), around dropped and black frames, and at full size on the shipped
// campus (where the rasterization of frame N+1 takes milliseconds and truly overlaps frame N's sensor pass).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "gvins/simulator/render/camera_simulator.h"
#include "../scenario/require_gl.h"
#include "render_test_scene.h"

namespace gvins::sim::render {
namespace {

using testing::lookNorth;

PoseFunction movingPose() {
  return [](TimeNs t) {
    const double s = static_cast<double>(t) * 1e-9;
    return lookNorth({1.0 + 0.6 * s, -0.4, 0.3}, {0.03, -0.1 + 0.3 * s, 0.08});
  };
}

// Each frame's exposure depends on the one before.
CameraSimConfig distortedCamera() { return testing::distortedAutoExposureCamera(); }

constexpr TimeNs kTimes[] = {100'000'000, 200'000'000, 300'000'000, 400'000'000, 500'000'000, 600'000'000};

// Frames rendered one by one, no next stamp given.
std::vector<std::optional<CameraFrame>> oneByOne(const std::shared_ptr<const Scene>& scene,
                                                 const CameraSimConfig& config) {
  CameraSimulator sim(scene, config, 7, 0);
  std::vector<std::optional<CameraFrame>> frames;
  for (TimeNs t : kTimes) frames.push_back(sim.renderCameraPoses(t, movingPose()));
  EXPECT_EQ(sim.framesDrawnAhead(), 0u);
  return frames;
}

void expectSame(const std::optional<CameraFrame>& a, const std::optional<CameraFrame>& b, size_t i) {
  ASSERT_EQ(a.has_value(), b.has_value()) << "frame " << i;
  if (!a) return;
  EXPECT_EQ(a->image->pixels, b->image->pixels) << "frame " << i;
  EXPECT_EQ(a->depth, b->depth) << "frame " << i;
  EXPECT_EQ(a->mask, b->mask) << "frame " << i;
  EXPECT_EQ(a->exposure_ms, b->exposure_ms) << "frame " << i;
  EXPECT_EQ(a->gain, b->gain) << "frame " << i;
}

class RenderDrawAhead : public ::testing::Test {
 protected:
  void SetUp() override {
    GVINS_REQUIRE_GL();
    scene_ = std::make_shared<Scene>(loadScene(testing::writeMarkerScene(testing::freshDir("draw_ahead")).string()));
  }
  std::shared_ptr<const Scene> scene_;
};

TEST_F(RenderDrawAhead, FramesEqualThoseRenderedOneByOne) {
  const CameraSimConfig config = distortedCamera();
  const auto expected = oneByOne(scene_, config);
  CameraSimulator sim(scene_, config, 7, 0);
  const size_t n = std::size(kTimes);
  for (size_t i = 0; i < n; ++i) {
    const std::optional<TimeNs> next = i + 1 < n ? std::optional<TimeNs>(kTimes[i + 1]) : std::nullopt;
    expectSame(sim.renderCameraPoses(kTimes[i], movingPose(), next), expected[i], i);
  }
  EXPECT_EQ(sim.framesDrawnAhead(), n - 1);  // every frame after the first was drawn ahead
}

TEST_F(RenderDrawAhead, ABrokenPromiseDiscardsTheDraw) {
  const CameraSimConfig config = distortedCamera();
  const auto expected = oneByOne(scene_, config);
  CameraSimulator sim(scene_, config, 7, 0);
  // Frame 0 announces frame 2 (frame 1 comes instead), frame 1 announces frame 2 (kept), frame 2 announces 4 (3
  // comes), 3 announces nothing, 4 and 5 in order.
  const std::optional<TimeNs> next[] = {kTimes[2], kTimes[2], kTimes[4], std::nullopt, kTimes[5], std::nullopt};
  for (size_t i = 0; i < std::size(kTimes); ++i) {
    expectSame(sim.renderCameraPoses(kTimes[i], movingPose(), next[i]), expected[i], i);
  }
  EXPECT_EQ(sim.framesDrawnAhead(), 2u);  // frames 2 and 5
}

TEST_F(RenderDrawAhead, TwoCamerasAlternatingOnOneThread) {
  CameraSimConfig pinhole = distortedCamera();
  pinhole.intrinsics.k1 = pinhole.intrinsics.k2 = 0.0;
  pinhole.photometric.vignetting = 0.3;
  const auto expected_a = oneByOne(scene_, distortedCamera());
  const auto expected_b = oneByOne(scene_, pinhole);
  CameraSimulator a(scene_, distortedCamera(), 7, 0);
  CameraSimulator b(scene_, pinhole, 7, 0);
  const size_t n = std::size(kTimes);
  for (size_t i = 0; i < n; ++i) {
    const std::optional<TimeNs> next = i + 1 < n ? std::optional<TimeNs>(kTimes[i + 1]) : std::nullopt;
    // Each draws its next frame in its own context while the other renders in its own.
    expectSame(a.renderCameraPoses(kTimes[i], movingPose(), next), expected_a[i], i);
    expectSame(b.renderCameraPoses(kTimes[i], movingPose(), next), expected_b[i], i);
  }
  EXPECT_EQ(a.framesDrawnAhead(), n - 1);
  EXPECT_EQ(b.framesDrawnAhead(), n - 1);
}

TEST_F(RenderDrawAhead, DroppedAndBlackFramesAndBlurAreNotDrawnAhead) {
  CameraSimConfig config = distortedCamera();
  config.faults.drops = {{0.25, 0.35}};  // frame 2 (0.3 s)
  config.faults.black = {{0.45, 0.55}};  // frame 4 (0.5 s)
  const auto expected = oneByOne(scene_, config);
  ASSERT_FALSE(expected[2].has_value());
  ASSERT_TRUE(expected[4]->black);
  CameraSimulator sim(scene_, config, 7, 0);
  const size_t n = std::size(kTimes);
  for (size_t i = 0; i < n; ++i) {
    const std::optional<TimeNs> next = i + 1 < n ? std::optional<TimeNs>(kTimes[i + 1]) : std::nullopt;
    expectSame(sim.renderCameraPoses(kTimes[i], movingPose(), next), expected[i], i);
  }
  // Drawn ahead: frame 1 (by 0) and 4's successor 5 is announced by the black frame 4, which renders nothing and
  // so draws nothing ahead; frame 3 follows the drop. Only frame 1 qualifies.
  EXPECT_EQ(sim.framesDrawnAhead(), 1u);

  // Motion blur (several sub-frames) is rendered as before: nothing drawn ahead, the same frames.
  config = distortedCamera();
  config.blur.subframes = 2;
  const auto expected_blur = oneByOne(scene_, config);
  CameraSimulator blur(scene_, config, 7, 0);
  for (size_t i = 0; i < n; ++i) {
    const std::optional<TimeNs> next = i + 1 < n ? std::optional<TimeNs>(kTimes[i + 1]) : std::nullopt;
    expectSame(blur.renderCameraPoses(kTimes[i], movingPose(), next), expected_blur[i], i);
  }
  EXPECT_EQ(blur.framesDrawnAhead(), 0u);
}

TEST(RenderDrawAheadCampus, FramesAt640EqualThoseRenderedOneByOne) {
  GVINS_REQUIRE_GL();
  auto scene = std::make_shared<Scene>(loadScene(std::string(GVINS_SOURCE_DIR) + "/scenes/campus/scene.yaml"));
  CameraSimConfig config;
  config.intrinsics.width = 640;
  config.intrinsics.height = 512;
  config.intrinsics.fx = 393.5;
  config.intrinsics.fy = 393.0;
  config.intrinsics.cx = 321.0;
  config.intrinsics.cy = 254.4;
  config.intrinsics.k1 = -0.12;
  config.intrinsics.k2 = 0.06;
  config.intrinsics.p1 = 2e-4;
  config.photometric.auto_exposure = true;  // each frame's exposure follows the mean the last pass computed
  config.photometric.vignetting = 0.2;
  config.output_depth = true;
  // Along the campus's main road, 1.5 m up, turning: every frame sees buildings, road and sky.
  const PoseFunction pose = [](TimeNs t) {
    const double s = static_cast<double>(t) * 1e-9;
    return testing::lookNorth({-120.0 + 10.0 * s, 3.5, -1.5}, {0.0, 0.4 * std::sin(s), 0.0});
  };
  const size_t n = 5;
  std::vector<std::optional<CameraFrame>> expected;
  {
    CameraSimulator sim(scene, config, 3, 0);
    for (size_t i = 0; i < n; ++i) expected.push_back(sim.renderCameraPoses(static_cast<TimeNs>(i) * 100'000'000, pose));
  }
  CameraSimulator sim(scene, config, 3, 0);
  for (size_t i = 0; i < n; ++i) {
    const std::optional<TimeNs> next =
        i + 1 < n ? std::optional<TimeNs>(static_cast<TimeNs>(i + 1) * 100'000'000) : std::nullopt;
    expectSame(sim.renderCameraPoses(static_cast<TimeNs>(i) * 100'000'000, pose, next), expected[i], i);
  }
  EXPECT_EQ(sim.framesDrawnAhead(), n - 1);
  // Not a test of blank frames: the views differ and hold structure.
  ASSERT_TRUE(expected[0] && expected[n - 1]);
  EXPECT_NE(expected[0]->image->pixels, expected[n - 1]->image->pixels);
  const auto [lo, hi] = std::minmax_element(expected[0]->image->pixels.begin(), expected[0]->image->pixels.end());
  EXPECT_GT(*hi - *lo, 100);
}

}  // namespace
}  // namespace gvins::sim::render
