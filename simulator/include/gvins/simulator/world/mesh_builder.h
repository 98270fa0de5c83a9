#pragma once
// Procedural geometry for the scene generators (gvins_scene_gen's shipped scenes, world_generator.h's worlds): indexed triangle meshes built in the world frame (NED, m), one mesh
// per material, written to glTF 2.0 by gltf_writer.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gvins/common/measurements.h"

namespace gvins::sim::world {

/// Vertices and triangles of one material.
struct MeshPart {
  std::string material;  ///< key into the material table
  std::vector<Eigen::Vector3f> positions;  ///< NED, m
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector2f> uvs;        ///< glTF convention: (0, 0) top-left of the texture
  std::vector<uint32_t> indices;

  size_t triangleCount() const { return indices.size() / 3; }
  /// A planar quad a-b-c-d (counter-clockwise seen from the normal side) with uv corners (0,0) (u,0) (u,v) (0,v)
  /// scaled by uv_size (texture repeats).
  void addQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
               const Eigen::Vector2d& uv_size);
  /// An axis-aligned box (NED) from min to max, its 6 faces textured with `uv_per_m` texture repeats per metre
  /// (uv_per_m <= 0: each face maps the whole texture once). `bottom`: include the face at max.z (the floor side).
  void addBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max, double uv_per_m, bool bottom = false);
  /// A vertical cylinder (axis along down), radius r, from z_top (smaller) to z_bottom, `sides` facets.
  void addCylinder(const Eigen::Vector3d& base_centre, double r, double height, int sides, double uv_per_m);
  /// An icosphere of `subdivisions` levels (20 x 4^s triangles), centre c, radii (rx, ry, rz).
  void addEllipsoid(const Eigen::Vector3d& c, const Eigen::Vector3d& radii, int subdivisions, double uv_scale);
  /// A height field over [x0, x1] x [y0, y1] with nx x ny cells: z = height(x, y) (NED down), texture repeating
  /// every `tile_m` metres.
  void addHeightField(double x0, double x1, double y0, double y1, int nx, int ny,
                      const std::function<double(double, double)>& height, double tile_m);
  /// Applies T to the part (positions and normals).
  void transform(const Eigen::Isometry3d& T);
  /// Appends another part of the same material.
  void append(const MeshPart& other);
};

/// A material: base gray (0..1) and an optional texture file name (relative to the glTF file).
struct MaterialDef {
  std::string name;
  double gray = 1.0;
  std::string texture;  ///< PNG file name, empty: untextured
};

/// Writes a glTF 2.0 file (JSON `file` + binary `<stem>.bin` beside it) with y-up axes (glTF spec; converted from
/// NED: x = east, y = up, z = south), one mesh per part. Throws InputError if the files cannot be written.
/// `generator` is the asset.generator string of the file.
void writeGltf(const std::string& file, const std::vector<MeshPart>& parts, const std::vector<MaterialDef>& materials,
               const std::string& generator = "gvins_scene_gen");

}  // namespace gvins::sim::world
