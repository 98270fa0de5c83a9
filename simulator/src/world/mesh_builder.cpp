#include "gvins/simulator/world/mesh_builder.h"

#include <cmath>
#include <cstdio>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>

#include "gvins/common/error.h"

namespace gvins::sim::world {

void MeshPart::addQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                       const Eigen::Vector3d& d, const Eigen::Vector2d& uv_size) {
  const Eigen::Vector3f n = (b - a).cross(d - a).normalized().cast<float>();
  const auto base = static_cast<uint32_t>(positions.size());
  const Eigen::Vector3d corners[4] = {a, b, c, d};
  const Eigen::Vector2f uvs4[4] = {{0.0f, 0.0f},
                                   {static_cast<float>(uv_size.x()), 0.0f},
                                   {static_cast<float>(uv_size.x()), static_cast<float>(uv_size.y())},
                                   {0.0f, static_cast<float>(uv_size.y())}};
  for (int i = 0; i < 4; ++i) {
    positions.push_back(corners[i].cast<float>());
    normals.push_back(n);
    uvs.push_back(uvs4[i]);
  }
  indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

void MeshPart::addBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double uv_per_m, bool bottom) {
  const Eigen::Vector3d s = hi - lo;
  auto uv = [&](double w, double h) {
    return uv_per_m > 0.0 ? Eigen::Vector2d(w * uv_per_m, h * uv_per_m) : Eigen::Vector2d(1.0, 1.0);
  };
  // NED: z down, so lo.z() is the top. Side faces run top (v = 0) to bottom (v = height) so textures stand upright.
  const double x0 = lo.x(), y0 = lo.y(), z0 = lo.z(), x1 = hi.x(), y1 = hi.y(), z1 = hi.z();
  addQuad({x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}, uv(s.y(), s.z()));  // north face
  addQuad({x0, y1, z0}, {x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, uv(s.y(), s.z()));  // south
  addQuad({x1, y1, z0}, {x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, uv(s.x(), s.z()));  // east
  addQuad({x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, uv(s.x(), s.z()));  // west
  addQuad({x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}, uv(s.y(), s.x()));  // top
  if (bottom) addQuad({x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, uv(s.x(), s.y()));
}

void MeshPart::addCylinder(const Eigen::Vector3d& base_centre, double r, double height, int sides, double uv_per_m) {
  const auto base = static_cast<uint32_t>(positions.size());
  const double circumference = 2.0 * M_PI * r;
  for (int i = 0; i <= sides; ++i) {
    const double a = 2.0 * M_PI * i / sides;
    const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
    for (int k = 0; k < 2; ++k) {
      const double z = base_centre.z() - (k == 0 ? height : 0.0);
      positions.push_back((base_centre + r * radial + Eigen::Vector3d(0, 0, z - base_centre.z())).cast<float>());
      normals.push_back(radial.cast<float>());
      uvs.emplace_back(static_cast<float>(circumference * uv_per_m * i / sides),
                       static_cast<float>(k == 0 ? 0.0 : height * uv_per_m));
    }
  }
  for (int i = 0; i < sides; ++i) {
    const uint32_t a = base + 2 * i;
    indices.insert(indices.end(), {a, a + 2, a + 3, a, a + 3, a + 1});
  }
}

void MeshPart::addEllipsoid(const Eigen::Vector3d& c, const Eigen::Vector3d& radii, int subdivisions, double uv_scale) {
  // Icosahedron, subdivided; vertices shared within the sphere (indexed).
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Eigen::Vector3d& p : v) p.normalize();
  std::vector<std::array<uint32_t, 3>> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                                {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                                {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                                {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
    auto mid = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      const auto index = static_cast<uint32_t>(v.size() - 1);
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<std::array<uint32_t, 3>> next;
    for (const auto& f : faces) {
      const uint32_t a = mid(f[0], f[1]), b = mid(f[1], f[2]), d = mid(f[2], f[0]);
      next.push_back({f[0], a, d});
      next.push_back({f[1], b, a});
      next.push_back({f[2], d, b});
      next.push_back({a, b, d});
    }
    faces.swap(next);
  }
  const auto base = static_cast<uint32_t>(positions.size());
  for (const Eigen::Vector3d& p : v) {
    positions.push_back((c + p.cwiseProduct(radii)).cast<float>());
    normals.push_back(p.cwiseQuotient(radii).normalized().cast<float>());
    // Planar-ish mapping: enough for foliage-like noise textures.
    uvs.emplace_back(static_cast<float>((p.x() + p.z()) * uv_scale), static_cast<float>((p.y() - p.z()) * uv_scale));
  }
  for (const auto& f : faces) indices.insert(indices.end(), {base + f[0], base + f[1], base + f[2]});
}

void MeshPart::addHeightField(double x0, double x1, double y0, double y1, int nx, int ny,
                              const std::function<double(double, double)>& height, double tile_m) {
  const auto base = static_cast<uint32_t>(positions.size());
  const double dx = (x1 - x0) / nx;
  const double dy = (y1 - y0) / ny;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double x = x0 + i * dx;
      const double y = y0 + j * dy;
      positions.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(height(x, y)));
      // Normal of z = h(x, y) in NED: (dh/dx, dh/dy, -1) up to sign (the shader is two-sided).
      const double e = 0.25;
      const double hx = (height(x + e, y) - height(x - e, y)) / (2 * e);
      const double hy = (height(x, y + e) - height(x, y - e)) / (2 * e);
      normals.push_back(Eigen::Vector3d(hx, hy, -1.0).normalized().cast<float>());
      uvs.emplace_back(static_cast<float>(y / tile_m), static_cast<float>(-x / tile_m));
    }
  }
  const auto row = static_cast<uint32_t>(nx + 1);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const uint32_t a = base + static_cast<uint32_t>(j) * row + static_cast<uint32_t>(i);
      indices.insert(indices.end(), {a, a + 1, a + row + 1, a, a + row + 1, a + row});
    }
  }
}

void MeshPart::transform(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  for (Eigen::Vector3f& p : positions) p = R * p + t;
  for (Eigen::Vector3f& n : normals) n = R * n;
}

void MeshPart::append(const MeshPart& other) {
  const auto base = static_cast<uint32_t>(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  uvs.insert(uvs.end(), other.uvs.begin(), other.uvs.end());
  for (uint32_t i : other.indices) indices.push_back(base + i);
}

namespace {

// Deterministic number formatting for the JSON (fixed precision, no locale).
std::string num(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.6g", v);
  return buffer;
}

}  // namespace

void writeGltf(const std::string& file, const std::vector<MeshPart>& parts, const std::vector<MaterialDef>& materials,
               const std::string& generator) {
  std::map<std::string, size_t> material_index;
  for (size_t i = 0; i < materials.size(); ++i) material_index[materials[i].name] = i;
  std::string bin;
  auto push = [&bin](const void* data, size_t bytes) {
    bin.append(static_cast<const char*>(data), bytes);
    while (bin.size() % 4 != 0) bin.push_back('\0');
  };
  std::string views, accessors, meshes, nodes;
  size_t view_count = 0;
  auto addView = [&](const void* data, size_t bytes, int target) {
    const size_t offset = bin.size();
    push(data, bytes);
    views += std::string(view_count ? "," : "") + "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
             ",\"byteLength\":" + std::to_string(bytes) + ",\"target\":" + std::to_string(target) + "}";
    return view_count++;
  };
  size_t accessor_count = 0;
  auto addAccessor = [&](size_t view, int component, size_t count, const char* type, const std::string& extra) {
    accessors += std::string(accessor_count ? "," : "") + "{\"bufferView\":" + std::to_string(view) +
                 ",\"componentType\":" + std::to_string(component) + ",\"count\":" + std::to_string(count) +
                 ",\"type\":\"" + type + "\"" + extra + "}";
    return accessor_count++;
  };
  for (size_t m = 0; m < parts.size(); ++m) {
    const MeshPart& part = parts[m];
    GVINS_ASSERT(material_index.count(part.material) != 0, "unknown material " + part.material);
    // NED -> glTF y-up (x east, y up, z south).
    std::vector<float> positions, normals, uvs;
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
    for (size_t i = 0; i < part.positions.size(); ++i) {
      const Eigen::Vector3f& p = part.positions[i];
      const Eigen::Vector3f g(p.y(), -p.z(), -p.x());
      lo = lo.cwiseMin(g);
      hi = hi.cwiseMax(g);
      positions.insert(positions.end(), {g.x(), g.y(), g.z()});
      const Eigen::Vector3f& n = part.normals[i];
      normals.insert(normals.end(), {n.y(), -n.z(), -n.x()});
      uvs.insert(uvs.end(), {part.uvs[i].x(), part.uvs[i].y()});
    }
    const size_t pv = addView(positions.data(), positions.size() * 4, 34962);
    const size_t pa = addAccessor(pv, 5126, part.positions.size(), "VEC3",
                                  ",\"min\":[" + num(lo.x()) + "," + num(lo.y()) + "," + num(lo.z()) + "],\"max\":[" +
                                      num(hi.x()) + "," + num(hi.y()) + "," + num(hi.z()) + "]");
    const size_t na = addAccessor(addView(normals.data(), normals.size() * 4, 34962), 5126, part.normals.size(), "VEC3", "");
    const size_t ta = addAccessor(addView(uvs.data(), uvs.size() * 4, 34962), 5126, part.uvs.size(), "VEC2", "");
    const size_t ia = addAccessor(addView(part.indices.data(), part.indices.size() * 4, 34963), 5125,
                                  part.indices.size(), "SCALAR", "");
    meshes += std::string(m ? "," : "") + "{\"name\":\"" + part.material + "\",\"primitives\":[{\"attributes\":{" +
              "\"POSITION\":" + std::to_string(pa) + ",\"NORMAL\":" + std::to_string(na) +
              ",\"TEXCOORD_0\":" + std::to_string(ta) + "},\"indices\":" + std::to_string(ia) +
              ",\"material\":" + std::to_string(material_index[part.material]) + "}]}";
    nodes += std::string(m ? "," : "") + "{\"mesh\":" + std::to_string(m) + "}";
  }
  std::string json_materials, textures, images;
  size_t texture_count = 0;
  for (size_t i = 0; i < materials.size(); ++i) {
    const MaterialDef& d = materials[i];
    std::string pbr = "\"baseColorFactor\":[" + num(d.gray) + "," + num(d.gray) + "," + num(d.gray) +
                      ",1],\"metallicFactor\":0,\"roughnessFactor\":1";
    if (!d.texture.empty()) {
      pbr += ",\"baseColorTexture\":{\"index\":" + std::to_string(texture_count) + "}";
      textures += std::string(texture_count ? "," : "") + "{\"source\":" + std::to_string(texture_count) + ",\"sampler\":0}";
      images += std::string(texture_count ? "," : "") + "{\"uri\":\"" + d.texture + "\"}";
      ++texture_count;
    }
    json_materials += std::string(i ? "," : "") + "{\"name\":\"" + d.name + "\",\"pbrMetallicRoughness\":{" + pbr + "}}";
  }
  std::string nodes_list;
  for (size_t m = 0; m < parts.size(); ++m) nodes_list += std::string(m ? "," : "") + std::to_string(m);
  const std::filesystem::path path(file);
  const std::string bin_name = path.stem().string() + ".bin";
  std::string json = "{\"asset\":{\"version\":\"2.0\",\"generator\":\"" + generator + "\"},\"scene\":0,";
  json += "\"scenes\":[{\"nodes\":[" + nodes_list + "]}],\"nodes\":[" + nodes + "],\"meshes\":[" + meshes + "],";
  json += "\"materials\":[" + json_materials + "],";
  if (texture_count > 0) {
    // Trilinear, repeat (GL enum values, as glTF specifies them).
    json += "\"samplers\":[{\"magFilter\":9729,\"minFilter\":9987,\"wrapS\":10497,\"wrapT\":10497}],";
    json += "\"textures\":[" + textures + "],\"images\":[" + images + "],";
  }
  json += "\"buffers\":[{\"uri\":\"" + bin_name + "\",\"byteLength\":" + std::to_string(bin.size()) + "}],";
  json += "\"bufferViews\":[" + views + "],\"accessors\":[" + accessors + "]}\n";
  std::ofstream out_json(file, std::ios::binary);
  out_json << json;
  std::ofstream out_bin(path.parent_path() / bin_name, std::ios::binary);
  out_bin.write(bin.data(), static_cast<std::streamsize>(bin.size()));
  if (!out_json || !out_bin) throw InputError(file, 0, "", "cannot write glTF files");
}

}  // namespace gvins::sim::world
