#pragma once
/// Scenes for the rendered camera: meshes in standard formats (glTF 2.0, OBJ/MTL, PLY, anything assimp reads)
/// with their textures, placed in the world frame w (NED) by a scene file, plus moving objects on paths and
/// illumination zones.
///
/// Scene file (YAML; relative paths are relative to the scene file):
///   name: campus
///   mesh_frame: y_up            # axes of the mesh files: y_up (glTF / Blender export: x east, y up, z south),
///                               # z_up (Blender's own axes: x east, y north, z up) or ned; per entry overridable
///   sky_radiance: 0.9           # radiance of the background (same scale as lit albedo, nominally 0..1)
///   sun: {direction_ned: [0.3, 0.2, 0.93], ambient: 0.45, diffuse: 0.55}   # direction the light travels
///   static:
///     - mesh: campus.gltf
///       instances:              # optional; default one instance at the identity
///         - {translation: [0, 0, 0], rpy_deg: [0, 0, 0], scale: 1.0}    # T_w_m: m = mesh axes in NED after mesh_frame
///   moving:
///     - name: bus1
///       kind: vehicle           # vehicle | pedestrian | bicycle
///       mesh: objects/car.gltf  # forward +x, left... in the mesh's own mesh_frame; origin on the ground
///       path: {mode: loop, speed: 8.0, start_offset: 0.0, waypoints: [[0, 0, 0], [100, 0, 0]]}  # w, m, m/s
///       level: low              # the lowest dynamic level at which the object exists: low | mid | high
///   light_zones:                # surfaces inside the box receive `factor` x the light (tunnels, deep shade)
///     - {min: [0, -5, -6], max: [80, 5, 0.5], factor: 0.06, soft_edge: 4.0}   # w, m
///     # or a segment zone: a box from `from` to `to` (horizontal, w x/y), half_width to each side, z: [min, max];
///     # a chain of them follows a route through a turn (a generated world's tunnel, doc/world_generator.md)
///     - {from: [0, 0], to: [40, 10], half_width: 8.5, z: [-12, 6], factor: 0.06, soft_edge: 4.0}
/// Unknown keys, missing required keys and bad values are InputErrors naming the file, line and key path.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gvins::sim::render {

/// An 8-bit grayscale texture, row 0 at the top of the image.
struct TextureImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;
  std::string source;  ///< file (or "model.glb[*0]" for embedded) it was read from
};

/// One triangle mesh with one material, indexed, in the model's mesh axes (after mesh_frame conversion: NED).
struct MeshGeometry {
  std::vector<Eigen::Vector3f> positions;  ///< m
  std::vector<Eigen::Vector3f> normals;    ///< unit
  std::vector<Eigen::Vector2f> uvs;        ///< texture coordinates, v = 0 at the top row of the texture
  std::vector<float> shade;                ///< per-vertex albedo factor (vertex colour luminance, else 1)
  std::vector<uint32_t> indices;           ///< triangles
  int material = 0;                        ///< index into Model::materials
};

/// Surface reflectance: albedo = base_albedo x texture (if any) x vertex shade.
struct Material {
  std::shared_ptr<const TextureImage> texture;  ///< may be null: untextured
  float base_albedo = 0.7f;                     ///< 0..1, from the material's diffuse / base colour luminance
};

/// A loaded mesh file.
struct Model {
  std::string source;
  std::vector<MeshGeometry> meshes;
  std::vector<Material> materials;
  /// Number of triangles over all meshes.
  size_t triangleCount() const;
};

/// Axes convention of a mesh file.
enum class MeshFrame { kYUp, kZUp, kNed };

/// Rotation taking mesh-file coordinates to NED-aligned coordinates for a convention.
Eigen::Matrix3d meshFrameToNed(MeshFrame frame);

/// Loads a mesh file with assimp (node transforms baked in, triangulated, normals generated if missing),
/// converting its axes to NED with `frame`. Textures (PNG/JPEG, external or embedded) are read as grayscale.
/// Throws InputError naming the file: missing file, unsupported format, missing texture (naming the texture).
Model loadModel(const std::string& path, MeshFrame frame);

/// How a moving object travels its waypoints.
enum class PathMode {
  kLoop,     ///< closed polyline, last waypoint back to the first, forever
  kSegment,  ///< open polyline, first to last and back again (ping-pong)
};

/// Dynamic level of a scene: how much of the view moves. kNone removes all moving objects.
enum class DynamicLevel { kNone = 0, kLow = 1, kMid = 2, kHigh = 3 };
/// "none" | "low" | "mid" | "high"; throws InputError naming `where` otherwise.
DynamicLevel parseDynamicLevel(const std::string& name, const std::string& where);

/// A path in w (m) travelled at constant speed.
struct ObjectPath {
  std::vector<Eigen::Vector3d> waypoints_w;  ///< at least 2, consecutive points distinct
  PathMode mode = PathMode::kLoop;
  double speed = 1.0;         ///< m/s, >= 0
  double start_offset = 0.0;  ///< arc length (m) at scene time 0

  /// Length of one traversal (m): closed length for loops, open length for segments.
  double length() const;
  /// Pose T_w_o at scene time t (s): position on the path, x axis along the direction of travel, z down
  /// (heading about the NED down axis; the path's slope pitches the object).
  Eigen::Isometry3d poseAt(double t) const;
};

/// An object moving through the scene; occludes and gets its own instance id in the mask.
struct MovingObject {
  std::string name;
  std::string kind;  ///< vehicle | pedestrian | bicycle
  std::shared_ptr<const Model> model;
  ObjectPath path;
  DynamicLevel level = DynamicLevel::kLow;
  uint16_t instance_id = 1;  ///< 1..65535 in the instance mask (0 is the static world)
};

/// A placed copy of a static model.
struct StaticInstance {
  std::shared_ptr<const Model> model;
  Eigen::Affine3d T_w_m = Eigen::Affine3d::Identity();  ///< mesh (NED-converted) to world, may scale
};

/// An axis-aligned box in w whose surfaces get `factor` x the light, blended over `soft_edge` m inside its faces
/// (a surface closer than soft_edge to a face gets only part of the darkening: make the box reach at least soft_edge
/// beyond the surfaces that should be fully dark, e.g. a tunnel's walls, floor and ceiling).
struct LightZone {
  Eigen::Vector3d min_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_w = Eigen::Vector3d::Zero();
  double factor = 0.1;
  double soft_edge = 1.0;
};

/// A box along the horizontal segment from `a` to `b` (w x/y), `half_width` m to each side, from z_min to z_max (w
/// z, down), whose surfaces get `factor` x the light, blended over `soft_edge` m inside its faces as a LightZone.
/// Overlapping segment zones do not compound: the darkest one applies (segmentZonesFactor), so a chain of them
/// along a route is as dark in its joints as along its pieces. At most 32 per scene.
struct SegmentZone {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  double half_width = 1.0;
  double z_min = 0.0;
  double z_max = 0.0;
  double factor = 0.1;
  double soft_edge = 1.0;
};
constexpr size_t kMaxSegmentZones = 32;

/// Weight in [0, 1] of zone `z` at w point p: 1 deeper than soft_edge inside every face, 0 outside (what the
/// shader computes per fragment, scene_renderer.cpp).
double segmentZoneWeight(const SegmentZone& z, const Eigen::Vector3d& p_w);
/// The light factor of all segment zones at p: the smallest mix(1, factor, weight) over them (1 outside all).
double segmentZonesFactor(const std::vector<SegmentZone>& zones, const Eigen::Vector3d& p_w);

/// A complete scene, ready for the renderer.
struct Scene {
  std::string name;
  std::string source;  ///< scene file
  double sky_radiance = 0.9;
  Eigen::Vector3d sun_direction_w = Eigen::Vector3d(0.3, 0.2, 0.93).normalized();  ///< direction light travels
  double ambient = 0.45;
  double diffuse = 0.55;
  std::vector<StaticInstance> statics;
  std::vector<MovingObject> moving;
  std::vector<LightZone> light_zones;
  std::vector<SegmentZone> segment_zones;  ///< from light_zones entries with from/to (scene file order)

  /// Triangles of the static world (all instances) plus one copy of each moving object.
  size_t triangleCount() const;
};

/// Reads a scene file and every mesh it names. Throws InputError naming the file, line and key path.
Scene loadScene(const std::string& scene_file);

}  // namespace gvins::sim::render
