#include "gvins/simulator/world/scene_builder.h"

#include <cstdio>
#include <fstream>

#include "gvins/common/error.h"
#include "gvins/simulator/render/image_io.h"

namespace gvins::sim::world {

namespace {
std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.2f", v);
  return b;
}
std::string point(const Eigen::Vector3d& p) {
  char b[96];
  std::snprintf(b, sizeof(b), "[%.2f, %.2f, %.2f]", p.x(), p.y(), p.z());
  return b;
}
}  // namespace

Builder::Builder(std::filesystem::path dir, std::string name, uint64_t seed)
    : dir_(std::move(dir)), name_(std::move(name)), seed_(seed), rng_(seed, "scene:" + name_) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw InputError(dir_.string(), 0, "", "cannot create directory: " + ec.message());
}

void Builder::addTexturedMaterial(const std::string& key, double gray, const GrayImage& image) {
  const std::string file = name_ + "_" + key + ".png";
  render::writeGrayPng((dir_ / file).string(), image);
  materials_.push_back({key, gray, file});
}

MeshPart& Builder::part(const std::string& material) {
  MeshPart& p = parts_[material];
  p.material = material;
  return p;
}

size_t Builder::write(const std::string& gltf_name, const std::string& generator) {
  std::vector<MeshPart> parts;
  size_t triangles = 0;
  for (auto& [key, p] : parts_) {
    // A part asked for but left without triangles (e.g. a short campus stretch whose buildings all drew the other
    // facade) is not written: a glTF mesh without faces is refused by the loader (assimp).
    if (p.triangleCount() == 0) continue;
    triangles += p.triangleCount();
    parts.push_back(p);
  }
  writeGltf((dir_ / gltf_name).string(), parts, materials_, generator);
  return triangles;
}

void MovingList::add(const std::string& name, const std::string& kind, const std::string& level,
                     const std::string& mode, double speed, double offset,
                     const std::vector<Eigen::Vector3d>& waypoints, const std::string& mesh_dir) {
  const std::string mesh = kind == "vehicle" ? "car" : kind;
  yaml_ += "  - name: " + name + "\n    kind: " + kind + "\n    mesh: " + mesh_dir + mesh + ".gltf\n    level: " +
           level + "\n    path: {mode: " + mode + ", speed: " + fmt(speed) + ", start_offset: " + fmt(offset) +
           ", waypoints: [";
  for (size_t i = 0; i < waypoints.size(); ++i) yaml_ += (i ? ", " : "") + point(waypoints[i]);
  yaml_ += "]}\n";
}

const char* level(int i) {
  static const char* kLevels[] = {"low", "mid", "high"};
  return kLevels[i % 3];
}

void tree(Builder& b, const Eigen::Vector3d& base, double height) {
  b.part("bark").addCylinder(base, 0.18 + 0.02 * height, height * 0.55, 8, 1.0);
  b.part("foliage").addEllipsoid(base + Eigen::Vector3d(0, 0, -height * 0.7),
                                 Eigen::Vector3d(0.25, 0.25, 0.3) * height, 1, 0.6);
}

void writeSceneFile(const std::filesystem::path& file, const std::string& header, const std::string& gltf,
                    const std::string& extra, const MovingList& moving, const std::string& name) {
  std::ofstream out(file);
  out << header << "name: " << (name.empty() ? file.parent_path().filename().string() : name)
      << "\nmesh_frame: y_up\n" << extra << "static:\n  - mesh: " << gltf << "\n"
      // An empty list is written as one: "moving:" alone would be null, which the scene loader refuses.
      << (moving.yaml().empty() ? std::string("moving: []\n") : "moving:\n" + moving.yaml());
  if (!out) throw InputError(file.string(), 0, "", "cannot write scene file");
}

}  // namespace gvins::sim::world
