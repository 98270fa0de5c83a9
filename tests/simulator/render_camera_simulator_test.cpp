#include "gvins/simulator/render/camera_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "gvins/common/error.h"
#include "gvins/common/rotation.h"
#include "gvins/simulator/render/image_io.h"
#include "render_test_scene.h"

namespace gvins::sim::render {
namespace {

using testing::lookNorth;

// A 320x256 camera with clear barrel distortion and tangential terms; noise, vignetting and blur off.
CameraSimConfig cleanConfig() {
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
  c.photometric.noise = false;
  c.photometric.vignetting = 0.0;
  c.photometric.exposure_ms = 8.0;
  c.photometric.responsivity = 30.0;  // white marker (radiance 1): 240 DN; the wall (0.1): 24 DN
  return c;
}

double mean(const GrayImage& image) {
  return std::accumulate(image.pixels.begin(), image.pixels.end(), 0.0) / static_cast<double>(image.pixels.size());
}


PoseFunction fixedPose(const Eigen::Isometry3d& T) {
  return [T](TimeNs) { return T; };
}

TEST(RenderCameraSimulator, MarkersAppearWhereTheDistortedCameraModelPredicts) {
  const auto dir = testing::freshDir("distorted_markers");
  auto scene = std::make_shared<Scene>(loadScene(testing::writeMarkerScene(dir).string()));
  CameraSimulator sim(scene, cleanConfig(), 1, 0);
  EXPECT_GT(sim.renderSize().x(), 320);  // barrel distortion: the ideal render needs a margin
  const Eigen::Isometry3d poses[] = {lookNorth({0, 0, 0}), lookNorth({1.3, -0.7, 0.4}, {0.05, -0.08, 0.1}),
                                     lookNorth({-3.0, 2.0, -1.0}, {-0.1, 0.06, -0.05}),
                                     lookNorth({4.0, -1.0, 0.5}, {0.2, 0.1, 0.15})};
  double worst = 0.0;
  int checked = 0;
  int near_border = 0;
  for (const Eigen::Isometry3d& T_w_c : poses) {
    const std::optional<CameraFrame> frame = sim.renderCameraPoses(0, fixedPose(T_w_c));
    ASSERT_TRUE(frame.has_value());
    for (const Eigen::Vector3d& c : testing::markerCentres()) {
      Eigen::Vector2d uv;
      if (!sim.camera().project(T_w_c.inverse() * c, &uv) || !sim.camera().inImage(uv, 8.0)) continue;
      const Eigen::Vector2d measured = testing::centroid(*frame->image, uv, 7, 30.0);
      worst = std::max(worst, (measured - uv).norm());
      EXPECT_LT((measured - uv).norm(), 0.5) << "marker " << c.transpose() << " predicted " << uv.transpose();
      const Eigen::Vector2d from_centre = uv - Eigen::Vector2d(158.7, 129.4);
      if (std::abs(from_centre.x()) > 110 || std::abs(from_centre.y()) > 85) ++near_border;
      ++checked;
    }
  }
  EXPECT_GE(checked, 60);
  EXPECT_GE(near_border, 8);  // the check covers the strongly distorted image border
  RecordProperty("worst_marker_error_px", std::to_string(worst));
}

TEST(RenderCameraSimulator, DepthThroughTheLensMatchesGeometry) {
  const auto dir = testing::freshDir("distorted_depth");
  auto scene = std::make_shared<Scene>(loadScene(testing::writeMarkerScene(dir, 0.6, false).string()));
  CameraSimConfig config = cleanConfig();
  config.output_depth = true;
  CameraSimulator sim(scene, config, 1, 0);
  const Eigen::Isometry3d T_w_c = lookNorth({2.0, 1.0, -0.5}, {0.0, 0.3, 0.2});
  const std::optional<CameraFrame> frame = sim.renderCameraPoses(0, fixedPose(T_w_c));
  ASSERT_TRUE(frame.has_value());
  ASSERT_EQ(frame->depth.size(), 320u * 256u);
  int compared = 0;
  for (int v = 0; v < 256; v += 9) {
    for (int u = 0; u < 320; u += 9) {
      const Eigen::Vector3d bearing = sim.camera().unproject(Eigen::Vector2d(u, v));
      const Eigen::Vector3d ray = bearing / bearing.z();
      const double z = (20.0 - T_w_c.translation().x()) / T_w_c.linear().row(0).dot(ray);
      // Nearest-neighbour warp: the depth is that of the ideal pixel nearest to the ray (within half a pixel).
      const double slope = std::abs(z - (20.0 - T_w_c.translation().x()) /
                                            T_w_c.linear().row(0).dot(ray + Eigen::Vector3d(1.0 / 170.0, 1.0 / 169.0, 0.0)));
      EXPECT_NEAR(frame->depth[static_cast<size_t>(v) * 320 + u], z, 0.75 * slope + 1e-3 * z) << u << ", " << v;
      ++compared;
    }
  }
  EXPECT_GT(compared, 900);
}

TEST(RenderCameraSimulator, IlluminationEventScalesMeanIntensityAndAutoExposureRecovers) {
  const auto dir = testing::freshDir("illumination");
  auto scene = std::make_shared<Scene>(loadScene(testing::writeMarkerScene(dir).string()));
  CameraSimConfig config = cleanConfig();
  config.illumination_events.push_back({1.0, 3.0, 0.3, 0.0});  // sudden darkening to 30 % from 1 s to 3 s
  config.illumination_events.push_back({5.0, 6.0, 0.5, 0.4});  // gentle dip to 50 % with 0.4 s ramps
  CameraSimulator sim(scene, config, 1, 0);
  const auto pose = fixedPose(lookNorth({0, 0, 0}));
  const double before = mean(*sim.renderCameraPoses(500'000'000, pose)->image);
  const double during = mean(*sim.renderCameraPoses(1'500'000'000, pose)->image);
  const double ramp_half = mean(*sim.renderCameraPoses(5'200'000'000, pose)->image);
  const double after = mean(*sim.renderCameraPoses(7'000'000'000, pose)->image);
  EXPECT_NEAR(during / before, 0.3, 0.01);
  EXPECT_NEAR(ramp_half / before, 0.75, 0.01);  // half-way down the ramp to 0.5
  EXPECT_NEAR(after / before, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(illuminationFactor(config.illumination_events, 5.2), 0.75);

  // With auto-exposure the camera brings the dark scene back to the set point within a few frames.
  config.photometric.auto_exposure = true;
  config.photometric.target_mean = 60.0;
  config.photometric.ae_rate = 0.7;
  CameraSimulator ae(scene, config, 1, 0);
  double last = 0.0;
  for (TimeNs t = 1'000'000'000; t <= 2'500'000'000; t += 100'000'000) last = mean(*ae.renderCameraPoses(t, pose)->image);
  EXPECT_NEAR(last, 60.0, 3.0);
  const std::optional<CameraFrame> dark = ae.renderCameraPoses(2'600'000'000, pose);
  EXPECT_GT(dark->exposure_ms * dark->gain, 8.0 / 0.3 * 0.9 * 60.0 / before);
}

TEST(RenderCameraSimulator, MotionBlurLengthGrowsWithAngularSpeed) {
  const auto dir = testing::freshDir("blur");
  // A black wall, so the marker's spread is measured without any background.
  auto scene = std::make_shared<Scene>(loadScene(testing::writeMarkerScene(dir, 0.6, true, 0.0).string()));
  CameraSimConfig config = cleanConfig();
  config.photometric.exposure_ms = 12.0;
  config.photometric.responsivity = 20.0;
  config.blur.subframes = 16;
  CameraSimulator sim(scene, config, 1, 0);
  // Horizontal spread (second moment) of the central marker, which sits at the principal point at t = 0.
  auto spread = [&](double rate) {
    const auto pose = [rate](TimeNs t) { return lookNorth({0, 0, 0}, {0.0, rate * static_cast<double>(t) * 1e-9, 0.0}); };
    const GrayImage image = *sim.renderCameraPoses(0, pose)->image;
    double sw = 0, su = 0, suu = 0;
    for (int v = 114; v <= 144; ++v) {
      for (int u = 135; u <= 182; ++u) {  // the neighbouring markers (39 px away) stay outside
        const double w = image.pixels[static_cast<size_t>(v) * 320 + u];
        sw += w;
        su += w * u;
        suu += w * u * u;
      }
    }
    return suu / sw - (su / sw) * (su / sw);
  };
  const double static_var = spread(0.0);
  double previous = 0.0;
  for (double rate : {1.0, 3.0, 6.0}) {
    const double length = std::sqrt(12.0 * (spread(rate) - static_var));  // a box blur of length L adds L²/12
    const double expected = rate * 12e-3 * 170.0;                         // px swept during the exposure
    EXPECT_NEAR(length, expected, 0.05 * expected + 0.2) << "rate " << rate;
    RecordProperty("blur_length_px_at_" + std::to_string(static_cast<int>(rate)) + "_rad_s", std::to_string(length));
    EXPECT_GT(length, previous);
    previous = length;
  }
}

TEST(RenderCameraSimulator, BackendsAgreeAndOsMesaIsBitIdentical) {
  const auto dir = testing::freshDir("backends");
  auto scene = std::make_shared<Scene>(loadScene(testing::writeMarkerScene(dir).string()));
  CameraSimConfig config = cleanConfig();
  config.photometric.noise = true;
  config.photometric.vignetting = 0.3;
  const auto pose = fixedPose(lookNorth({1.3, -0.7, 0.4}, {0.05, -0.08, 0.1}));
  CameraSimulator a(scene, config, 7, 0);
  CameraSimulator b(scene, config, 7, 0);
  CameraSimulator other_seed(scene, config, 8, 0);
  const GrayImage ia = *a.renderCameraPoses(100'000'000, pose)->image;
  const GrayImage ib = *b.renderCameraPoses(100'000'000, pose)->image;
  EXPECT_EQ(ia.pixels, ib.pixels);
  EXPECT_NE(ia.pixels, other_seed.renderCameraPoses(100'000'000, pose)->image->pixels);
  EXPECT_NE(ia.pixels, a.renderCameraPoses(200'000'000, pose)->image->pixels);  // fresh noise per frame

  config.backend = GlBackend::kEglSurfaceless;
  std::unique_ptr<CameraSimulator> egl;
  try {
    egl = std::make_unique<CameraSimulator>(scene, config, 7, 0);
  } catch (const InputError& e) {
    GTEST_SKIP() << "EGL surfaceless unavailable here: " << e.what();
  }
  EXPECT_NE(egl->description().find("llvmpipe"), std::string::npos) << egl->description();
  const GrayImage ie = *egl->renderCameraPoses(100'000'000, pose)->image;
  int differing = 0;
  int max_diff = 0;
  for (size_t i = 0; i < ia.pixels.size(); ++i) {
    const int d = std::abs(ia.pixels[i] - ie.pixels[i]);
    differing += d > 0;
    max_diff = std::max(max_diff, d);
  }
  EXPECT_LE(max_diff, 2);
  EXPECT_LT(differing, static_cast<int>(ia.pixels.size() / 50));
  RecordProperty("egl_vs_osmesa_differing_pixels", differing);
}

TEST(RenderCameraSimulator, ScheduledDropsAndBlackFrames) {
  const auto dir = testing::freshDir("faults");
  auto scene = std::make_shared<Scene>(loadScene(testing::writeMarkerScene(dir).string()));
  CameraSimConfig config = cleanConfig();
  config.faults.drops.push_back({1.0, 1.25});
  config.faults.black.push_back({2.0, 2.0});
  CameraSimulator sim(scene, config, 1, 0);
  const auto pose = fixedPose(lookNorth({0, 0, 0}));
  const std::vector<TimeNs> times = sim.frameTimes(950'000'000, 2'050'000'000);
  ASSERT_EQ(times.size(), 11u);
  EXPECT_EQ(times.front(), 1'000'000'000);
  int dropped = 0;
  int black = 0;
  for (TimeNs t : times) {
    const std::optional<CameraFrame> frame = sim.renderCameraPoses(t, pose);
    if (!frame) {
      ++dropped;
      continue;
    }
    if (frame->black) {
      ++black;
      EXPECT_EQ(mean(*frame->image), 0.0);
    } else {
      EXPECT_GT(mean(*frame->image), 10.0);
    }
  }
  EXPECT_EQ(dropped, 3);  // 1.0, 1.1, 1.2 s
  EXPECT_EQ(black, 1);
  // run(): the same schedule through the body pose and the extrinsic; td shifts the exposure, not the stamps.
  config.td = 0.004;
  config.T_b_c.translation() = Eigen::Vector3d(0.2, 0.0, -1.0);
  CameraSimulator with_td(scene, config, 1, 0);
  std::vector<TimeNs> stamps;
  with_td.run(950'000'000, 2'050'000'000, [](TimeNs) { return Eigen::Isometry3d(lookNorth({0, 0, 0})); },
              [&](CameraFrame&& frame) {
                stamps.push_back(frame.t);
                EXPECT_NEAR((frame.T_w_c.translation() - lookNorth({0, 0, 0}) * Eigen::Vector3d(0.2, 0.0, -1.0)).norm(),
                            0.0, 1e-12);
              });
  EXPECT_EQ(stamps.size(), 8u);
}

// A 2 m x 2 m plate (instance 1) in the object's x-z plane (so it faces the camera when travelling east), driving
// east past the camera at 5 m/s, 15 m north of it, in front of the wall.
std::filesystem::path writeMovingScene(const std::filesystem::path& dir) {
  testing::writeMarkerScene(dir);
  std::string cube = "mtllib markers.mtl\n";
  int n = 0;
  testing::objQuadY(&cube, &n, Eigen::Vector3d(0, 0, -1.0), 1.0, 1.0, "wall");
  testing::writeText(dir / "cube.obj", cube);
  testing::writeText(dir / "moving.yaml",
                     "name: moving\nmesh_frame: ned\nsky_radiance: 0.0\nsun: {direction_ned: [1, 0, 0], ambient: 1.0, "
                     "diffuse: 0.0}\nstatic:\n  - mesh: markers.obj\nmoving:\n  - name: box\n    kind: vehicle\n"
                     "    mesh: cube.obj\n    level: mid\n    path: {mode: segment, speed: 5.0, waypoints: [[15, -10, 0], "
                     "[15, 10, 0]]}\n");
  return dir / "moving.yaml";
}

TEST(RenderCameraSimulator, MovingObjectFollowsItsPathAndTheMaskCoversIt) {
  const auto dir = testing::freshDir("moving");
  auto scene = std::make_shared<Scene>(loadScene(writeMovingScene(dir).string()));
  ASSERT_EQ(scene->moving.size(), 1u);
  CameraSimConfig config = cleanConfig();
  config.output_mask = true;
  config.output_depth = true;
  CameraSimulator sim(scene, config, 1, 0);
  const auto pose = fixedPose(lookNorth({0, 0, 0}));
  for (double t : {1.0, 2.0, 2.6, 5.0}) {  // 5 s: it has come back (segment mode)
    const std::optional<CameraFrame> frame = sim.renderCameraPoses(static_cast<TimeNs>(t * 1e9), pose);
    const Eigen::Vector3d centre = scene->moving[0].path.poseAt(t) * Eigen::Vector3d(0, 0, -1.0);
    Eigen::Vector2d uv;
    ASSERT_TRUE(sim.camera().project(pose(0).inverse() * centre, &uv));
    double su = 0, sv = 0, count = 0;
    for (int v = 0; v < 256; ++v) {
      for (int u = 0; u < 320; ++u) {
        const size_t i = static_cast<size_t>(v) * 320 + u;
        if (frame->mask[i] != 1) continue;
        su += u;
        sv += v;
        ++count;
        EXPECT_LT(frame->depth[i], 16.5f);  // the masked pixels are the cube, not the wall behind
      }
    }
    ASSERT_GT(count, 50) << "t = " << t;
    EXPECT_LT((Eigen::Vector2d(su / count, sv / count) - uv).norm(), 1.5) << "t = " << t << " at " << uv.transpose();
    EXPECT_EQ(frame->mask[static_cast<size_t>(std::lround(uv.y())) * 320 + std::lround(uv.x())], 1);
  }
  // Dynamic level "low" removes the (mid-level) object.
  config.dynamic_level = DynamicLevel::kLow;
  CameraSimulator low(scene, config, 1, 0);
  const std::vector<uint16_t> mask = low.renderCameraPoses(1'000'000'000, pose)->mask;
  EXPECT_EQ(std::count(mask.begin(), mask.end(), 1), 0);
}

TEST(RenderCameraSimulator, BadFilesGiveClearErrors) {
  const auto dir = testing::freshDir("errors");
  testing::writeMarkerScene(dir);
  auto expectError = [](const std::string& scene_file, const std::string& needle) {
    try {
      loadScene(scene_file);
      ADD_FAILURE() << "no error for " << scene_file;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  testing::writeText(dir / "missing_mesh.yaml", "name: x\nstatic:\n  - mesh: nowhere.obj\n");
  expectError((dir / "missing_mesh.yaml").string(), "nowhere.obj");
  testing::writeText(dir / "untextured.obj", "mtllib lost.mtl\nusemtl t\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n");
  testing::writeText(dir / "lost.mtl", "newmtl t\nKd 1 1 1\nmap_Kd no_such_texture.png\n");
  testing::writeText(dir / "missing_texture.yaml", "name: x\nstatic:\n  - mesh: untextured.obj\n");
  expectError((dir / "missing_texture.yaml").string(), "no_such_texture.png");
  testing::writeText(dir / "mesh.xyz123", "this is not a mesh\n");
  testing::writeText(dir / "unsupported.yaml", "name: x\nstatic:\n  - mesh: mesh.xyz123\n");
  expectError((dir / "unsupported.yaml").string(), "mesh.xyz123");
  testing::writeText(dir / "typo.yaml", "name: x\nstatic:\n  - mesh: markers.obj\n    instancs: []\n");
  expectError((dir / "typo.yaml").string(), "static[0].instancs");
  expectError((dir / "no_such_scene.yaml").string(), "no_such_scene.yaml");
}

TEST(RenderCameraSimulator, ConfigFromYamlIsStrict) {
  const YAML::Node good = YAML::Load(
      "{width: 320, height: 256, fx: 170, fy: 169, cx: 158.7, cy: 129.4, k1: -0.3, rate_hz: 20, td_ms: 5,"
      " photometric: {exposure_ms: 6, auto_exposure: true}, blur_subframes: 4, faults: {drops: [[1, 2]]},"
      " T_b_c: {translation: [0.1, 0, -0.2], rpy_deg: [0, 0, 90]}, dynamic_level: high, backend: egl}");
  const CameraSimConfig c = loadCameraSimConfig(good, "scenario.yaml", "camera");
  EXPECT_EQ(c.intrinsics.width, 320);
  EXPECT_DOUBLE_EQ(c.td, 0.005);
  EXPECT_EQ(c.blur.subframes, 4);
  EXPECT_TRUE(c.photometric.auto_exposure);
  EXPECT_EQ(c.backend, GlBackend::kEglSurfaceless);
  EXPECT_EQ(c.faults.drops.size(), 1u);
  EXPECT_NEAR((c.T_b_c.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  try {
    loadCameraSimConfig(YAML::Load("{width: 320, height: 256, fx: 170, fy: 169, cx: 1, cy: 1, blur: 3}"),
                        "scenario.yaml", "camera");
    FAIL() << "unknown key accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("camera.blur"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadCameraSimConfig(YAML::Load("{width: 320, height: 256, fx: 170, fy: 169, cx: 1}"), "s", "camera"),
               InputError);
}

TEST(RenderCameraSimulator, RollingShutterShearsAsTheRowTimesSay) {
  const auto dir = testing::freshDir("rolling_shutter");
  auto scene = std::make_shared<Scene>(loadScene(testing::writeMarkerScene(dir).string()));
  CameraSimConfig config = cleanConfig();
  config.intrinsics.k1 = config.intrinsics.k2 = config.intrinsics.p1 = config.intrinsics.p2 = 0.0;  // pinhole
  config.rolling_shutter.enabled = true;
  config.rolling_shutter.line_time_us = 30.0;
  config.rolling_shutter.bands = 32;
  CameraSimulator sim(scene, config, 1, 0);
  const double rate = 3.0;  // rad/s pan: 256 rows x 30 µs sweep 3.9 px
  const PoseFunction pose = [rate](TimeNs t) {
    return lookNorth({0, 0, 0}, {0.0, rate * static_cast<double>(t) * 1e-9, 0.0});
  };
  const GrayImage image = *sim.renderCameraPoses(0, pose)->image;
  int sheared = 0;
  for (const Eigen::Vector3d& c : testing::markerCentres()) {
    if (std::abs(c.y()) > 5.0) continue;  // the central columns
    // Row v is exposed at v x line_time: solve v = row of the projection with the pose at that time.
    Eigen::Vector2d uv;
    ASSERT_TRUE(sim.camera().project(pose(0).inverse() * c, &uv));
    const Eigen::Vector2d global_shutter = uv;
    for (int k = 0; k < 5; ++k) {
      ASSERT_TRUE(sim.camera().project(pose(static_cast<TimeNs>(uv.y() * 30e3)).inverse() * c, &uv));
    }
    if (!sim.camera().inImage(uv, 8.0)) continue;
    EXPECT_LT((testing::centroid(image, uv, 7, 30.0) - uv).norm(), 0.5) << c.transpose();
    if ((uv - global_shutter).norm() > 1.5) ++sheared;
  }
  EXPECT_GE(sheared, 3);  // the lower rows moved visibly
}

TEST(RenderCameraSimulator, CloudShadowsTakeTheConfiguredShareOfLight) {
  const auto dir = testing::freshDir("clouds");
  std::string obj = "mtllib g.mtl\n";
  int n = 0;
  testing::objQuadZ(&obj, &n, Eigen::Vector3d(0, 0, 0), 400.0, 400.0, "ground");
  testing::writeText(dir / "ground.obj", obj);
  testing::writeText(dir / "g.mtl", "newmtl ground\nKd 0.8 0.8 0.8\n");
  testing::writeText(dir / "scene.yaml", "name: ground\nmesh_frame: ned\nsky_radiance: 0.5\nsun: {direction_ned: [0, 0, 1],"
                                         " ambient: 1.0, diffuse: 0.0}\nstatic:\n  - mesh: ground.obj\n");
  auto scene = std::make_shared<Scene>(loadScene((dir / "scene.yaml").string()));
  CameraSimConfig config = cleanConfig();
  config.photometric.responsivity = 28.0;  // ground: 0.8 x 8 ms x 28 = 179 DN
  const auto pose = fixedPose(lookNorth({0, 0, -60.0}, {-1.2, 0.0, 0.0}));  // looking down at the ground
  CameraSimulator clear(scene, config, 1, 0);
  config.clouds.strength = 0.6;
  config.clouds.scale_m = 80.0;
  CameraSimulator cloudy(scene, config, 1, 0);
  const GrayImage a = *clear.renderCameraPoses(0, pose)->image;
  const GrayImage b = *cloudy.renderCameraPoses(0, pose)->image;
  const GrayImage later = *cloudy.renderCameraPoses(5'000'000'000, pose)->image;  // the wind moved the shadows
  double lo = 1.0, hi = 0.0;
  int shadowed = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    if (a.pixels[i] < 150) continue;  // ground only
    const double ratio = static_cast<double>(b.pixels[i]) / a.pixels[i];
    lo = std::min(lo, ratio);
    hi = std::max(hi, ratio);
    shadowed += ratio < 0.7;
  }
  EXPECT_NEAR(lo, 0.4, 0.02);  // full shadow takes 60 %
  EXPECT_NEAR(hi, 1.0, 0.01);  // and gaps between clouds are in full light
  EXPECT_GT(shadowed, 1000);
  EXPECT_NE(b.pixels, later.pixels);
}

}  // namespace
}  // namespace gvins::sim::render
