// Scene files (YAML) and moving-object paths.

#include "gvins/simulator/render/scene.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "gvins/common/error.h"
#include "gvins/common/io/yaml_strict.h"
#include "gvins/common/rotation.h"

namespace gvins::sim::render {

size_t Scene::triangleCount() const {
  size_t n = 0;
  for (const StaticInstance& s : statics) n += s.model->triangleCount();
  for (const MovingObject& m : moving) n += m.model->triangleCount();
  return n;
}

DynamicLevel parseDynamicLevel(const std::string& name, const std::string& where) {
  if (name == "none") return DynamicLevel::kNone;
  if (name == "low") return DynamicLevel::kLow;
  if (name == "mid") return DynamicLevel::kMid;
  if (name == "high") return DynamicLevel::kHigh;
  throw InputError(where, 0, "dynamic_level", "unknown dynamic level '" + name + "' (none, low, mid, high)");
}

double segmentZoneWeight(const SegmentZone& z, const Eigen::Vector3d& p) {
  const Eigen::Vector2d d = p.head<2>() - z.a;
  const double length = (z.b - z.a).norm();
  const Eigen::Vector2d u = (z.b - z.a) / length;
  const double along = d.dot(u);
  const double across = u.x() * d.y() - u.y() * d.x();
  const double inside = std::min({along, length - along, z.half_width - std::abs(across), p.z() - z.z_min, z.z_max - p.z()});
  return std::clamp(inside / z.soft_edge, 0.0, 1.0);
}

double segmentZonesFactor(const std::vector<SegmentZone>& zones, const Eigen::Vector3d& p) {
  double f = 1.0;
  for (const SegmentZone& z : zones) {
    const double w = segmentZoneWeight(z, p);
    f = std::min(f, 1.0 + (z.factor - 1.0) * w);
  }
  return f;
}

double ObjectPath::length() const {
  double length = 0.0;
  const size_t n = waypoints_w.size();
  for (size_t i = 0; i + 1 < n; ++i) length += (waypoints_w[i + 1] - waypoints_w[i]).norm();
  if (mode == PathMode::kLoop && n > 1) length += (waypoints_w.front() - waypoints_w.back()).norm();
  return length;
}

Eigen::Isometry3d ObjectPath::poseAt(double t) const {
  GVINS_ASSERT(waypoints_w.size() >= 2, "a path needs two waypoints");
  const double length_once = length();
  double s = start_offset + speed * t;
  bool backwards = false;
  if (mode == PathMode::kLoop) {
    s = std::fmod(s, length_once);
    if (s < 0.0) s += length_once;
  } else {
    double cycle = std::fmod(s, 2.0 * length_once);
    if (cycle < 0.0) cycle += 2.0 * length_once;
    backwards = cycle > length_once;
    s = backwards ? 2.0 * length_once - cycle : cycle;
  }
  const size_t n = waypoints_w.size();
  const size_t segments = mode == PathMode::kLoop ? n : n - 1;
  for (size_t i = 0; i < segments; ++i) {
    const Eigen::Vector3d& a = waypoints_w[i];
    const Eigen::Vector3d& b = waypoints_w[(i + 1) % n];
    const double l = (b - a).norm();
    if (s <= l || i + 1 == segments) {
      const Eigen::Vector3d dir = backwards ? Eigen::Vector3d((a - b) / l) : Eigen::Vector3d((b - a) / l);
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = a + std::min(s, l) / l * (b - a);
      // Heading about the down axis, then pitch from the slope (rotationFromEuler: roll, pitch, yaw).
      const double yaw = std::atan2(dir.y(), dir.x());
      const double pitch = std::atan2(-dir.z(), std::hypot(dir.x(), dir.y()));
      T.linear() = rotationFromEuler(Eigen::Vector3d(0.0, pitch, yaw));
      return T;
    }
    s -= l;
  }
  GVINS_ASSERT(false, "unreachable");
  return Eigen::Isometry3d::Identity();
}

namespace {

// Strict YAML access: every key is checked against the allowed set and errors name file, line and key path.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key_path, const std::string& message) const {
    throw InputError(file_, node.IsDefined() ? node.Mark().line + 1 : 0, key_path, message);
  }
  void checkKeys(const YAML::Node& map, const std::string& path, const std::set<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, path, "expected a mapping");
    yaml_strict::checkKeys(map, file_, path, allowed);
  }
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  template <typename T>
  T get(const YAML::Node& map, const std::string& path, const std::string& key, const T& fallback,
        bool required = false) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined()) {
      if (required) fail(map, join(path, key), "missing required key");
      return fallback;
    }
    T value{};
    if (!yaml_strict::decode(node, &value)) fail(node, join(path, key), "wrong type");
    return value;
  }
  double number(const YAML::Node& map, const std::string& path, const std::string& key, double fallback,
                bool required = false) const {
    const double v = get<double>(map, path, key, fallback, required);
    if (!std::isfinite(v)) fail(map[key], join(path, key), "must be finite");
    return v;
  }
  Eigen::Vector3d vec3(const YAML::Node& map, const std::string& path, const std::string& key,
                       const Eigen::Vector3d& fallback, bool required = false) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined()) {
      if (required) fail(map, join(path, key), "missing required key");
      return fallback;
    }
    return vec3(node, join(path, key));
  }
  Eigen::Vector2d vec2(const YAML::Node& map, const std::string& path, const std::string& key,
                       const Eigen::Vector2d& fallback, bool required = false) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined()) {
      if (required) fail(map, join(path, key), "missing required key");
      return fallback;
    }
    if (!node.IsSequence() || node.size() != 2) fail(node, join(path, key), "expected a list of 2 numbers");
    Eigen::Vector2d v;
    for (int i = 0; i < 2; ++i) {
      if (!yaml_strict::decode(node[i], &v(i))) fail(node, join(path, key), "expected numbers");
      if (!std::isfinite(v(i))) fail(node, join(path, key), "must be finite");
    }
    return v;
  }
  Eigen::Vector3d vec3(const YAML::Node& node, const std::string& key_path) const {
    if (!node.IsSequence() || node.size() != 3) fail(node, key_path, "expected a list of 3 numbers");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      if (!yaml_strict::decode(node[i], &v(i))) fail(node, key_path, "expected numbers");
      if (!std::isfinite(v(i))) fail(node, key_path, "must be finite");
    }
    return v;
  }
  MeshFrame meshFrame(const YAML::Node& map, const std::string& path, MeshFrame fallback) const {
    const std::string s = get<std::string>(map, path, "mesh_frame", "");
    if (s.empty()) return fallback;
    if (s == "y_up") return MeshFrame::kYUp;
    if (s == "z_up") return MeshFrame::kZUp;
    if (s == "ned") return MeshFrame::kNed;
    fail(map["mesh_frame"], join(path, "mesh_frame"), "expected y_up, z_up or ned, got '" + s + "'");
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

Eigen::Affine3d readTransform(const Reader& r, const YAML::Node& node, const std::string& path) {
  r.checkKeys(node, path, {"translation", "rpy_deg", "scale"});
  const Eigen::Vector3d t = r.vec3(node, path, "translation", Eigen::Vector3d::Zero());
  const Eigen::Vector3d rpy = r.vec3(node, path, "rpy_deg", Eigen::Vector3d::Zero()) * kDegToRad;
  const double scale = r.number(node, path, "scale", 1.0);
  if (scale <= 0.0) r.fail(node["scale"], Reader::join(path, "scale"), "must be > 0");
  Eigen::Affine3d T = Eigen::Affine3d::Identity();
  T.translation() = t;
  T.linear() = rotationFromEuler(rpy) * scale;
  return T;
}

}  // namespace

Scene loadScene(const std::string& scene_file) {
  if (!std::filesystem::exists(scene_file)) throw InputError(scene_file, 0, "", "scene file not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(scene_file);
  } catch (const YAML::Exception& e) {
    throw InputError(scene_file, e.mark.line + 1, "", std::string("YAML syntax: ") + e.msg);
  }
  const Reader r(scene_file);
  r.checkKeys(root, "", {"name", "mesh_frame", "sky_radiance", "sun", "static", "moving", "light_zones"});
  const std::filesystem::path dir = std::filesystem::path(scene_file).parent_path();
  auto resolve = [&](const std::string& file) {
    const std::filesystem::path p(file);
    return (p.is_relative() ? dir / p : p).string();
  };

  Scene scene;
  scene.source = scene_file;
  scene.name = r.get<std::string>(root, "", "name", "", true);
  const MeshFrame default_frame = r.meshFrame(root, "", MeshFrame::kYUp);
  scene.sky_radiance = r.number(root, "", "sky_radiance", scene.sky_radiance);
  if (const YAML::Node sun = root["sun"]; sun.IsDefined()) {
    r.checkKeys(sun, "sun", {"direction_ned", "ambient", "diffuse"});
    const Eigen::Vector3d d = r.vec3(sun, "sun", "direction_ned", scene.sun_direction_w);
    if (d.norm() < 1e-9) r.fail(sun, "sun.direction_ned", "must not be zero");
    scene.sun_direction_w = d.normalized();
    scene.ambient = r.number(sun, "sun", "ambient", scene.ambient);
    scene.diffuse = r.number(sun, "sun", "diffuse", scene.diffuse);
  }

  // Each mesh file is loaded once and shared by its instances.
  std::map<std::pair<std::string, int>, std::shared_ptr<const Model>> models;
  auto model = [&](const std::string& file, MeshFrame frame) {
    const auto key = std::make_pair(resolve(file), static_cast<int>(frame));
    auto it = models.find(key);
    if (it == models.end()) it = models.emplace(key, std::make_shared<Model>(loadModel(key.first, frame))).first;
    return it->second;
  };

  const YAML::Node statics = root["static"];
  if (statics.IsDefined()) {
    if (!statics.IsSequence()) r.fail(statics, "static", "expected a list");
    for (size_t i = 0; i < statics.size(); ++i) {
      const std::string path = "static[" + std::to_string(i) + "]";
      const YAML::Node entry = statics[i];
      r.checkKeys(entry, path, {"mesh", "mesh_frame", "instances"});
      const auto m = model(r.get<std::string>(entry, path, "mesh", "", true), r.meshFrame(entry, path, default_frame));
      const YAML::Node instances = entry["instances"];
      if (!instances.IsDefined()) {
        scene.statics.push_back({m, Eigen::Affine3d::Identity()});
        continue;
      }
      if (!instances.IsSequence() || instances.size() == 0) r.fail(instances, path + ".instances", "expected a list");
      for (size_t k = 0; k < instances.size(); ++k) {
        scene.statics.push_back(
            {m, readTransform(r, instances[k], path + ".instances[" + std::to_string(k) + "]")});
      }
    }
  }

  const YAML::Node moving = root["moving"];
  if (moving.IsDefined()) {
    if (!moving.IsSequence()) r.fail(moving, "moving", "expected a list");
    for (size_t i = 0; i < moving.size(); ++i) {
      const std::string path = "moving[" + std::to_string(i) + "]";
      const YAML::Node entry = moving[i];
      r.checkKeys(entry, path, {"name", "kind", "mesh", "mesh_frame", "path", "level"});
      MovingObject object;
      object.name = r.get<std::string>(entry, path, "name", "object" + std::to_string(i));
      object.kind = r.get<std::string>(entry, path, "kind", "", true);
      if (object.kind != "vehicle" && object.kind != "pedestrian" && object.kind != "bicycle") {
        r.fail(entry["kind"], path + ".kind", "expected vehicle, pedestrian or bicycle");
      }
      object.model = model(r.get<std::string>(entry, path, "mesh", "", true), r.meshFrame(entry, path, default_frame));
      object.level = parseDynamicLevel(r.get<std::string>(entry, path, "level", "low"), r.file() + ": " + path);
      if (object.level == DynamicLevel::kNone) r.fail(entry["level"], path + ".level", "must be low, mid or high");
      const YAML::Node p = entry["path"];
      if (!p.IsDefined()) r.fail(entry, path + ".path", "missing required key");
      const std::string pp = path + ".path";
      r.checkKeys(p, pp, {"mode", "speed", "start_offset", "waypoints"});
      const std::string mode = r.get<std::string>(p, pp, "mode", "loop");
      if (mode == "loop") {
        object.path.mode = PathMode::kLoop;
      } else if (mode == "segment") {
        object.path.mode = PathMode::kSegment;
      } else {
        r.fail(p["mode"], pp + ".mode", "expected loop or segment");
      }
      object.path.speed = r.number(p, pp, "speed", 1.0, true);
      if (object.path.speed < 0.0) r.fail(p["speed"], pp + ".speed", "must be >= 0");
      object.path.start_offset = r.number(p, pp, "start_offset", 0.0);
      const YAML::Node w = p["waypoints"];
      if (!w.IsSequence() || w.size() < 2) r.fail(w.IsDefined() ? w : p, pp + ".waypoints", "need >= 2 points");
      for (size_t k = 0; k < w.size(); ++k) {
        const Eigen::Vector3d q = r.vec3(w[k], pp + ".waypoints[" + std::to_string(k) + "]");
        if (!object.path.waypoints_w.empty() && (q - object.path.waypoints_w.back()).norm() < 1e-6) {
          r.fail(w[k], pp + ".waypoints", "consecutive waypoints must differ");
        }
        object.path.waypoints_w.push_back(q);
      }
      object.instance_id = static_cast<uint16_t>(i + 1);
      scene.moving.push_back(std::move(object));
    }
  }

  const YAML::Node zones = root["light_zones"];
  if (zones.IsDefined()) {
    if (!zones.IsSequence()) r.fail(zones, "light_zones", "expected a list");
    for (size_t i = 0; i < zones.size(); ++i) {
      const std::string path = "light_zones[" + std::to_string(i) + "]";
      if (zones[i].IsMap() && zones[i]["from"].IsDefined()) {
        r.checkKeys(zones[i], path, {"from", "to", "half_width", "z", "factor", "soft_edge"});
        SegmentZone z;
        z.a = r.vec2(zones[i], path, "from", z.a, true);
        z.b = r.vec2(zones[i], path, "to", z.b, true);
        const Eigen::Vector2d zr = r.vec2(zones[i], path, "z", Eigen::Vector2d(z.z_min, z.z_max), true);
        z.z_min = zr.x();
        z.z_max = zr.y();
        z.half_width = r.number(zones[i], path, "half_width", z.half_width, true);
        z.factor = r.number(zones[i], path, "factor", z.factor, true);
        z.soft_edge = r.number(zones[i], path, "soft_edge", z.soft_edge);
        if ((z.b - z.a).norm() <= 0.0) r.fail(zones[i], path, "from and to must differ");
        if (z.half_width <= 0.0 || z.z_max <= z.z_min) r.fail(zones[i], path, "half_width must be > 0, z: [min, max] with max > min");
        if (z.factor < 0.0 || z.soft_edge <= 0.0) r.fail(zones[i], path, "factor must be >= 0, soft_edge > 0");
        if (scene.segment_zones.size() == kMaxSegmentZones) r.fail(zones[i], path, "at most 32 segment zones");
        scene.segment_zones.push_back(z);
        continue;
      }
      r.checkKeys(zones[i], path, {"min", "max", "factor", "soft_edge"});
      LightZone z;
      z.min_w = r.vec3(zones[i], path, "min", z.min_w, true);
      z.max_w = r.vec3(zones[i], path, "max", z.max_w, true);
      if ((z.max_w - z.min_w).minCoeff() <= 0.0) r.fail(zones[i], path, "max must exceed min on every axis");
      z.factor = r.number(zones[i], path, "factor", z.factor, true);
      z.soft_edge = r.number(zones[i], path, "soft_edge", z.soft_edge);
      if (z.factor < 0.0 || z.soft_edge <= 0.0) r.fail(zones[i], path, "factor must be >= 0, soft_edge > 0");
      if (scene.light_zones.size() == 8) r.fail(zones[i], path, "at most 8 box light zones");
      scene.light_zones.push_back(z);
    }
  }
  if (scene.statics.empty() && scene.moving.empty()) r.fail(root, "static", "the scene has no meshes");
  return scene;
}

}  // namespace gvins::sim::render
