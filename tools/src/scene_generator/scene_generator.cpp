#include "gvins/tools/scene_generator.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "gvins/common/error.h"
#include "gvins/simulator/random_stream.h"
#include "gvins/simulator/render/image_io.h"
#include "mesh_builder.h"
#include "textures.h"

namespace gvins::tools {

using scenegen::MaterialDef;
using scenegen::MeshPart;
using V3 = Eigen::Vector3d;

namespace {

// Collects the parts of one glTF file by material, its textures and the scene file's moving objects.
class Builder {
 public:
  Builder(std::filesystem::path dir, std::string name, uint64_t seed)
      : dir_(std::move(dir)), name_(std::move(name)), seed_(seed), rng_(seed, "scene:" + name_) {
    std::filesystem::create_directories(dir_);
  }
  sim::RandomStream& rng() { return rng_; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * rng_.uniform(); }

  /// Registers a material with a texture produced by `make` (its own random stream, so textures do not shift
  /// when geometry changes).
  template <typename Make>
  void material(const std::string& key, double gray, Make make) {
    sim::RandomStream texture_rng(seed_, "texture:" + name_ + ":" + key);
    const GrayImage image = make(texture_rng);
    const std::string file = name_ + "_" + key + ".png";
    sim::render::writeGrayPng((dir_ / file).string(), image);
    materials_.push_back({key, gray, file});
  }
  void plainMaterial(const std::string& key, double gray) { materials_.push_back({key, gray, ""}); }
  MeshPart& part(const std::string& material) {
    MeshPart& p = parts_[material];
    p.material = material;
    return p;
  }
  size_t write(const std::string& gltf_name) {
    std::vector<MeshPart> parts;
    size_t triangles = 0;
    for (auto& [key, p] : parts_) {
      triangles += p.triangleCount();
      parts.push_back(p);
    }
    scenegen::writeGltf((dir_ / gltf_name).string(), parts, materials_);
    return triangles;
  }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::string name_;
  uint64_t seed_;
  sim::RandomStream rng_;
  std::vector<MaterialDef> materials_;
  std::map<std::string, MeshPart> parts_;
};

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.2f", v);
  return b;
}
std::string point(const V3& p) {
  char b[96];
  std::snprintf(b, sizeof(b), "[%.2f, %.2f, %.2f]", p.x(), p.y(), p.z());
  return b;
}

// Moving objects of a scene file.
class MovingList {
 public:
  void add(const std::string& name, const std::string& kind, const std::string& level, const std::string& mode,
           double speed, double offset, const std::vector<V3>& waypoints) {
    const std::string mesh = kind == "vehicle" ? "car" : kind;
    yaml_ += "  - name: " + name + "\n    kind: " + kind + "\n    mesh: ../objects/" + mesh + ".gltf\n    level: " +
             level + "\n    path: {mode: " + mode + ", speed: " + fmt(speed) + ", start_offset: " + fmt(offset) +
             ", waypoints: [";
    for (size_t i = 0; i < waypoints.size(); ++i) yaml_ += (i ? ", " : "") + point(waypoints[i]);
    yaml_ += "]}\n";
  }
  const std::string& yaml() const { return yaml_; }

 private:
  std::string yaml_;
};

const char* level(int i) {
  static const char* kLevels[] = {"low", "mid", "high"};
  return kLevels[i % 3];
}

void tree(Builder& b, const V3& base, double height) {
  b.part("bark").addCylinder(base, 0.18 + 0.02 * height, height * 0.55, 8, 1.0);
  b.part("foliage").addEllipsoid(base + V3(0, 0, -height * 0.7), V3(0.25, 0.25, 0.3) * height, 1, 0.6);
}

void writeSceneFile(const std::filesystem::path& file, const std::string& header, const std::string& gltf,
                    const std::string& extra, const MovingList& moving) {
  std::ofstream out(file);
  out << header << "name: " << file.parent_path().filename().string() << "\nmesh_frame: y_up\n" << extra
      << "static:\n  - mesh: " << gltf << "\n"
      // An empty list is written as one: "moving:" alone would be null, which the scene loader refuses.
      << (moving.yaml().empty() ? std::string("moving: []\n") : "moving:\n" + moving.yaml());
  if (!out) throw InputError(file.string(), 0, "", "cannot write scene file");
}

std::string playground(const std::filesystem::path& root, uint64_t seed) {
  Builder b(root / "playground", "playground", seed);
  b.material("ground", 1.0, [](sim::RandomStream& r) { return scenegen::groundTexture(1024, r, 0.5); });
  b.material("crate", 1.0, [](sim::RandomStream& r) { return scenegen::crateTexture(256, r); });
  b.material("bark", 1.0, [](sim::RandomStream& r) { return scenegen::barkTexture(128, r); });
  b.material("foliage", 1.0, [](sim::RandomStream& r) { return scenegen::foliageTexture(256, r); });
  // Ground with a large mound (7 m high, σ = 18 m) centred at (60, 50), flat (z = 0) within ~25 m of the origin.
  const auto height = [](double x, double y) {
    const double r2 = (x - 60) * (x - 60) + (y - 50) * (y - 50);
    return -7.0 * std::exp(-r2 / (2 * 18.0 * 18.0));
  };
  b.part("ground").addHeightField(-150, 150, -150, 150, 80, 80, height, 12.0);
  for (int i = 0; i < 70; ++i) {  // crates and blocks
    const double a = b.uniform(0, 2 * M_PI), r = b.uniform(25, 140);
    const V3 c(r * std::cos(a), r * std::sin(a), 0);
    const V3 s(b.uniform(0.8, 3.0), b.uniform(0.8, 3.0), b.uniform(0.6, 2.5));
    const double ground = height(c.x(), c.y());
    b.part("crate").addBox(V3(c.x() - s.x() / 2, c.y() - s.y() / 2, ground - s.z()),
                           V3(c.x() + s.x() / 2, c.y() + s.y() / 2, ground + 0.3), 0.0);
  }
  for (int i = 0; i < 40; ++i) {  // posts: thin vertical features at mid range
    const double a = b.uniform(0, 2 * M_PI), r = b.uniform(25, 90);
    const V3 base(r * std::cos(a), r * std::sin(a), 0.2);
    b.part("crate").addCylinder(base + V3(0, 0, height(base.x(), base.y())), 0.12, b.uniform(1.5, 3.5), 6, 1.0);
  }
  for (int i = 0; i < 36; ++i) {
    const double a = b.uniform(0, 2 * M_PI), r = b.uniform(95, 145);
    const V3 base(r * std::cos(a), r * std::sin(a), 0.3);
    tree(b, base, b.uniform(6, 12));
  }
  const size_t triangles = b.write("playground.gltf");
  MovingList moving;
  for (int i = 0; i < 6; ++i) {
    const double a = b.uniform(0, 2 * M_PI), r = b.uniform(20, 60);
    const V3 p(r * std::cos(a), r * std::sin(a), 0);
    const double h = b.uniform(0, 2 * M_PI), l = b.uniform(15, 40);
    moving.add("walker" + std::to_string(i), "pedestrian", level(i), "segment", b.uniform(1.0, 1.7), b.uniform(0, l),
               {p, p + V3(l * std::cos(h), l * std::sin(h), 0)});
  }
  for (int i = 0; i < 3; ++i) {
    const double r = 30 + 12 * i;
    std::vector<V3> loop;
    for (int k = 0; k < 12; ++k) loop.emplace_back(r * std::cos(k * M_PI / 6), r * std::sin(k * M_PI / 6), 0);
    moving.add("cyclist" + std::to_string(i), "bicycle", level(i), "loop", b.uniform(3.5, 6.0), b.uniform(0, 100), loop);
  }
  const std::string header = "# Generated by gvins_scene_gen (seed " + std::to_string(seed) + "), " +
                             std::to_string(triangles) +
                             " static triangles. Open sky; 300 m x 300 m textured ground, flat near the origin;\n"
                             "# a 7 m mound at (60, 50); crates, posts (r 25-140 m) and trees (r 95-145 m).\n";
  writeSceneFile(b.dir() / "scene.yaml", header, "playground.gltf",
                 "sky_radiance: 0.95\nsun: {direction_ned: [0.4, 0.3, 0.87], ambient: 0.45, diffuse: 0.6}\n", moving);
  return (b.dir() / "scene.yaml").string();
}

std::string campus(const std::filesystem::path& root, uint64_t seed) {
  Builder b(root / "campus", "campus", seed);
  b.material("grass", 1.0, [](sim::RandomStream& r) { return scenegen::groundTexture(512, r, 0.45); });
  b.material("road", 1.0, [](sim::RandomStream& r) { return scenegen::roadTexture(512, r); });
  b.material("sidewalk", 1.0, [](sim::RandomStream& r) { return scenegen::concreteTexture(256, r); });
  b.material("facade_a", 1.0, [](sim::RandomStream& r) { return scenegen::facadeTexture(512, 4, 4, 1.0, r); });
  b.material("facade_b", 0.85, [](sim::RandomStream& r) { return scenegen::facadeTexture(512, 3, 4, 0.7, r); });
  b.material("bark", 1.0, [](sim::RandomStream& r) { return scenegen::barkTexture(128, r); });
  b.material("foliage", 1.0, [](sim::RandomStream& r) { return scenegen::foliageTexture(256, r); });
  b.part("grass").addHeightField(-220, 220, -220, 220, 22, 22, [](double, double) { return 0.0; }, 10.0);
  // Avenue: road texture across the 14 m width, repeating every 14 m along x.
  for (double x = -210; x < 210; x += 14) {
    b.part("road").addQuad(V3(x, -7, -0.02), V3(x, 7, -0.02), V3(x + 14, 7, -0.02), V3(x + 14, -7, -0.02), {1.0, 1.0});
  }
  for (double side : {-1.0, 1.0}) {
    b.part("sidewalk").addBox(V3(-210, side > 0 ? 7 : -10, -0.15), V3(210, side > 0 ? 10 : -7, 0.0), 0.25);
    for (double x = -200; x < 200;) {  // buildings set back from the avenue
      const double length = b.uniform(18, 34);
      const double depth = b.uniform(12, 22);
      const double y0 = b.uniform(16, 24);
      const double h = b.uniform(9, 30);
      const V3 lo(x, side > 0 ? y0 : -y0 - depth, -h);
      const V3 hi(x + length, side > 0 ? y0 + depth : -y0, 0.0);
      b.part(b.rng().uniform() < 0.5 ? "facade_a" : "facade_b").addBox(lo, hi, 1.0 / 14.0);
      x += length + b.uniform(6, 16);
    }
    for (double x = -198; x <= 198; x += 12) tree(b, V3(x + b.uniform(-1, 1), side * 12.5, 0.0), b.uniform(6, 10));
  }
  const size_t triangles = b.write("campus.gltf");
  MovingList moving;
  // Cars on a loop: northbound at y = +3.5, southbound at y = -3.5 (turning at the avenue's ends).
  const std::vector<V3> lanes = {V3(-195, 3.5, 0), V3(195, 3.5, 0), V3(197, 0, 0), V3(195, -3.5, 0),
                                 V3(-195, -3.5, 0), V3(-197, 0, 0)};
  for (int i = 0; i < 9; ++i) {
    moving.add("car" + std::to_string(i), "vehicle", level(i), "loop", b.uniform(7, 13), 90.0 * i + b.uniform(0, 30), lanes);
  }
  for (int i = 0; i < 4; ++i) {
    const double y = (i % 2 ? -1 : 1) * 8.0;
    moving.add("cyclist" + std::to_string(i), "bicycle", level(i), "segment", b.uniform(3.5, 6),
               b.uniform(0, 300), {V3(-190, y, -0.15), V3(190, y, -0.15)});
  }
  for (int i = 0; i < 12; ++i) {
    const double y = (i % 2 ? -1 : 1) * 9.2;
    const double x0 = b.uniform(-180, 120);
    moving.add("walker" + std::to_string(i), "pedestrian", level(i), "segment", b.uniform(1.0, 1.7),
               b.uniform(0, 60), {V3(x0, y, -0.15), V3(x0 + b.uniform(30, 60), y, -0.15)});
  }
  const std::string header = "# Generated by gvins_scene_gen (seed " + std::to_string(seed) + "), " +
                             std::to_string(triangles) +
                             " static triangles. Avenue along x (|y| <= 7 m, lanes y = +-3.5) from x = -200 to 200,\n"
                             "# sidewalks 7 <= |y| <= 10, buildings from |y| = 16 m, trees at |y| = 12.5 m.\n";
  writeSceneFile(b.dir() / "scene.yaml", header, "campus.gltf",
                 "sky_radiance: 0.9\nsun: {direction_ned: [0.3, -0.5, 0.81], ambient: 0.4, diffuse: 0.6}\n", moving);
  return (b.dir() / "scene.yaml").string();
}

std::string corridorTunnel(const std::filesystem::path& root, uint64_t seed) {
  Builder b(root / "corridor_tunnel", "corridor_tunnel", seed);
  b.material("paving", 1.0, [](sim::RandomStream& r) { return scenegen::groundTexture(512, r, 0.55); });
  b.material("facade", 1.0, [](sim::RandomStream& r) { return scenegen::facadeTexture(512, 4, 4, 0.0, r); });
  b.material("concrete", 1.0, [](sim::RandomStream& r) { return scenegen::concreteTexture(512, r); });
  b.material("asphalt", 1.0, [](sim::RandomStream& r) { return scenegen::asphaltTexture(256, r); });
  b.material("crate", 1.0, [](sim::RandomStream& r) { return scenegen::crateTexture(256, r); });
  b.plainMaterial("lamp", 1.0);
  b.part("paving").addHeightField(-60, 150, -70, 70, 21, 14, [](double, double) { return 0.0; }, 8.0);
  b.part("asphalt").addHeightField(150, 410, -70, 70, 26, 14, [](double, double) { return 0.0; }, 8.0);
  // Corridor walls (12 m, identical windows) with a gap for the side corridor on the east at x = 100..106.
  const double wall_uv = 1.0 / 12.0;
  b.part("facade").addBox(V3(0, -4, -12), V3(150, -3, 0), wall_uv);
  b.part("facade").addBox(V3(0, 3, -12), V3(100, 4, 0), wall_uv);
  b.part("facade").addBox(V3(106, 3, -12), V3(150, 4, 0), wall_uv);
  b.part("facade").addBox(V3(99, 4, -12), V3(100, 60, 0), wall_uv);
  b.part("facade").addBox(V3(106, 4, -12), V3(107, 60, 0), wall_uv);
  b.part("facade").addBox(V3(-20, -40, -12), V3(0, -4, 0), wall_uv);  // entrance blocks
  b.part("facade").addBox(V3(-20, 4, -12), V3(0, 40, 0), wall_uv);
  // Tunnel: portal walls, side walls, ceiling with lamps every 10 m.
  for (double x : {148.0, 260.0}) {
    b.part("concrete").addBox(V3(x, -40, -14), V3(x + 2, -4, 0), 1.0 / 8.0);
    b.part("concrete").addBox(V3(x, 4, -14), V3(x + 2, 40, 0), 1.0 / 8.0);
    b.part("concrete").addBox(V3(x, -4, -14), V3(x + 2, 4, -5), 1.0 / 8.0);
  }
  b.part("concrete").addBox(V3(150, -5, -5), V3(260, -4, 0), 1.0 / 8.0);
  b.part("concrete").addBox(V3(150, 4, -5), V3(260, 5, 0), 1.0 / 8.0);
  b.part("concrete").addBox(V3(150, -5, -6), V3(260, 5, -5), 1.0 / 8.0, true);
  for (double x = 155; x < 260; x += 10) {
    b.part("lamp").addQuad(V3(x, -0.4, -4.98), V3(x, 0.4, -4.98), V3(x + 1.5, 0.4, -4.98), V3(x + 1.5, -0.4, -4.98),
                           {1, 1});
  }
  for (int i = 0; i < 40; ++i) {  // obstacles in the open area beyond the tunnel
    const V3 c(b.uniform(275, 400), (b.rng().uniform() < 0.5 ? -1 : 1) * b.uniform(8, 60), 0);
    const V3 s(b.uniform(1, 3), b.uniform(1, 3), b.uniform(0.8, 3));
    b.part("crate").addBox(V3(c.x() - s.x() / 2, c.y() - s.y() / 2, -s.z()), V3(c.x() + s.x() / 2, c.y() + s.y() / 2, 0.0),
                           0.0);
  }
  const size_t triangles = b.write("corridor_tunnel.gltf");
  MovingList moving;
  for (int i = 0; i < 12; ++i) {
    const double y = b.uniform(-2.2, 2.2);
    const double x0 = b.uniform(5, 100);
    moving.add("walker" + std::to_string(i), "pedestrian", level(i), "segment", b.uniform(1.0, 1.7), b.uniform(0, 40),
               {V3(x0, y, 0), V3(x0 + b.uniform(20, 45), y, 0)});
  }
  for (int i = 0; i < 3; ++i) {
    moving.add("side_walker" + std::to_string(i), "pedestrian", level(i), "segment", b.uniform(1.0, 1.6),
               b.uniform(0, 40), {V3(101.5 + 1.5 * i, 6, 0), V3(101.5 + 1.5 * i, 55, 0)});
  }
  const std::string header =
      "# Generated by gvins_scene_gen (seed " + std::to_string(seed) + "), " + std::to_string(triangles) +
      " static triangles. Corridor |y| <= 3 m from x = 0 to 150 (12 m walls, identical windows),\n"
      "# side corridor x = 100..106 to the east, tunnel x = 150..260 (|y| <= 4, 5 m high, dark), open ground to x = 400.\n";
  writeSceneFile(b.dir() / "scene.yaml", header, "corridor_tunnel.gltf",
                 "sky_radiance: 0.95\nsun: {direction_ned: [0.5, 0.2, 0.84], ambient: 0.45, diffuse: 0.55}\n"
                 "light_zones:\n  - {min: [150, -12, -14], max: [260, 12, 8], factor: 0.06, soft_edge: 6.0}\n",
                 moving);
  return (b.dir() / "scene.yaml").string();
}

// The stress case "textureless walls": a 6 m corridor between 12 m walls without any texture (one plain grey), on
// fine-grained asphalt that gives few corners, from x = 0 to 150, then open asphalt to x = 220. A tracker finds
// almost nothing on the walls; what it finds lies low on the ground ahead. No moving objects.
std::string plainCorridor(const std::filesystem::path& root, uint64_t seed) {
  Builder b(root / "plain_corridor", "plain_corridor", seed);
  b.material("asphalt", 1.0, [](sim::RandomStream& r) { return scenegen::asphaltTexture(256, r); });
  b.plainMaterial("wall", 0.6);
  b.part("asphalt").addHeightField(-60, 220, -70, 70, 28, 14, [](double, double) { return 0.0; }, 8.0);
  b.part("wall").addBox(V3(0, -4, -12), V3(150, -3, 0), 0.0);
  b.part("wall").addBox(V3(0, 3, -12), V3(150, 4, 0), 0.0);
  b.part("wall").addBox(V3(-20, -40, -12), V3(0, -4, 0), 0.0);  // entrance blocks
  b.part("wall").addBox(V3(-20, 4, -12), V3(0, 40, 0), 0.0);
  const size_t triangles = b.write("plain_corridor.gltf");
  const std::string header =
      "# Generated by gvins_scene_gen (seed " + std::to_string(seed) + "), " + std::to_string(triangles) +
      " static triangles. Corridor |y| <= 3 m from x = 0 to 150 between untextured 12 m walls,\n"
      "# fine-grained asphalt from x = -60 to 220; no moving objects (stress case: textureless walls).\n";
  writeSceneFile(b.dir() / "scene.yaml", header, "plain_corridor.gltf",
                 "sky_radiance: 0.95\nsun: {direction_ned: [0.5, 0.2, 0.84], ambient: 0.45, diffuse: 0.55}\n",
                 MovingList{});
  return (b.dir() / "scene.yaml").string();
}

}  // namespace

std::vector<std::string> shippedSceneNames() { return {"playground", "campus", "corridor_tunnel", "plain_corridor"}; }

void generateObjects(const std::string& out_dir, uint64_t seed) {
  const std::filesystem::path dir = std::filesystem::path(out_dir) / "objects";
  {  // car: forward +x, 4.4 m x 1.8 m x 1.6 m, origin on the ground at its centre
    Builder b(dir, "car", seed);
    b.material("car_body", 1.0, [](sim::RandomStream& r) { return scenegen::vehicleTexture(256, r); });
    b.plainMaterial("tyre", 0.08);
    b.part("car_body").addBox(V3(-2.2, -0.9, -1.1), V3(2.2, 0.9, -0.3), 0.0, true);
    b.part("car_body").addBox(V3(-1.3, -0.8, -1.6), V3(1.0, 0.8, -1.1), 0.0);
    for (double x : {-1.4, 1.4}) {
      for (double y : {-0.8, 0.8}) {
        MeshPart wheel;
        wheel.addCylinder(V3(0, 0, 0.12), 0.33, 0.24, 10, 1.0);  // axis along z, then turned to y
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
        T.translation() = V3(x, y, -0.33);
        wheel.transform(T);
        b.part("tyre").append(wheel);
      }
    }
    b.write("car.gltf");
  }
  auto person = [](Builder& b, const V3& offset, bool riding) {
    if (!riding) {
      b.part("clothes").addBox(offset + V3(-0.1, -0.2, -0.9), offset + V3(0.1, -0.03, 0.0), 0.0);
      b.part("clothes").addBox(offset + V3(-0.1, 0.03, -0.9), offset + V3(0.1, 0.2, 0.0), 0.0);
    }
    b.part("clothes").addBox(offset + V3(-0.13, -0.24, -1.5), offset + V3(0.13, 0.24, -0.88), 0.0, true);
    b.part("clothes").addBox(offset + V3(-0.07, -0.34, -1.48), offset + V3(0.07, -0.25, -0.95), 0.0);
    b.part("clothes").addBox(offset + V3(-0.07, 0.25, -1.48), offset + V3(0.07, 0.34, -0.95), 0.0);
    b.part("skin").addEllipsoid(offset + V3(0, 0, -1.63), V3(0.1, 0.09, 0.12), 1, 1.0);
  };
  {
    Builder b(dir, "pedestrian", seed);
    b.material("clothes", 1.0, [](sim::RandomStream& r) { return scenegen::clothesTexture(128, r); });
    b.plainMaterial("skin", 0.6);
    person(b, V3::Zero(), false);
    b.write("pedestrian.gltf");
  }
  {
    Builder b(dir, "bicycle", seed);
    b.material("clothes", 1.0, [](sim::RandomStream& r) { return scenegen::clothesTexture(128, r); });
    b.plainMaterial("skin", 0.6);
    b.plainMaterial("frame", 0.15);
    for (double x : {-0.55, 0.55}) {
      MeshPart wheel;
      wheel.addCylinder(V3(0, 0, 0.02), 0.35, 0.04, 14, 1.0);
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
      T.translation() = V3(x, 0, -0.35);
      wheel.transform(T);
      b.part("frame").append(wheel);
    }
    b.part("frame").addBox(V3(-0.55, -0.03, -0.75), V3(0.55, 0.03, -0.68), 0.0);
    b.part("frame").addBox(V3(-0.05, -0.03, -0.75), V3(0.05, 0.03, -0.35), 0.0);
    person(b, V3(-0.15, 0, 0.35), true);  // rider: torso from 1.15 m
    b.write("bicycle.gltf");
  }
}

std::string generateScene(const std::string& out_dir, const std::string& name, uint64_t seed) {
  const std::filesystem::path root(out_dir);
  if (name == "playground") return playground(root, seed);
  if (name == "campus") return campus(root, seed);
  if (name == "corridor_tunnel") return corridorTunnel(root, seed);
  if (name == "plain_corridor") return plainCorridor(root, seed);
  throw InputError("gvins_scene_gen: unknown scene '" + name + "' (playground, campus, corridor_tunnel, plain_corridor)");
}

int runSceneGenerator(const std::vector<std::string>& args) {
  std::string out = "scenes";
  uint64_t seed = 1;
  std::vector<std::string> names;
  try {
    for (size_t i = 0; i < args.size(); ++i) {
      if (args[i] == "--help" || args[i] == "-h") {
        std::cout << "usage: gvins_scene_gen [--out DIR] [--seed N] [NAME...]\n"
                     "Writes the shipped scenes (glTF 2.0 + PNG + scene.yaml) and objects/ into DIR (default scenes).\n"
                     "Names: playground campus corridor_tunnel plain_corridor (default: all).\n";
        return 0;
      }
      if ((args[i] == "--out" || args[i] == "--seed") && i + 1 >= args.size()) {
        throw InputError("gvins_scene_gen: " + args[i] + " needs a value");
      }
      if (args[i] == "--out") {
        out = args[++i];
      } else if (args[i] == "--seed") {
        seed = std::stoull(args[++i]);
      } else {
        names.push_back(args[i]);
      }
    }
    if (names.empty()) names = shippedSceneNames();
    generateObjects(out, seed);
    for (const std::string& name : names) std::cout << generateScene(out, name, seed) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "gvins_scene_gen: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace gvins::tools
