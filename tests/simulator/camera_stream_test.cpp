// CameraMeasurementStream: the in-process stream of a scenario with a camera yields IMU, odometer, GNSS and rendered
// frames in DESIGN §2 order, each frame with its ground truth, pixel-identical to the frames writeDataset puts in
// cam0/. Scenario: scenarios/ci_camera.yaml shortened and at 320x256, 2 Hz (the wiring, not the image content).
#include "gvins/simulator/camera_stream.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>

#include "gvins/common/error.h"
#include "gvins/common/io/camera_file.h"
#include "gvins/simulator/render/gl_context.h"
#include "gvins/simulator/render/image_io.h"
#include "../scenario/require_gl.h"
#include "camera_stream_comparison.h"
#include "short_camera_scenario.h"

namespace gvins::sim {
namespace {

Scenario shortCameraScenario() {
  YAML::Emitter e;
  e << test::shortCameraScenarioYaml();
  return parseScenario(e.c_str(), "ci_camera_short.yaml", GVINS_SOURCE_DIR);
}


TEST(CameraMeasurementStream, OrderTruthAndSameFramesAsTheDataset) {
  GVINS_REQUIRE_GL();
  const Simulator sim(shortCameraScenario());
  render::CameraSimConfig config = scenarioCameraConfig(sim.scenario());
  config.output_depth = true;
  config.output_mask = true;
  CameraMeasurementStream stream(sim, config);
  const render::PoseFunction truth = truthScenePose(sim);
  const size_t expected_frames = stream.camera().frameTimes(sim.truth().startTime(), sim.truth().endTime()).size();

  size_t imu = 0, gnss = 0, odo = 0;
  std::vector<ImageFrame> frames;
  std::optional<Measurement> prev;
  while (std::optional<Measurement> m = stream.next()) {
    if (prev) {
      ASSERT_GE(measurementTime(*m), measurementTime(*prev));
      if (measurementTime(*m) == measurementTime(*prev)) {
        ASSERT_GE(measurementOrderRank(*m), measurementOrderRank(*prev));
      }
    }
    if (std::holds_alternative<ImuSample>(*m)) ++imu;
    if (std::holds_alternative<GnssFix>(*m)) ++gnss;
    if (std::holds_alternative<OdometerSample>(*m)) ++odo;
    if (const auto* f = std::get_if<ImageFrame>(&*m)) {
      const std::shared_ptr<const render::CameraFrame> truth_frame = stream.lastFrame();
      ASSERT_TRUE(truth_frame);
      ASSERT_TRUE(f->image);
      EXPECT_EQ(truth_frame->t, f->t);
      EXPECT_EQ(truth_frame->image.get(), f->image.get());
      EXPECT_EQ(truth_frame->depth.size(), 320u * 256u);
      EXPECT_EQ(truth_frame->mask.size(), 320u * 256u);
      // Ground-truth pose: the truth in the scene frame at the exposure (t + td) through T_b_c.
      const Eigen::Isometry3d T_w_c = truth(f->t + secondsToNs(config.td)) * config.T_b_c;
      EXPECT_LT((T_w_c.translation() - truth_frame->T_w_c.translation()).norm(), 1e-9);
      frames.push_back(*f);
    }
    prev = std::move(m);
  }
  EXPECT_EQ(imu, sim.data().imu.size());
  EXPECT_EQ(gnss, sim.data().gnss.size());
  EXPECT_EQ(odo, sim.data().odometer.size());
  ASSERT_EQ(frames.size(), expected_frames);
  EXPECT_GT(frames.size(), 40u);

  // The dataset writer renders the same frames (depth and mask do not change the image).
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gvins_camera_stream_test";
  std::filesystem::remove_all(dir);
  writeDataset(sim, dir.string());
  for (size_t k = 0; k < frames.size(); k += 7) {
    const GrayImage png = render::readGrayImage((dir / "cam0" / imageFileName(frames[k].t)).string());
    EXPECT_EQ(png.pixels, frames[k].image->pixels) << k;
  }
  std::filesystem::remove_all(dir);
}

TEST(CameraMeasurementStream, FirstFrameLimitsOnlyTheFrames) {
  GVINS_REQUIRE_GL();
  const Simulator sim(shortCameraScenario());
  const TimeNs first = sim.truth().endTime() - secondsToNs(2.0);
  CameraMeasurementStream stream(sim, scenarioCameraConfig(sim.scenario()), first);
  size_t imu = 0, images = 0;
  while (std::optional<Measurement> m = stream.next()) {
    imu += std::holds_alternative<ImuSample>(*m);
    if (const auto* f = std::get_if<ImageFrame>(&*m)) {
      ++images;
      EXPECT_GE(f->t, first);
    }
  }
  EXPECT_EQ(imu, sim.data().imu.size());
  EXPECT_GE(images, 4u);
  EXPECT_LE(images, 5u);
}

TEST(CameraMeasurementStream, StreamedSimulationGivesTheWholeOnesStream) {
  // A streamed simulation (doc/memory.md) holds no record and a moving window of truth; the camera renders from it
  // as the stream reaches each frame. Every record and every frame's pixels and pose are those of the whole one.
  // A 1 s truth window: nothing asks the truth further behind its newest time (the exposure reaches ahead).
  GVINS_REQUIRE_GL();
  const Simulator whole(shortCameraScenario());
  const Simulator streamed(shortCameraScenario(), {}, SimulatorStorage::kStreamed, 1.0);
  EXPECT_TRUE(streamed.data().imu.empty());
  CameraMeasurementStream a(whole);
  CameraMeasurementStream b(streamed);
  test::StreamCounts n;
  test::expectSameCameraStreams(a, b, &n);
  if (HasFatalFailure()) return;
  const size_t records = n.records, frames = n.frames;
  EXPECT_GT(frames, 40u);
  EXPECT_EQ(records, whole.data().imu.size() + whole.data().gnss.size() + whole.data().odometer.size() + frames);
}

TEST(CameraMeasurementStream, NoCameraIsAnInputError) {
  const Scenario sc = loadScenario(std::string(GVINS_SOURCE_DIR) + "/scenarios/ci_gins.yaml", GVINS_SOURCE_DIR);
  EXPECT_THROW(scenarioCameraConfig(sc), InputError);
}

}  // namespace
}  // namespace gvins::sim
