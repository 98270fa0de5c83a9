#pragma once
/// The in-process measurement stream of a scenario with a camera (DESIGN §2 "Monte Carlo and CI run
/// in-process"): the simulator's IMU, odometer and GNSS merged in time order with camera frames rendered on
/// demand by a CameraSimulator from the truth trajectory, each frame's ground truth (pose, depth, instance
/// mask) kept for the caller. Frames are rendered when the stream reaches their stamp, never ahead.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "gvins/common/measurement_stream.h"
#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/render/camera_simulator.h"
#include "gvins/simulator/simulator.h"

namespace gvins::sim {

/// The scenario's camera section as a CameraSimConfig; throws InputError when there is no camera, no scene or
/// the section is invalid.
render::CameraSimConfig scenarioCameraConfig(const Scenario& sc);

/// The scene file the scenario's camera renders: `scene:`, or the world generated along the route (`world:`,
/// world_generator.h; generated at first use into the world cache). Throws InputError when there is neither.
std::string scenarioSceneFile(const Simulator& sim);
/// The loaded scene of scenarioSceneFile(). A fixed `scene:` is checked against the route first: a route that
/// drives through a static mesh is an InputError naming the place (world::checkRouteClear).
std::shared_ptr<const render::Scene> scenarioScene(const Simulator& sim);

/// Offset from w to the rendered scene frame: p_scene = p_w + sceneFromW(sc) (the scene's ground at the start is
/// z = 0, the IMU is vehicle.imu_height above it; doc/scenario_schema.md).
Eigen::Vector3d sceneFromW(const Scenario& sc);

/// The truth body pose in the scene frame, T_scene_b(t_imu), held at the end poses outside the run (an exposure
/// reaches slightly beyond it). Refers to `sim`, which must outlive it.
render::PoseFunction truthScenePose(const Simulator& sim);

/// Sees every frame a CameraMeasurementStream renders, as it renders it (a scheduled drop is never rendered): the
/// dataset writer writes its PNG and its cam0.txt line from here (sim::DatasetWriter).
class CameraFrameSink {
 public:
  virtual ~CameraFrameSink() = default;
  virtual void cameraFrame(const render::CameraFrame& frame) = 0;
};

/// IMU, odometer, GNSS and rendered frames of one simulator run in DESIGN §2 order (an image after the other
/// measurements at its time). Frames removed by a scheduled drop are not yielded.
class CameraMeasurementStream final : public MeasurementStream {
 public:
  /// Renders with the scenario's camera section. Throws InputError without a camera or GL context.
  explicit CameraMeasurementStream(const Simulator& sim);
  /// Renders with `config` instead (e.g. with depth and mask output switched on), only the frames stamped at or
  /// after `first_frame` (ns; the IMU, odometer and GNSS are all yielded).
  CameraMeasurementStream(const Simulator& sim, const render::CameraSimConfig& config,
                          TimeNs first_frame = INT64_MIN);
  /// Renders with the scenario's camera section; the simulator's records go to `records` as its stream makes them
  /// (Simulator::stream(sink): a streamed simulator only) and every rendered frame to `frames` (either may be
  /// nullptr), so that one pass over the stream feeds the estimator and writes the dataset.
  CameraMeasurementStream(const Simulator& sim, GeneratedRecordSink* records, CameraFrameSink* frames);

  std::optional<Measurement> next() override;

  /// The ground truth of the frame yielded last by next() (nullptr before the first frame).
  std::shared_ptr<const render::CameraFrame> lastFrame() const { return last_frame_; }
  /// The renderer (its camera model is the estimator's true calibration).
  const render::CameraSimulator& camera() const { return *camera_; }

 private:
  CameraMeasurementStream(const Simulator& sim, const render::CameraSimConfig& config, TimeNs first_frame,
                          GeneratedRecordSink* records, CameraFrameSink* frames);

  std::unique_ptr<MeasurementStream> base_;
  CameraFrameSink* frame_sink_ = nullptr;
  std::optional<Measurement> base_next_;
  std::unique_ptr<render::CameraSimulator> camera_;
  render::PoseFunction pose_;
  std::vector<TimeNs> frame_times_;
  size_t next_frame_ = 0;
  std::shared_ptr<const render::CameraFrame> last_frame_;
};

}  // namespace gvins::sim
