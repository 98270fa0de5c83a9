// A marker on a speed bump of a generated world projects where the camera model predicts (issue 13: < 0.5 px):
// a white Gaussian blob lying on the crest of the second of two bumps, seen by the scenario's distorted camera in
// every frame while the camera drives towards it, also while the wheels are on the first bump (the body pitches and
// heaves as the IMU feels it). Its rendered centroid is compared with the projection of its 3D centre through the
// camera model at the truth pose (T_scene_b(t) T_b_c). Skipped without a GL context.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <unistd.h>

#include "gvins/common/earth.h"
#include "gvins/simulator/camera_stream.h"
#include "gvins/simulator/simulator.h"
#include "gvins/simulator/world/route_ground.h"
#include "gvins/simulator/world/world_generator.h"
#include "../scenario/require_gl.h"

namespace gvins::sim {
namespace {

using V3 = Eigen::Vector3d;

// 2 m/s along an open field (few objects) over two 6 cm bumps 3.5 m apart; the camera of the shipped worlds
// (640x512, fx 400, k1 -0.05, k2 0.01; 1.2 m above the IMU, looking ahead) at 10 Hz.
const char* kScenario =
    "name: bump_marker\n"
    "origin: {lat_deg: 30.5278, lon_deg: 114.3556, h_m: 30.0}\n"
    "start_time: {gps_week: 2200, sow_s: 302400}\n"
    "seeds: {scenario: 1}\n"
    "route:\n"
    "  type: segments\n"
    "  static_start_s: 10\n"
    "  static_end_s: 2\n"
    "  limits: {max_accel_mps2: 0.5, max_jerk_mps3: 0.5, max_yaw_rate_dps: 30, max_yaw_accel_dps2: 20}\n"
    "  segments:\n"
    "    - {type: straight, length_m: 35, speed_mps: 2.0}\n"
    "terrain:\n"
    "  features:\n"
    "    - {type: bump, at_m: 20, length_m: 0.5, height_m: 0.06}\n"
    "    - {type: bump, at_m: 23.5, length_m: 0.5, height_m: 0.06}\n"
    "vehicle: {wheelbase_m: 0.6, track_m: 0.5, imu_height_m: 0.3}\n"
    "world:\n"
    "  clear_corridor_m: 2.5\n"
    "  environments:\n"
    "    - {type: open, from_m: 0, to_m: 35}\n"
    "sensors:\n"
    "  imu: {rate_hz: 200, truth: {profile: ideal}}\n"
    "  odometer: {enabled: false}\n"
    "  camera: {width: 640, height: 512, fx: 400, fy: 400, cx: 319.5, cy: 255.5, k1: -0.05, k2: 0.01, p1: 0.0,\n"
    "           p2: 0.0, rate_hz: 10, td_ms: 0, T_b_c: {translation: [0.1, 0.0, -1.2], rpy_deg: [90, 0, 90]},\n"
    "           photometric: {exposure_ms: 6, auto_exposure: false, noise: false, vignetting: 0.0}}\n";

// A 2 kMarkerHalf square lying horizontally at c (scene frame), edges along `forward` and its right: a Gaussian blob
// (σ = 1/7 of the side) when `blob`, else black. The two differ only in the blob: their difference is the blob's
// image alone, free of the road texture under it.
constexpr double kMarkerHalf = 0.1;  // m

std::shared_ptr<render::Model> markerModel(const V3& c, const V3& forward, bool blob) {
  
  constexpr int kTexture = 64;
  auto model = std::make_shared<render::Model>();
  model->source = blob ? "marker_blob" : "marker_black";
  render::Material m;
  m.base_albedo = blob ? 1.0f : 0.0f;
  if (blob) {
    auto tex = std::make_shared<render::TextureImage>();
    tex->width = tex->height = kTexture;
    tex->pixels.resize(kTexture * kTexture);
    const double mid = 0.5 * (kTexture - 1), sigma = kTexture / 7.0;
    for (int v = 0; v < kTexture; ++v) {
      for (int u = 0; u < kTexture; ++u) {
        const double r2 = (u - mid) * (u - mid) + (v - mid) * (v - mid);
        tex->pixels[static_cast<size_t>(v) * kTexture + u] =
            static_cast<uint8_t>(std::lround(255.0 * std::exp(-0.5 * r2 / (sigma * sigma))));
      }
    }
    tex->source = "marker_blob.png";
    m.texture = tex;
  }
  model->materials.push_back(m);
  render::MeshGeometry g;
  const V3 right(-forward.y(), forward.x(), 0.0);
  for (int i = 0; i < 4; ++i) {
    const double a = (i == 1 || i == 2) ? 1.0 : -1.0, b = (i >= 2) ? 1.0 : -1.0;
    g.positions.push_back((c + kMarkerHalf * (a * forward + b * right)).cast<float>());
    g.normals.emplace_back(0.0f, 0.0f, -1.0f);
    g.uvs.emplace_back(static_cast<float>(0.5 * (a + 1)), static_cast<float>(0.5 * (b + 1)));
    g.shade.push_back(1.0f);
  }
  g.indices = {0, 1, 2, 0, 2, 3};
  model->meshes.push_back(g);
  return model;
}

std::shared_ptr<const render::Scene> withMarker(const render::Scene& base, std::shared_ptr<render::Model> marker) {
  auto scene = std::make_shared<render::Scene>(base);
  render::StaticInstance inst;
  inst.model = std::move(marker);
  scene->statics.push_back(inst);
  return scene;
}

TEST(WorldBumpMarker, ProjectsWhereTheCameraModelPredicts) {
  GVINS_REQUIRE_GL();
  const std::filesystem::path cache =
      std::filesystem::temp_directory_path() / ("gvins_bump_marker_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(cache);
  ::setenv("GVINS_WORLD_CACHE", cache.c_str(), 1);
  const Simulator sim(parseScenario(kScenario, "bump_marker.yaml"));
  const Scenario& sc = sim.scenario();
  const TruthTrajectory& truth = sim.truth();
  const render::CameraSimConfig config = scenarioCameraConfig(sc);
  const std::shared_ptr<const render::Scene> world = scenarioScene(sim);

  // The marker's centre: on the second bump's crest (its terrain height, the same on both tracks), 0.4 m right of
  // the route, 1 mm up (no depth fighting with the crest), on the ellipsoid, in the scene frame (as the ground).
  const TerrainFeature& bump = sc.terrain.features.at(1);
  const double s_crest = bump.at + 0.5 * bump.length;
  const TruthState at = truth.at(world::timeAtDistance(truth, s_crest));
  double zl, zr;
  world::terrainTrackHeights(sc.terrain, s_crest, &zl, &zr);
  ASSERT_NEAR(zl, bump.height, 1e-9);
  const double psi = at.rpy.z();
  const V3 right(-std::sin(psi), std::cos(psi), 0.0), forward(std::cos(psi), std::sin(psi), 0.0);
  const double H = sc.vehicle.imu_height;
  const V3 r_e = geodeticToEcef(Geodetic{at.geo.lat, at.geo.lon, sc.origin.h - H + zl + 0.001}) +
                 rotationEcefFromNed(at.geo.lat, at.geo.lon) * (0.4 * right);
  const V3 p_marker = truth.frame().ecefToLocal(r_e) + V3(0, 0, -H);

  render::CameraSimulator with(withMarker(*world, markerModel(p_marker, forward, true)), config, sc.camera_seed,
                               truth.startTime());
  render::CameraSimulator without(withMarker(*world, markerModel(p_marker, forward, false)), config, sc.camera_seed,
                                  truth.startTime());
  const render::PoseFunction T_scene_b = truthScenePose(sim);
  const auto& model = with.camera();

  // Every 10 Hz frame from 6 m to 2.8 m short of the marker (the nearest the forward camera sees the road).
  const TimeNs period = kNsPerSecond / 10;
  const TimeNs t0 = truth.startTime() + secondsToNs(world::timeAtDistance(truth, s_crest - 6.0));
  const TimeNs t1 = truth.startTime() + secondsToNs(world::timeAtDistance(truth, s_crest - 2.8));
  int frames = 0, on_first_bump = 0;
  double worst = 0.0;
  for (TimeNs t = (t0 / period + 1) * period; t <= t1; t += period) {
    const std::optional<render::CameraFrame> a = with.render(t, T_scene_b);
    const std::optional<render::CameraFrame> b = without.render(t, T_scene_b);
    ASSERT_TRUE(a.has_value() && b.has_value());
    // The truth pose: exposure centre = the stamp (td 0, global shutter, no blur).
    const Eigen::Isometry3d T_scene_c = T_scene_b(t) * config.T_b_c;
    Eigen::Vector2d uv;
    ASSERT_TRUE(model.project(T_scene_c.inverse() * p_marker, &uv));
    ASSERT_TRUE(model.inImage(uv, 41.0)) << "t " << t;
    // Centroid of the blob's image: the difference of the two renders within 40 px of the prediction.
    double sw = 0, su = 0, sv = 0;
    const int W = a->image->width;
    for (int v = static_cast<int>(uv.y()) - 40; v <= static_cast<int>(uv.y()) + 40; ++v) {
      for (int u = static_cast<int>(uv.x()) - 40; u <= static_cast<int>(uv.x()) + 40; ++u) {
        const size_t i = static_cast<size_t>(v) * W + u;
        const double w = std::max(0, static_cast<int>(a->image->pixels[i]) - static_cast<int>(b->image->pixels[i]));
        sw += w;
        su += w * u;
        sv += w * v;
      }
    }
    ASSERT_GT(sw, 500.0) << "the marker is not in the frame at t " << t;
    const double err = (Eigen::Vector2d(su / sw, sv / sw) - uv).norm();
    EXPECT_LT(err, 0.5) << "t " << t << ": rendered (" << su / sw << ", " << sv / sw << "), predicted ("
                        << uv.transpose() << ")";
    worst = std::max(worst, err);
    // The IMU over the first bump (its front or rear axle on it): the body pitches there.
    const double s_imu = truth.at(static_cast<double>(t - truth.startTime()) / kNsPerSecond).s;
    const TerrainFeature& first = sc.terrain.features.at(0);
    on_first_bump += std::abs(s_imu - (first.at + 0.5 * first.length)) < 0.5 * (first.length + sc.vehicle.wheelbase);
    ++frames;
  }
  EXPECT_GE(frames, 15);
  EXPECT_GE(on_first_bump, 4);
  std::cout << "bump marker: " << frames << " frames (" << on_first_bump << " on the first bump), worst centroid error "
            << worst << " px\n";
  std::filesystem::remove_all(cache);
  ::unsetenv("GVINS_WORLD_CACHE");
}

}  // namespace
}  // namespace gvins::sim
