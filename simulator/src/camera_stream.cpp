#include "gvins/simulator/camera_stream.h"

#include <algorithm>

#include "gvins/common/error.h"
#include "gvins/simulator/render/scene.h"
#include "gvins/simulator/world/world_generator.h"

namespace gvins::sim {

render::CameraSimConfig scenarioCameraConfig(const Scenario& sc) {
  if (!sc.camera.IsDefined() || sc.camera.IsNull())
    throw InputError(sc.file, 0, "sensors.camera", "the scenario has no camera");
  if (sc.scene.empty() && !sc.world.enabled)
    throw InputError(sc.file, sc.lineOf("sensors.camera"), "scene", "sensors.camera needs a scene file or a world");
  return render::loadCameraSimConfig(sc.camera, sc.file, "sensors.camera");
}

std::string scenarioSceneFile(const Simulator& sim) {
  const Scenario& sc = sim.scenario();
  // A streamed truth must stay at its start for the stream: the ground then comes from truths of its own.
  if (sc.world.enabled) {
    if (sim.storage() == SimulatorStorage::kStreamed) return world::ensureWorld(sc, world::routeGroundOf(sc)).scene_file;
    return world::ensureWorld(sc, sim.truth()).scene_file;
  }
  if (sc.scene.empty())
    throw InputError(sc.file, sc.lineOf("sensors.camera"), "scene", "a rendered camera needs a scene file or a world");
  return sc.scene;
}

std::shared_ptr<const render::Scene> scenarioScene(const Simulator& sim) {
  const Scenario& sc = sim.scenario();
  auto scene = std::make_shared<const render::Scene>(render::loadScene(scenarioSceneFile(sim)));
  // A fixed scene must leave room for the route (a generated world keeps its corridor clear by construction). The
  // check walks the whole route: a streamed truth, which answers only near the newest time asked, must stay at the
  // start for the stream, so the check walks a truth of its own (the same route, integrated again, kept nowhere).
  if (!sc.world.enabled) {
    if (sim.storage() == SimulatorStorage::kStreamed) {
      const TruthTrajectory route(sc, nullptr, nullptr, TruthStorage::kStreamed);
      world::checkRouteClear(sc, route, *scene);
    } else {
      world::checkRouteClear(sc, sim.truth(), *scene);
    }
  }
  return scene;
}

Eigen::Vector3d sceneFromW(const Scenario& sc) { return Eigen::Vector3d(0.0, 0.0, -sc.vehicle.imu_height); }

render::PoseFunction truthScenePose(const Simulator& sim) {
  const TruthTrajectory* truth = &sim.truth();
  const Eigen::Vector3d offset = sceneFromW(sim.scenario());
  return [truth, offset](TimeNs t) {
    const TruthState s = truth->atTime(std::clamp(t, truth->startTime(), truth->endTime()));
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = s.R_w_b;
    T.translation() = s.p_w + offset;
    return T;
  };
}

CameraMeasurementStream::CameraMeasurementStream(const Simulator& sim)
    : CameraMeasurementStream(sim, scenarioCameraConfig(sim.scenario())) {}

CameraMeasurementStream::CameraMeasurementStream(const Simulator& sim, const render::CameraSimConfig& config,
                                                 TimeNs first_frame)
    : CameraMeasurementStream(sim, config, first_frame, nullptr, nullptr) {}

CameraMeasurementStream::CameraMeasurementStream(const Simulator& sim, GeneratedRecordSink* records,
                                                 CameraFrameSink* frames)
    : CameraMeasurementStream(sim, scenarioCameraConfig(sim.scenario()), INT64_MIN, records, frames) {}

CameraMeasurementStream::CameraMeasurementStream(const Simulator& sim, const render::CameraSimConfig& config,
                                                 TimeNs first_frame, GeneratedRecordSink* records,
                                                 CameraFrameSink* frames)
    : base_(records != nullptr ? sim.stream(records) : sim.stream()), frame_sink_(frames), pose_(truthScenePose(sim)) {
  const Scenario& sc = sim.scenario();
  const std::shared_ptr<const render::Scene> scene = scenarioScene(sim);
  camera_ = std::make_unique<render::CameraSimulator>(scene, config, sc.camera_seed, sim.truth().startTime());
  if (!sc.render_cache.empty()) camera_->setRenderCache(std::make_shared<render::RenderCache>(sc.render_cache));
  frame_times_ = camera_->frameTimes(std::max(first_frame, sim.truth().startTime()), sim.truth().endTime());
  base_next_ = base_->next();
}

std::optional<Measurement> CameraMeasurementStream::next() {
  for (;;) {
    // At equal times the image comes after the other measurements (measurement_stream.h).
    const bool frames_left = next_frame_ < frame_times_.size();
    if (base_next_ && (!frames_left || measurementTime(*base_next_) <= frame_times_[next_frame_])) {
      std::optional<Measurement> m = std::move(base_next_);
      base_next_ = base_->next();
      return m;
    }
    if (!frames_left) return std::nullopt;
    const TimeNs t = frame_times_[next_frame_++];
    const std::optional<TimeNs> t_next =
        next_frame_ < frame_times_.size() ? std::optional<TimeNs>(frame_times_[next_frame_]) : std::nullopt;
    std::optional<render::CameraFrame> f = camera_->render(t, pose_, t_next);
    if (!f) continue;  // a scheduled drop
    auto frame = std::make_shared<const render::CameraFrame>(std::move(*f));
    if (frame_sink_ != nullptr) frame_sink_->cameraFrame(*frame);
    last_frame_ = frame;
    return Measurement(frame->toImageFrame());
  }
}

}  // namespace gvins::sim
