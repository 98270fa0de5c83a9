// Rendering speed of the shipped scenes (Google Benchmark). Run with 2 llvmpipe threads, e.g.
//   LP_NUM_THREADS=2 build/release/tests/gvins_bench_render
// (LP_NUM_THREADS defaults to 2 here when unset). GVINS_BENCH_FRAMES=DIR also writes one frame per case as PNG;
// GVINS_BENCH_BILINEAR=1 renders BM_GlRender and BM_WorldCamera with bilinear-nearest-mip textures (a cost probe:
// other frames), GVINS_BENCH_NO_DRAW_AHEAD=1 makes BM_Camera render frame by frame without naming the next stamp.
//
// Cases:
//   BM_GlRender/scene/width:  the GL part only (SceneRenderer: draw + read back the R16 radiance) at the ideal render
//                             size of a mildly distorted camera (field of view plus margin)
//   BM_Camera/scene/width:    the whole camera (GL + radtan remap + exposure, vignetting, noise, quantization),
//                             frames requested in order with the next stamp given (the next frame drawn ahead)
//   BM_CameraBlur/subframes:  the whole camera at 640x512 on the campus with N motion-blur sub-frames
//   BM_WorldCamera/world/width: the whole camera on a world generated along a paper route (scenarios/worlds/), the
//                             paper's camera at the scenario's T_b_c, frames every 0.1 s along the truth from the
//                             end of the static start; counters tri_frustum / tri_drawn: static triangles per frame
//                             in the frustum and drawn (the rest culled by scene_renderer.cpp's pixel-centre test) (generated into the world cache at first use; the Wuhan
//                             world needs the track: GVINS_DATA_DIR, else the case is skipped)

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <memory>
#include <string>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/render/camera_simulator.h"
#include "gvins/simulator/render/image_io.h"
#include "gvins/simulator/render/scene_renderer.h"
#include "gvins/simulator/simulator.h"

namespace gvins::sim::render {
namespace {

const char* kScenes[] = {"playground", "campus", "corridor_tunnel", "plain_corridor"};

std::shared_ptr<const Scene> scene(int index) {
  static std::shared_ptr<const Scene> cache[std::size(kScenes)];
  if (!cache[index]) {
    cache[index] = std::make_shared<Scene>(
        loadScene(std::string(GVINS_SOURCE_DIR) + "/scenes/" + kScenes[index] + "/scene.yaml"));
  }
  return cache[index];
}

// The paper's camera (1280x1024, fx ≈ 787) scaled to the width, with a mild real lens.
CameraSimConfig camera(int width) {
  CameraSimConfig c;
  const double s = width / 1280.0;
  c.intrinsics.width = width;
  c.intrinsics.height = width * 4 / 5;
  c.intrinsics.fx = 787.0 * s;
  c.intrinsics.fy = 786.0 * s;
  c.intrinsics.cx = 0.5 * (width - 1) + 3.1 * s;
  c.intrinsics.cy = 0.5 * (c.intrinsics.height - 1) - 2.2 * s;
  c.intrinsics.k1 = -0.12;
  c.intrinsics.k2 = 0.06;
  c.intrinsics.p1 = 2e-4;
  c.intrinsics.p2 = -1e-4;
  c.photometric.exposure_ms = 8.0;
  c.dynamic_level = DynamicLevel::kHigh;
  return c;
}

// A camera 1.5 m above the ground moving north at 10 m/s along each scene's main route, over and over (100 m
// stretches, so every frame looks into the scene).
Eigen::Isometry3d cameraPose(int scene_index, double t) {
  t = std::fmod(t, 10.0);
  const Eigen::Vector3d start[] = {{-40.0, 0.0, -1.5}, {-120.0, 3.5, -1.5}, {10.0, 0.0, -1.5}, {10.0, 0.0, -1.5}};
  Eigen::Matrix3d R_w_c0;
  R_w_c0 << 0, 0, 1, 1, 0, 0, 0, 1, 0;  // camera z north, x east, y down
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_w_c0 * rotationFromEuler(Eigen::Vector3d(0.0, 0.15 * std::sin(t), 0.0));
  T.translation() = start[scene_index] + Eigen::Vector3d(10.0 * t, 0.0, 0.0);
  return T;
}

// CPU time of the whole process (all threads, llvmpipe's included), ms: on a shared machine the wall time depends on
// the load, this does not; with 2 threads a frame costs at least cpu / 2 of wall time.
double processCpuMs() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1e3 + (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-3;
}

void maybeWrite(const std::string& name, const GrayImage& image) {
  const char* dir = std::getenv("GVINS_BENCH_FRAMES");
  if (dir == nullptr) return;
  std::filesystem::create_directories(dir);
  writeGrayPng(std::string(dir) + "/" + name + ".png", image);
}

void BM_GlRender(benchmark::State& state) {
  const int index = static_cast<int>(state.range(0));
  const int width = static_cast<int>(state.range(1));
  const CameraSimConfig config = camera(width);
  // Ideal render size of this lens: taken from a CameraSimulator (its margin computation).
  const Eigen::Vector2i size = CameraSimulator(scene(index), config, 1, 0).renderSize();
  SceneRendererOptions options;
  if (std::getenv("GVINS_BENCH_BILINEAR") != nullptr) options.texture_filter = TextureFilter::kBilinearNearestMip;
  SceneRenderer renderer(scene(index), options);
  PinholeView view;
  view.width = size.x();
  view.height = size.y();
  view.fx = config.intrinsics.fx;
  view.fy = config.intrinsics.fy;
  view.cx = config.intrinsics.cx + 0.5 * (size.x() - width);
  view.cy = config.intrinsics.cy + 0.5 * (size.y() - config.intrinsics.height);
  RawFrame frame;
  double t = 0.0;
  const double cpu0 = processCpuMs();
  for (auto _ : state) {
    view.T_w_c = cameraPose(index, t);
    view.scene_time = t;
    renderer.render(view, &frame);
    benchmark::DoNotOptimize(frame.radiance.data());
    t += 0.1;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms"] = (processCpuMs() - cpu0) / static_cast<double>(state.iterations());
  state.counters["render_w"] = size.x();
  state.counters["render_h"] = size.y();
  state.counters["triangles"] = static_cast<double>(scene(index)->triangleCount());
  state.SetLabel(kScenes[index]);
}

void BM_Camera(benchmark::State& state) {
  const int index = static_cast<int>(state.range(0));
  const int width = static_cast<int>(state.range(1));
  CameraSimulator sim(scene(index), camera(width), 1, 0);
  TimeNs t = 0;
  const double cpu0 = processCpuMs();
  const PoseFunction pose = [index](TimeNs ti) { return cameraPose(index, static_cast<double>(ti) * 1e-9); };
  bool written = false;
  const bool draw_ahead = std::getenv("GVINS_BENCH_NO_DRAW_AHEAD") == nullptr;
  for (auto _ : state) {
    // The next stamp is known, as in a scenario's camera stream: the camera draws it ahead (unless
    // GVINS_BENCH_NO_DRAW_AHEAD is set: the cost probe of that step).
    const std::optional<TimeNs> next = draw_ahead ? std::optional<TimeNs>(t + 100'000'000) : std::nullopt;
    const std::optional<CameraFrame> frame = sim.renderCameraPoses(t, pose, next);
    benchmark::DoNotOptimize(frame->image->pixels.data());
    if (!written) {
      maybeWrite(std::string(kScenes[index]) + "_" + std::to_string(width), *frame->image);
      written = true;
    }
    t += 100'000'000;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms"] = (processCpuMs() - cpu0) / static_cast<double>(state.iterations());
  state.SetLabel(kScenes[index]);
}

void BM_CameraBlur(benchmark::State& state) {
  CameraSimConfig config = camera(640);
  config.blur.subframes = static_cast<int>(state.range(0));
  config.photometric.exposure_ms = 12.0;
  CameraSimulator sim(scene(1), config, 1, 0);
  TimeNs t = 0;
  const double cpu0 = processCpuMs();
  const PoseFunction pose = [](TimeNs ti) { return cameraPose(1, static_cast<double>(ti) * 1e-9); };
  for (auto _ : state) {
    const std::optional<CameraFrame> frame = sim.renderCameraPoses(t, pose);
    benchmark::DoNotOptimize(frame->image->pixels.data());
    t += 100'000'000;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms"] = (processCpuMs() - cpu0) / static_cast<double>(state.iterations());
}

const char* kWorlds[] = {"open_sky_loop_world", "campus_1535_world", "campus_2554_world", "corridor_tunnel_world",
                         "wuhan_replay_world"};

/// A paper route's world: the scenario simulated once (its truth is the camera path) and its generated scene.
struct World {
  std::unique_ptr<Simulator> sim;
  std::shared_ptr<const Scene> scene;
  std::string error;  ///< why the world is not available (the case is skipped)
};

World& world(int index) {
  static World cache[std::size(kWorlds)];
  World& w = cache[index];
  if (!w.sim && w.error.empty()) {
    try {
      w.sim = std::make_unique<Simulator>(loadScenario(
          std::string(GVINS_SOURCE_DIR) + "/scenarios/worlds/" + kWorlds[index] + ".yaml", GVINS_SOURCE_DIR));
      w.scene = scenarioScene(*w.sim);
    } catch (const InputError& e) {
      w.error = e.what();
    }
  }
  return w;
}

void BM_WorldCamera(benchmark::State& state) {
  const int index = static_cast<int>(state.range(0));
  const int width = static_cast<int>(state.range(1));
  World& w = world(index);
  if (!w.sim) {
    state.SkipWithError(w.error.c_str());
    return;
  }
  const Scenario& sc = w.sim->scenario();
  CameraSimConfig config = camera(width);
  config.T_b_c = scenarioCameraConfig(sc).T_b_c;  // the route's camera mounting, the paper's lens and sensor
  if (std::getenv("GVINS_BENCH_BILINEAR") != nullptr) config.texture_filter = TextureFilter::kBilinearNearestMip;
  CameraSimulator sim(w.scene, config, 1, w.sim->truth().startTime());
  const PoseFunction pose = truthScenePose(*w.sim);
  // From the end of the static start, 0.1 s apart, wrapping before the static end.
  const TimeNs first = w.sim->truth().startTime() + secondsToNs(sc.route.static_start + 1.0);
  const TimeNs last = w.sim->truth().startTime() + secondsToNs(w.sim->truth().duration() - sc.route.static_end - 1.0);
  TimeNs t = first;
  const double cpu0 = processCpuMs();
  bool written = false;
  double in_frustum = 0.0, drawn = 0.0;  // static triangles per frame
  for (auto _ : state) {
    const TimeNs next = t + 100'000'000 > last ? first : t + 100'000'000;
    const std::optional<CameraFrame> frame = sim.render(t, pose, next);
    benchmark::DoNotOptimize(frame->image->pixels.data());
    const SceneRenderer::DrawStats stats = sim.lastDrawStats();  // of the frame drawn ahead: the same views shifted
    in_frustum += static_cast<double>(stats.triangles_in_frustum);
    drawn += static_cast<double>(stats.triangles_drawn);
    if (!written) {
      maybeWrite(std::string(kWorlds[index]) + "_" + std::to_string(width), *frame->image);
      written = true;
    }
    t = next;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms"] = (processCpuMs() - cpu0) / static_cast<double>(state.iterations());
  state.counters["triangles"] = static_cast<double>(w.scene->triangleCount());
  state.counters["tri_frustum"] = in_frustum / static_cast<double>(state.iterations());
  state.counters["tri_drawn"] = drawn / static_cast<double>(state.iterations());
  state.SetLabel(kWorlds[index]);
}

BENCHMARK(BM_GlRender)->ArgsProduct({{0, 1, 2, 3}, {640, 1280}})->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_Camera)->ArgsProduct({{0, 1, 2, 3}, {640, 1280}})->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_CameraBlur)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_WorldCamera)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {640, 1280}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->UseRealTime();

}  // namespace
}  // namespace gvins::sim::render

int main(int argc, char** argv) {
  setenv("LP_NUM_THREADS", "2", 0);  // 2 llvmpipe threads unless the caller chose otherwise
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
