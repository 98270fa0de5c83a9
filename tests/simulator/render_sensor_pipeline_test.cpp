// The fused sensor pipeline (sensor_pipeline.cpp) against the former chain (reference_camera_pipeline.h: convertTo,
// cv::remap, noise loop): the frames must be bit-identical, with and without noise, vignetting and motion blur.
#include <gtest/gtest.h>

#include <cmath>

#include "gvins/common/rotation.h"
#include "gvins/simulator/render/camera_simulator.h"
#include "../scenario/require_gl.h"
#include "reference_camera_pipeline.h"
#include "render_test_scene.h"

namespace gvins::sim::render {
namespace {

using testing::lookNorth;

CameraSimConfig distortedConfig() {
  CameraSimConfig c;
  c.intrinsics.width = 320;
  c.intrinsics.height = 256;
  c.intrinsics.fx = 170.0;
  c.intrinsics.fy = 169.0;
  c.intrinsics.cx = 158.7;
  c.intrinsics.cy = 129.4;
  c.intrinsics.k1 = -0.30;
  c.intrinsics.k2 = 0.10;
  c.intrinsics.p1 = 0.001;
  c.intrinsics.p2 = -0.0008;
  c.photometric.exposure_ms = 8.0;
  c.photometric.responsivity = 30.0;
  return c;
}

struct Variant {
  const char* name;
  bool noise;
  double vignetting;
  int subframes;
  bool pinhole;
};

TEST(RenderSensorPipeline, FramesAreBitIdenticalToTheFormerRemapAndNoiseChain) {
  GVINS_REQUIRE_GL();
  const auto dir = testing::freshDir("sensor_pipeline");
  auto scene = std::make_shared<Scene>(loadScene(testing::writeMarkerScene(dir).string()));
  // A moving camera (blur sub-frames see different poses), looking at the marker wall from off-axis.
  const auto pose = [](TimeNs t) {
    const double s = static_cast<double>(t) * 1e-9;
    return lookNorth({1.3 + 0.8 * s, -0.7, 0.4}, {0.05, -0.08 + 0.6 * s, 0.1});
  };
  const Variant variants[] = {{"noise-free", false, 0.0, 1, false},
                              {"noise + vignetting", true, 0.3, 1, false},
                              {"blur 3 + noise", true, 0.25, 3, false},
                              {"pinhole, noise", true, 0.2, 1, true}};
  for (const Variant& v : variants) {
    SCOPED_TRACE(v.name);
    CameraSimConfig config = distortedConfig();
    config.photometric.noise = v.noise;
    config.photometric.vignetting = v.vignetting;
    config.blur.subframes = v.subframes;
    if (v.pinhole) config.intrinsics.k1 = config.intrinsics.k2 = config.intrinsics.p1 = config.intrinsics.p2 = 0.0;
    CameraSimulator sim(scene, config, 7, 0);
    testing::ReferenceCamera reference(scene, config, 7);
    for (const TimeNs t : {TimeNs{100'000'000}, TimeNs{300'000'000}}) {
      const std::vector<uint8_t> expected = reference.frame(t, pose);
      const std::optional<CameraFrame> frame = sim.renderCameraPoses(t, pose);
      ASSERT_TRUE(frame.has_value());
      const std::vector<uint8_t>& got = frame->image->pixels;
      ASSERT_EQ(got.size(), expected.size());
      size_t differing = 0;
      double mean = 0.0;
      for (size_t i = 0; i < got.size(); ++i) {
        differing += got[i] != expected[i];
        mean += got[i];
      }
      EXPECT_EQ(differing, 0u) << "pixels differing from the former pipeline";
      EXPECT_GT(mean / static_cast<double>(got.size()), 10.0);  // the frame shows the lit scene, not black
    }
  }
}

}  // namespace
}  // namespace gvins::sim::render
