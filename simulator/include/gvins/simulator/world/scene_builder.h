#pragma once
// Writing one generated scene: the parts of its glTF file by material, its textures (PNG, one seeded random stream
// per texture), its moving objects and the scene file (render/scene.h). Shared by gvins_scene_gen (the shipped
// scenes) and the world generator (worlds along scenario routes).

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gvins/common/measurements.h"
#include "gvins/simulator/random_stream.h"
#include "gvins/simulator/world/mesh_builder.h"

namespace gvins::sim::world {

/// Collects the parts of one glTF file by material and its textures, in `dir` (created).
class Builder {
 public:
  Builder(std::filesystem::path dir, std::string name, uint64_t seed);
  RandomStream& rng() { return rng_; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * rng_.uniform(); }

  /// Registers a material with a texture produced by `make` (its own random stream, so textures do not shift
  /// when geometry changes), written as `<name>_<key>.png`.
  template <typename Make>
  void material(const std::string& key, double gray, Make make) {
    RandomStream texture_rng(seed_, "texture:" + name_ + ":" + key);
    addTexturedMaterial(key, gray, make(texture_rng));
  }
  void plainMaterial(const std::string& key, double gray) { materials_.push_back({key, gray, ""}); }
  MeshPart& part(const std::string& material);
  /// Writes `gltf_name` (+ .bin) with every part, sorted by material key; returns the triangle count.
  size_t write(const std::string& gltf_name, const std::string& generator = "gvins_scene_gen");
  const std::filesystem::path& dir() const { return dir_; }

 private:
  void addTexturedMaterial(const std::string& key, double gray, const GrayImage& image);

  std::filesystem::path dir_;
  std::string name_;
  uint64_t seed_;
  RandomStream rng_;
  std::vector<MaterialDef> materials_;
  std::map<std::string, MeshPart> parts_;
};

/// Moving objects of a scene file (YAML text of its `moving:` list).
class MovingList {
 public:
  /// `mesh_dir`: where the object meshes are, relative to the scene file (kind vehicle uses car.gltf).
  void add(const std::string& name, const std::string& kind, const std::string& level, const std::string& mode,
           double speed, double offset, const std::vector<Eigen::Vector3d>& waypoints,
           const std::string& mesh_dir = "../objects/");
  const std::string& yaml() const { return yaml_; }

 private:
  std::string yaml_;
};

/// "low", "mid", "high" for i = 0, 1, 2 (cycling).
const char* level(int i);

/// A tree: bark cylinder and foliage ellipsoid, `height` m tall, standing on `base` (NED, z = ground).
void tree(Builder& b, const Eigen::Vector3d& base, double height);

/// Writes a scene file: `header` (comment lines), name (`name`, else the folder's name), mesh_frame y_up, `extra`
/// (sky, sun, light zones), one static mesh and the moving list. Throws InputError when it cannot be written.
void writeSceneFile(const std::filesystem::path& file, const std::string& header, const std::string& gltf,
                    const std::string& extra, const MovingList& moving, const std::string& name = "");

}  // namespace gvins::sim::world
