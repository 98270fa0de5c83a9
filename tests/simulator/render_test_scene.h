#pragma once
// Small scenes written by the render tests into a temporary folder (tests generate their own data).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gvins/common/rotation.h"

#include "gvins/simulator/render/camera_config.h"
#include "gvins/simulator/render/image_io.h"

namespace gvins::sim::render::testing {

/// Camera pose in the test scenes' w frame: at `p_w`, looking north (camera z = w x, camera x = w y, camera y = w
/// z), then rotated by the ZYX angles `rpy_c` in the camera frame.
inline Eigen::Isometry3d lookNorth(const Eigen::Vector3d& p_w, const Eigen::Vector3d& rpy_c = Eigen::Vector3d::Zero()) {
  Eigen::Matrix3d R_w_c0;
  R_w_c0 << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_w_c0 * rotationFromEuler(rpy_c);
  T.translation() = p_w;
  return T;
}

/// A fresh, empty temporary folder for one test.
inline std::filesystem::path freshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("gvins_render_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Appends to an OBJ text one axis-aligned quad in the plane x = const (normal along x, facing -x),
/// centred at `c` (NED, m), half sizes `hy`, `hz`, with the given material and uv range [0, uv_max].
inline void objQuadX(std::string* obj, int* vertex_count, const Eigen::Vector3d& c, double hy, double hz,
                     const std::string& material, double uv_max = 1.0) {
  char line[256];
  const double ys[4] = {-hy, hy, hy, -hy};
  const double zs[4] = {-hz, -hz, hz, hz};
  const double us[4] = {0, uv_max, uv_max, 0};
  const double vs[4] = {uv_max, uv_max, 0, 0};  // OBJ: v = 0 at the bottom; -z (up) is the top of the texture
  obj->append("usemtl " + material + "\n");
  for (int i = 0; i < 4; ++i) {
    std::snprintf(line, sizeof(line), "v %.6f %.6f %.6f\nvt %.6f %.6f\n", c.x(), c.y() + ys[i], c.z() + zs[i], us[i],
                  vs[i]);
    obj->append(line);
  }
  obj->append("vn -1 0 0\n");
  const int b = *vertex_count;
  std::snprintf(line, sizeof(line), "f %d/%d %d/%d %d/%d\nf %d/%d %d/%d %d/%d\n", b + 1, b + 1, b + 2, b + 2, b + 3,
                b + 3, b + 1, b + 1, b + 3, b + 3, b + 4, b + 4);
  obj->append(line);
  *vertex_count += 4;
}

/// Same for a quad in the plane y = const (normal along y), half sizes `hx`, `hz`.
inline void objQuadY(std::string* obj, int* vertex_count, const Eigen::Vector3d& c, double hx, double hz,
                     const std::string& material) {
  char line[256];
  const double xs[4] = {-hx, hx, hx, -hx};
  const double zs[4] = {-hz, -hz, hz, hz};
  obj->append("usemtl " + material + "\n");
  for (int i = 0; i < 4; ++i) {
    std::snprintf(line, sizeof(line), "v %.6f %.6f %.6f\n", c.x() + xs[i], c.y(), c.z() + zs[i]);
    obj->append(line);
  }
  const int b = *vertex_count;
  std::snprintf(line, sizeof(line), "f %d %d %d\nf %d %d %d\n", b + 1, b + 2, b + 3, b + 1, b + 3, b + 4);
  obj->append(line);
  *vertex_count += 4;
}

/// Same for a horizontal quad (plane z = const), for ground planes.
inline void objQuadZ(std::string* obj, int* vertex_count, const Eigen::Vector3d& c, double hx, double hy,
                     const std::string& material, double uv_max = 1.0) {
  char line[256];
  const double xs[4] = {-hx, hx, hx, -hx};
  const double ys[4] = {-hy, -hy, hy, hy};
  const double us[4] = {0, uv_max, uv_max, 0};
  const double vs[4] = {0, 0, uv_max, uv_max};
  obj->append("usemtl " + material + "\n");
  for (int i = 0; i < 4; ++i) {
    std::snprintf(line, sizeof(line), "v %.6f %.6f %.6f\nvt %.6f %.6f\n", c.x() + xs[i], c.y() + ys[i], c.z(), us[i],
                  vs[i]);
    obj->append(line);
  }
  const int b = *vertex_count;
  std::snprintf(line, sizeof(line), "f %d/%d %d/%d %d/%d\nf %d/%d %d/%d %d/%d\n", b + 1, b + 1, b + 2, b + 2, b + 3,
                b + 3, b + 1, b + 1, b + 3, b + 3, b + 4, b + 4);
  obj->append(line);
  *vertex_count += 4;
}

inline void writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
}

/// MTL with a dark "wall" and a white "marker" (untextured) material, and optionally a textured one.
inline std::string markerMtl(const std::string& texture_file = "", double wall_albedo = 0.1) {
  const std::string w = std::to_string(wall_albedo);
  std::string mtl = "newmtl wall\nKd " + w + " " + w + " " + w + "\nnewmtl marker\nKd 1 1 1\nmap_Kd blob.png\n";
  if (!texture_file.empty()) mtl += "newmtl textured\nKd 1 1 1\nmap_Kd " + texture_file + "\n";
  return mtl;
}

/// Marker centres (NED, m) on a wall 20 m north of the origin, spread over the field of view.
inline std::vector<Eigen::Vector3d> markerCentres() {
  std::vector<Eigen::Vector3d> centres;
  for (int iz = -2; iz <= 2; ++iz) {
    for (int iy = -3; iy <= 3; ++iy) centres.emplace_back(19.9, 4.6 * iy, 3.9 * iz);
  }
  return centres;
}

/// A smooth marker texture: a Gaussian blob (σ = size/7) on black, so marker centroids are free of aliasing.
inline void writeBlobTexture(const std::filesystem::path& file, int size = 64) {
  GrayImage image;
  image.width = image.height = size;
  image.pixels.resize(static_cast<size_t>(size) * size);
  const double c = 0.5 * (size - 1);
  const double sigma = size / 7.0;
  for (int v = 0; v < size; ++v) {
    for (int u = 0; u < size; ++u) {
      const double r2 = (u - c) * (u - c) + (v - c) * (v - c);
      image.pixels[static_cast<size_t>(v) * size + u] =
          static_cast<uint8_t>(std::lround(255.0 * std::exp(-0.5 * r2 / (sigma * sigma))));
    }
  }
  writeGrayPng(file.string(), image);
}

/// Writes markers.obj/.mtl (wall at x = 20 m, textured blob markers 10 cm in front of it; markers = false: the wall
/// only) and scene.yaml (NED mesh axes, uniform light: ambient 1). Returns the scene file.
inline std::filesystem::path writeMarkerScene(const std::filesystem::path& dir, double marker_half_size = 0.6,
                                              bool markers = true, double wall_albedo = 0.1) {
  writeBlobTexture(dir / "blob.png");
  std::string obj = "mtllib markers.mtl\n";
  int n = 0;
  objQuadX(&obj, &n, Eigen::Vector3d(20.0, 0.0, 0.0), 60.0, 40.0, "wall");
  if (markers) {
    for (const Eigen::Vector3d& c : markerCentres()) objQuadX(&obj, &n, c, marker_half_size, marker_half_size, "marker");
  }
  writeText(dir / "markers.obj", obj);
  writeText(dir / "markers.mtl", markerMtl("", wall_albedo));
  writeText(dir / "scene.yaml",
            "name: markers\nmesh_frame: ned\nsky_radiance: 0.0\nsun: {direction_ned: [1, 0, 0], ambient: 1.0, "
            "diffuse: 0.0}\nstatic:\n  - mesh: markers.obj\n");
  return dir / "scene.yaml";
}

/// Intensity-weighted centroid of the pixels above `background` in the square of `radius` around `guess` (pixel
/// centres at integer coordinates); (-1e9, -1e9) when none is above: the measured position of a rendered marker.
inline Eigen::Vector2d centroid(const GrayImage& image, const Eigen::Vector2d& guess, int radius, double background) {
  double sw = 0, su = 0, sv = 0;
  for (int v = static_cast<int>(guess.y()) - radius; v <= static_cast<int>(guess.y()) + radius; ++v) {
    for (int u = static_cast<int>(guess.x()) - radius; u <= static_cast<int>(guess.x()) + radius; ++u) {
      if (u < 0 || v < 0 || u >= image.width || v >= image.height) continue;
      const double w = std::max(0.0, image.pixels[static_cast<size_t>(v) * image.width + u] - background);
      sw += w;
      su += w * u;
      sv += w * v;
    }
  }
  return sw > 0 ? Eigen::Vector2d(su / sw, sv / sw) : Eigen::Vector2d(-1e9, -1e9);
}

/// A small, strongly distorted camera (160x128, k1 -0.25) with auto-exposure, depth and mask output: frames that
/// depend on the frame before (the exposure) and carry every per-frame output, for tests that compare frames.
inline CameraSimConfig distortedAutoExposureCamera() {
  CameraSimConfig c;
  c.intrinsics.width = 160;
  c.intrinsics.height = 128;
  c.intrinsics.fx = 85.0;
  c.intrinsics.fy = 84.5;
  c.intrinsics.cx = 79.3;
  c.intrinsics.cy = 64.7;
  c.intrinsics.k1 = -0.25;
  c.intrinsics.k2 = 0.08;
  c.photometric.auto_exposure = true;
  c.photometric.target_mean = 90.0;
  c.output_depth = true;
  c.output_mask = true;
  return c;
}

}  // namespace gvins::sim::render::testing
