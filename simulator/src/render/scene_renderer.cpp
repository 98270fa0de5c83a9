#include "gvins/simulator/render/scene_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <tuple>

#include "cell_visibility.h"
#include "gl_functions.h"
#include "lsan_exemption.h"
#include "occlusion_buffer.h"
#include "gvins/common/error.h"

namespace gvins::sim::render {

namespace {

// One source, specialised with #defines: GROUND_TRUTH (depth + instance outputs), CLOUDS, ZONES (the scene's light
// zones). The plain variant is what matters for speed on llvmpipe: per-vertex Lambert (exact for flat faces), one
// texture fetch and one multiply per fragment, one 16-bit output.
constexpr const char* kVertexShader = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in float a_shade;
uniform mat4 u_world_from_model;
uniform mat4 u_clip_from_world;
uniform vec3 u_sun;  // direction the light travels, world
uniform float u_ambient;
uniform float u_diffuse;
uniform float u_scale;  // global illumination / radiance range
out vec2 v_uv;
out float v_light;
#if defined(GROUND_TRUTH)
uniform vec4 u_cam_z_row;  // third row of T_c_w: camera-frame z of a world point
out float v_depth;
#endif
#if defined(CLOUDS) || defined(ZONES) || defined(SEGMENT_ZONES)
out vec3 v_world;
#endif
void main() {
  vec4 world = u_world_from_model * vec4(a_position, 1.0);
  vec3 n = normalize(mat3(u_world_from_model) * a_normal);
  // Two-sided Lambert: meshes from the wild have inconsistent winding.
  v_light = a_shade * (u_ambient + u_diffuse * abs(dot(n, u_sun))) * u_scale;
  v_uv = a_uv;
#if defined(GROUND_TRUTH)
  v_depth = dot(u_cam_z_row, world);
#endif
#if defined(CLOUDS) || defined(ZONES) || defined(SEGMENT_ZONES)
  v_world = world.xyz;
#endif
  gl_Position = u_clip_from_world * world;
}
)";

constexpr const char* kFragmentShader = R"(
in vec2 v_uv;
in float v_light;
uniform sampler2D u_texture;
layout(location = 0) out float o_radiance;
#if defined(GROUND_TRUTH)
in float v_depth;
uniform uint u_instance;
layout(location = 1) out float o_depth;
layout(location = 2) out uint o_instance;
#endif
#if defined(CLOUDS) || defined(ZONES) || defined(SEGMENT_ZONES)
in vec3 v_world;
#endif
#if defined(CLOUDS)
uniform sampler2D u_clouds;
uniform float u_cloud_shadow;
uniform float u_cloud_inv_scale;
uniform vec2 u_cloud_offset;
#endif
#if defined(ZONES)
uniform vec4 u_zone_min[ZONES];  // xyz min, w factor
uniform vec4 u_zone_max[ZONES];  // xyz max, w soft edge (m)
#endif
#if defined(SEGMENT_ZONES)
uniform vec4 u_seg_a[SEGMENT_ZONES];  // xy start, z min, w factor
uniform vec4 u_seg_b[SEGMENT_ZONES];  // xy end, z max, w soft edge (m)
uniform vec4 u_seg_u[SEGMENT_ZONES];  // xy unit direction, z length, w half width (m)
#endif
void main() {
  float light = v_light;
#if defined(ZONES)
  for (int i = 0; i < ZONES; ++i) {
    vec3 inside = min(v_world - u_zone_min[i].xyz, u_zone_max[i].xyz - v_world) / u_zone_max[i].w;
    float w = clamp(min(inside.x, min(inside.y, inside.z)), 0.0, 1.0);
    light *= mix(1.0, u_zone_min[i].w, w);
  }
#endif
#if defined(SEGMENT_ZONES)
  // Segment zones (scene.h segmentZoneWeight, segmentZonesFactor): the darkest applies, so joints do not compound.
  float seg = 1.0;
  for (int i = 0; i < SEGMENT_ZONES; ++i) {
    vec2 d = v_world.xy - u_seg_a[i].xy;
    float along = dot(d, u_seg_u[i].xy);
    float across = u_seg_u[i].x * d.y - u_seg_u[i].y * d.x;
    float inside = min(min(along, u_seg_u[i].z - along), u_seg_u[i].w - abs(across));
    inside = min(inside, min(v_world.z - u_seg_a[i].z, u_seg_b[i].z - v_world.z));
    float w = clamp(inside / u_seg_b[i].w, 0.0, 1.0);
    seg = min(seg, mix(1.0, u_seg_a[i].w, w));
  }
  light *= seg;
#endif
#if defined(CLOUDS)
  float c = texture(u_clouds, (v_world.xy + u_cloud_offset) * u_cloud_inv_scale).r;
  light *= 1.0 - u_cloud_shadow * smoothstep(0.45, 0.6, c);
#endif
  o_radiance = texture(u_texture, v_uv).r * light;
#if defined(GROUND_TRUTH)
  o_depth = v_depth;
  o_instance = u_instance;
#endif
}
)";

struct Vertex {
  float position[3];
  float normal[3];
  float uv[2];
  float shade;
};

struct GpuMesh {
  GLuint vao = 0;
  GLuint vbo = 0;
  GLuint ibo = 0;
  GLsizei index_count = 0;
  GLuint texture = 0;
  float height = 0.0f;  // vertical extent (m) of the batch, for the draw order
  Eigen::Vector3f min_w = Eigen::Vector3f::Zero();  // world bounding box, for culling and the draw order
  Eigen::Vector3f max_w = Eigen::Vector3f::Zero();
  std::vector<std::array<Eigen::Vector3f, 3>> occluders;  // its large triangles (occlusion_buffer.h), world frame
};

// Edge of the square ground cells the static world is cut into (m): small enough that a view culls most cells and
// draws the rest near to far (llvmpipe's early depth test then skips hidden fragments), large enough to keep the
// draw calls few (about a hundred on the shipped scenes). 10, 25 and 50 m measured: 25 m best on the campus
// (doc/camera_pipeline.md).
constexpr double kStaticCellSize = 25.0;
// A batch whose vertical extent is below this (m) is a ground layer (road, grass, a sidewalk slab).
constexpr float kFlatHeight = 0.5f;

}  // namespace

struct SceneRenderer::Impl {
  std::unique_ptr<GlContext> context;
  const GlFunctions* gl = nullptr;
  GLuint programs[4] = {0, 0, 0, 0};  // index: 1 = clouds, 2 = ground truth
  GLuint program = 0;                 // the one in use
  GLuint white_texture = 0;           // bound for untextured materials
  int zone_count = 0;
  int segment_zone_count = 0;
  GLuint fbo = 0;
  GLuint color_rb = 0, depth_attachment_rb = 0, instance_rb = 0, zbuffer_rb = 0;
  int fb_width = 0, fb_height = 0;
  GLuint cloud_texture = 0;
  std::map<const TextureImage*, GLuint> textures;
  std::vector<GpuMesh> static_meshes;
  struct DrawKey {
    int group;        // 0: batches with height, 1: flat ground layers
    double layer;     // flat batches: top surface z (NED: smaller is higher, drawn first)
    double distance;  // m, camera centre to the batch's bounding box
    size_t index;     // into static_meshes
  };
  std::vector<DrawKey> order;  // per draw
  std::vector<size_t> candidates;  // per draw: cells in the frustum holding a pixel centre
  std::map<const Model*, std::vector<GpuMesh>> object_meshes;
  std::map<std::pair<GLuint, std::string>, GLint> uniforms;
  TextureFilter filter = TextureFilter::kTrilinear;
  bool pixel_centre_culling = true;
  bool occlusion_culling = true;
  double world_radius = 0.0;  // m, largest distance of a static vertex from the world origin (cell_visibility.h)
  SceneRenderer::DrawStats stats;  // of the last drawStatic

  GLint uniform(const char* name) {
    const auto key = std::make_pair(program, std::string(name));
    auto it = uniforms.find(key);
    if (it == uniforms.end()) it = uniforms.emplace(key, gl->GetUniformLocation(program, name)).first;
    return it->second;
  }

  GLuint compile(GLenum type, const char* source) {
    const GLuint shader = gl->CreateShader(type);
    gl->ShaderSource(shader, 1, &source, nullptr);
    gl->CompileShader(shader);
    GLint ok = 0;
    gl->GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      std::array<char, 4096> log{};
      gl->GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
      throw InputError(std::string(glBackendName(context->backend())) + ": shader compilation failed: " + log.data());
    }
    return shader;
  }

  GLuint buildProgram(int variant) {
    std::string defines = "#version 330 core\n";
    if (variant & 1) defines += "#define CLOUDS\n";
    if (variant & 2) defines += "#define GROUND_TRUTH\n";
    if (zone_count > 0) defines += "#define ZONES " + std::to_string(zone_count) + "\n";
    if (segment_zone_count > 0) defines += "#define SEGMENT_ZONES " + std::to_string(segment_zone_count) + "\n";
    const std::string vs_source = defines + kVertexShader;
    const std::string fs_source = defines + kFragmentShader;
    const GLuint vs = compile(GL_VERTEX_SHADER, vs_source.c_str());
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fs_source.c_str());
    const GLuint p = gl->CreateProgram();
    gl->AttachShader(p, vs);
    gl->AttachShader(p, fs);
    gl->LinkProgram(p);
    gl->DeleteShader(vs);
    gl->DeleteShader(fs);
    GLint ok = 0;
    gl->GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
      std::array<char, 4096> log{};
      gl->GetProgramInfoLog(p, static_cast<GLsizei>(log.size()), nullptr, log.data());
      throw InputError(std::string(glBackendName(context->backend())) + ": shader link failed: " + log.data());
    }
    program = p;
    gl->UseProgram(p);
    gl->Uniform1i(uniform("u_texture"), 0);
    if (variant & 1) gl->Uniform1i(uniform("u_clouds"), 1);
    return p;
  }

  GLuint uploadTexture(const uint8_t* pixels, int width, int height, bool repeat) {
    GLuint tex = 0;
    gl->GenTextures(1, &tex);
    gl->BindTexture(GL_TEXTURE_2D, tex);
    gl->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl->TexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, height, 0, GL_RED, GL_UNSIGNED_BYTE, pixels);
    gl->GenerateMipmap(GL_TEXTURE_2D);
    const GLint wrap = repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                      filter == TextureFilter::kTrilinear ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_NEAREST);
    return tex;
  }

  GLuint textureFor(const std::shared_ptr<const TextureImage>& image) {
    if (!image) return white_texture;
    auto it = textures.find(image.get());
    if (it == textures.end()) {
      it = textures.emplace(image.get(), uploadTexture(image->pixels.data(), image->width, image->height, true)).first;
    }
    return it->second;
  }

  GpuMesh upload(const std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices, GLuint texture) {
    GpuMesh m;
    m.texture = texture;
    m.index_count = static_cast<GLsizei>(indices.size());
    gl->GenVertexArrays(1, &m.vao);
    gl->BindVertexArray(m.vao);
    gl->GenBuffers(1, &m.vbo);
    gl->BindBuffer(GL_ARRAY_BUFFER, m.vbo);
    gl->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)), vertices.data(),
                   GL_STATIC_DRAW);
    gl->GenBuffers(1, &m.ibo);
    gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ibo);
    gl->BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)), indices.data(),
                   GL_STATIC_DRAW);
    const auto stride = static_cast<GLsizei>(sizeof(Vertex));
    gl->VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, position)));
    gl->VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, normal)));
    gl->VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, uv)));
    gl->VertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, shade)));
    for (GLuint a = 0; a < 4; ++a) gl->EnableVertexAttribArray(a);
    gl->BindVertexArray(0);
    return m;
  }

  // Appends a mesh, transformed by T (mesh -> target frame), to a vertex/index batch.
  static void append(const MeshGeometry& mesh, const Material& material, const Eigen::Affine3d& T,
                     std::vector<Vertex>* vertices, std::vector<uint32_t>* indices) {
    const Eigen::Matrix3f A = T.linear().cast<float>();
    const Eigen::Matrix3f N = T.linear().inverse().transpose().cast<float>();
    const Eigen::Vector3f t = T.translation().cast<float>();
    const auto base = static_cast<uint32_t>(vertices->size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      const Eigen::Vector3f p = A * mesh.positions[i] + t;
      const Eigen::Vector3f n = (N * mesh.normals[i]).normalized();
      vertices->push_back({{p.x(), p.y(), p.z()},
                           {n.x(), n.y(), n.z()},
                           {mesh.uvs[i].x(), mesh.uvs[i].y()},
                           mesh.shade[i] * material.base_albedo});
    }
    for (uint32_t index : mesh.indices) indices->push_back(base + index);
  }

  void uploadScene(const Scene& scene) {
    // Static world: one batch per texture and ground cell, in world coordinates.
    std::map<const TextureImage*, std::pair<std::vector<Vertex>, std::vector<uint32_t>>> batches;
    std::map<const TextureImage*, std::shared_ptr<const TextureImage>> owners;
    for (const StaticInstance& instance : scene.statics) {
      for (const MeshGeometry& mesh : instance.model->meshes) {
        const Material& material = instance.model->materials.at(static_cast<size_t>(mesh.material));
        auto& batch = batches[material.texture.get()];
        owners[material.texture.get()] = material.texture;
        append(mesh, material, instance.T_w_m, &batch.first, &batch.second);
      }
    }
    const double cell = kStaticCellSize;
    for (auto& [key, batch] : batches) {
      // Triangles by the ground cell of their centroid.
      std::map<std::pair<int64_t, int64_t>, std::vector<uint32_t>> cells;
      const std::vector<Vertex>& vertices = batch.first;
      const std::vector<uint32_t>& indices = batch.second;
      for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        double cxy[2] = {0.0, 0.0};
        for (int k = 0; k < 3; ++k) {
          for (int a = 0; a < 2; ++a) cxy[a] += vertices[indices[t + static_cast<size_t>(k)]].position[a] / 3.0;
        }
        const std::pair<int64_t, int64_t> c{static_cast<int64_t>(std::floor(cxy[0] / cell)),
                                            static_cast<int64_t>(std::floor(cxy[1] / cell))};
        std::vector<uint32_t>& list = cells[c];
        list.insert(list.end(), indices.begin() + static_cast<std::ptrdiff_t>(t),
                    indices.begin() + static_cast<std::ptrdiff_t>(t + 3));
      }
      for (auto& [c, cell_indices] : cells) {
        // Each cell gets its own compact vertex list.
        std::map<uint32_t, uint32_t> remap;
        std::vector<Vertex> cell_vertices;
        std::vector<uint32_t> local;
        local.reserve(cell_indices.size());
        for (uint32_t i : cell_indices) {
          auto [it, inserted] = remap.emplace(i, static_cast<uint32_t>(cell_vertices.size()));
          if (inserted) cell_vertices.push_back(vertices[i]);
          local.push_back(it->second);
        }
        GpuMesh mesh = upload(cell_vertices, local, textureFor(owners[key]));
        mesh.min_w = Eigen::Vector3f::Constant(1e30f);
        mesh.max_w = Eigen::Vector3f::Constant(-1e30f);
        for (const Vertex& v : cell_vertices) {
          const Eigen::Vector3f p(v.position[0], v.position[1], v.position[2]);
          mesh.min_w = mesh.min_w.cwiseMin(p);
          mesh.max_w = mesh.max_w.cwiseMax(p);
        }
        mesh.height = mesh.max_w.z() - mesh.min_w.z();
        if (mesh.height >= kFlatHeight) {
          for (size_t k = 0; k + 2 < local.size(); k += 3) {
            std::array<Eigen::Vector3f, 3> tri;
            for (size_t j = 0; j < 3; ++j) {
              const Vertex& v = cell_vertices[local[k + j]];
              tri[j] = Eigen::Vector3f(v.position[0], v.position[1], v.position[2]);
            }
            if (0.5 * (tri[1] - tri[0]).cross(tri[2] - tri[0]).norm() >= kMinOccluderArea) mesh.occluders.push_back(tri);
          }
        }
        world_radius = std::max(world_radius,
                                static_cast<double>(mesh.min_w.cwiseAbs().cwiseMax(mesh.max_w.cwiseAbs()).norm()));
        static_meshes.push_back(mesh);
      }
    }
    std::stable_sort(static_meshes.begin(), static_meshes.end(),
                     [](const GpuMesh& a, const GpuMesh& b) { return a.height > b.height; });
    for (const MovingObject& object : scene.moving) {
      if (object_meshes.count(object.model.get()) != 0) continue;
      std::vector<GpuMesh>& meshes = object_meshes[object.model.get()];
      for (const MeshGeometry& mesh : object.model->meshes) {
        const Material& material = object.model->materials.at(static_cast<size_t>(mesh.material));
        std::vector<Vertex> vertices;
        std::vector<uint32_t> indices;
        append(mesh, material, Eigen::Affine3d::Identity(), &vertices, &indices);
        meshes.push_back(upload(vertices, indices, textureFor(material.texture)));
      }
    }
    // Cloud pattern: smooth value noise, 256² tiling, from a fixed integer hash (deterministic, seed-free).
    constexpr int kN = 256;
    std::vector<uint8_t> clouds(kN * kN);
    auto hash = [](int x, int y) {
      uint32_t h = static_cast<uint32_t>(x) * 374761393u + static_cast<uint32_t>(y) * 668265263u;
      h = (h ^ (h >> 13)) * 1274126177u;
      return static_cast<double>((h ^ (h >> 16)) & 0xffff) / 65535.0;
    };
    for (int y = 0; y < kN; ++y) {
      for (int x = 0; x < kN; ++x) {
        double v = 0.0;
        double amplitude = 0.5;
        for (int octave = 0; octave < 3; ++octave) {
          const int cells = 4 << octave;  // cells across the tile, so the pattern tiles seamlessly
          const double fx = static_cast<double>(x) * cells / kN;
          const double fy = static_cast<double>(y) * cells / kN;
          const int ix = static_cast<int>(fx);
          const int iy = static_cast<int>(fy);
          const double sx = (fx - ix) * (fx - ix) * (3 - 2 * (fx - ix));
          const double sy = (fy - iy) * (fy - iy) * (3 - 2 * (fy - iy));
          auto h = [&](int a, int b) { return hash((a % cells) + 97 * octave, (b % cells) + 131 * octave); };
          const double top = h(ix, iy) * (1 - sx) + h(ix + 1, iy) * sx;
          const double bottom = h(ix, iy + 1) * (1 - sx) + h(ix + 1, iy + 1) * sx;
          v += amplitude * (top * (1 - sy) + bottom * sy);
          amplitude *= 0.5;
        }
        clouds[static_cast<size_t>(y) * kN + x] = static_cast<uint8_t>(std::lround(255.0 * v / 0.875));
      }
    }
    cloud_texture = uploadTexture(clouds.data(), kN, kN, true);
  }

  void ensureFramebuffer(int width, int height) {
    if (width == fb_width && height == fb_height) return;
    if (fbo != 0) {
      gl->DeleteFramebuffers(1, &fbo);
      const GLuint rbs[] = {color_rb, depth_attachment_rb, instance_rb, zbuffer_rb};
      gl->DeleteRenderbuffers(4, rbs);
    }
    gl->GenFramebuffers(1, &fbo);
    gl->BindFramebuffer(GL_FRAMEBUFFER, fbo);
    auto renderbuffer = [&](GLenum format, GLenum attachment) {
      GLuint rb = 0;
      gl->GenRenderbuffers(1, &rb);
      gl->BindRenderbuffer(GL_RENDERBUFFER, rb);
      gl->RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
      gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb);
      return rb;
    };
    color_rb = renderbuffer(GL_R16, GL_COLOR_ATTACHMENT0);
    depth_attachment_rb = renderbuffer(GL_R32F, GL_COLOR_ATTACHMENT1);
    instance_rb = renderbuffer(GL_R16UI, GL_COLOR_ATTACHMENT2);
    zbuffer_rb = renderbuffer(GL_DEPTH_COMPONENT24, GL_DEPTH_ATTACHMENT);  // 16 and 32F measured no faster
    const GLenum status = gl->CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      throw InputError(std::string(glBackendName(context->backend())) + ": framebuffer incomplete (status " +
                       std::to_string(status) + ") at " + std::to_string(width) + "x" + std::to_string(height));
    }
    fb_width = width;
    fb_height = height;
  }

  // The static cells in the view (cell_visibility.h: bounding box against the frustum's side and near planes, and
  // holding a pixel centre; occlusion_buffer.h: not wholly behind the large triangles in view), nearest first and
  // the ground layers last, top layer first: hidden fragments then fail llvmpipe's early depth test instead of
  // being shaded and overwritten.
  void drawStatic(const PinholeView& view, const Eigen::Matrix4d& cam_from_world) {
    const CellVisibilityTest test(view, cam_from_world, world_radius, pixel_centre_culling);
    const Eigen::Vector3d& centre_w = test.centre();
    order.clear();
    candidates.clear();
    stats = SceneRenderer::DrawStats{};
    for (size_t i = 0; i < static_meshes.size(); ++i) {
      const GpuMesh& mesh = static_meshes[i];
      const CellVisibility visibility = test.classify(mesh.min_w, mesh.max_w);
      if (visibility == CellVisibility::kOutsideFrustum) continue;
      ++stats.cells_in_frustum;
      stats.triangles_in_frustum += static_cast<size_t>(mesh.index_count / 3);
      if (visibility == CellVisibility::kNoPixelCentre) continue;
      candidates.push_back(i);
    }
    if (occlusion_culling) {
      OcclusionBuffer occlusion(view, test.R_c_w(), test.t_c_w(), test.floatMargin());
      for (size_t i : candidates) {
        for (const auto& tri : static_meshes[i].occluders) occlusion.addOccluder(tri[0], tri[1], tri[2]);
      }
      size_t kept = 0;
      for (size_t i : candidates) {
        if (occlusion.hidden(static_meshes[i].min_w, static_meshes[i].max_w)) {
          ++stats.cells_hidden;
        } else {
          candidates[kept++] = i;
        }
      }
      candidates.resize(kept);
    }
    for (size_t i : candidates) {
      const GpuMesh& mesh = static_meshes[i];
      const Eigen::Vector3d nearest = centre_w.cwiseMax(mesh.min_w.cast<double>()).cwiseMin(mesh.max_w.cast<double>());
      // Flat batches (ground layers: grass under road under sidewalk) after the rest and upper layer first, so a
      // layer below fails the depth test where one above covers it; everything else nearest first.
      const bool flat = mesh.height < kFlatHeight;
      order.push_back({flat ? 1 : 0, flat ? mesh.min_w.z() : 0.0, (nearest - centre_w).norm(), i});
    }
    std::stable_sort(order.begin(), order.end(), [](const DrawKey& a, const DrawKey& b) {
      return std::tie(a.group, a.layer, a.distance) < std::tie(b.group, b.layer, b.distance);
    });
    for (const DrawKey& k : order) {
      drawMesh(static_meshes[k.index]);
      ++stats.cells_drawn;
      stats.triangles_drawn += static_cast<size_t>(static_meshes[k.index].index_count / 3);
    }
  }

  void drawMesh(const GpuMesh& m) {
    gl->ActiveTexture(GL_TEXTURE0);
    gl->BindTexture(GL_TEXTURE_2D, m.texture);
    gl->BindVertexArray(m.vao);
    gl->DrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
  }
};

SceneRenderer::SceneRenderer(std::shared_ptr<const Scene> scene, const SceneRendererOptions& options)
    : scene_(std::move(scene)), impl_(std::make_unique<Impl>()) {
  GVINS_ASSERT(scene_ != nullptr, "null scene");
  [[maybe_unused]] const ThirdPartyAllocations exempt;  // shader compilation, uploads (lsan_exemption.h)
  impl_->filter = options.texture_filter;
  impl_->pixel_centre_culling = options.pixel_centre_culling;
  impl_->occlusion_culling = options.occlusion_culling;
  impl_->context = createGlContext(options.context);
  impl_->gl = &impl_->context->gl();
  impl_->zone_count = static_cast<int>(scene_->light_zones.size());
  impl_->segment_zone_count = static_cast<int>(scene_->segment_zones.size());
  for (int variant = 0; variant < 4; ++variant) impl_->programs[variant] = impl_->buildProgram(variant);
  const uint8_t white = 255;
  impl_->white_texture = impl_->uploadTexture(&white, 1, 1, true);
  impl_->uploadScene(*scene_);
}

SceneRenderer::~SceneRenderer() = default;  // the context (and with it every GL object) dies with impl_

std::string SceneRenderer::description() const { return impl_->context->description(); }

void SceneRenderer::draw(const PinholeView& view) {
  GVINS_ASSERT(view.width > 0 && view.height > 0, "view size must be positive");
  [[maybe_unused]] const ThirdPartyAllocations exempt;  // llvmpipe state built on first draws (lsan_exemption.h)
  Impl& m = *impl_;
  const GlFunctions& gl = *m.gl;
  m.context->makeCurrent();
  m.ensureFramebuffer(view.width, view.height);
  gl.BindFramebuffer(GL_FRAMEBUFFER, m.fbo);
  const bool clouds = view.illumination.cloud_shadow > 0.0;
  const bool ground_truth = view.depth || view.instance_mask;
  m.program = m.programs[(clouds ? 1 : 0) | (ground_truth ? 2 : 0)];
  gl.UseProgram(m.program);
  gl.Viewport(0, 0, view.width, view.height);
  gl.Disable(GL_SCISSOR_TEST);  // the clear below covers the whole frame, also when a band follows
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, view.depth ? GLenum{GL_COLOR_ATTACHMENT1} : GLenum{GL_NONE},
                            view.instance_mask ? GLenum{GL_COLOR_ATTACHMENT2} : GLenum{GL_NONE}};
  gl.DrawBuffers(3, buffers);
  if (view.clear) {
    const GLfloat sky[] = {static_cast<GLfloat>(scene_->sky_radiance * view.illumination.global /
                                                RawFrame::kRadianceRange),
                           0, 0, 0};
    const GLfloat zero[] = {0, 0, 0, 0};
    const GLuint zero_id[] = {0, 0, 0, 0};
    gl.ClearBufferfv(GL_COLOR, 0, sky);
    if (view.depth) gl.ClearBufferfv(GL_COLOR, 1, zero);
    if (view.instance_mask) gl.ClearBufferuiv(GL_COLOR, 2, zero_id);
    gl.ClearDepth(1.0);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
  }
  const int row_begin = std::max(0, view.row_begin);
  const int row_end = view.row_end > 0 ? std::min(view.row_end, view.height) : view.height;
  if (row_begin > 0 || row_end < view.height) {
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(0, row_begin, view.width, row_end - row_begin);  // window y = row (rows are not flipped)
  }
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.Disable(GL_CULL_FACE);

  // Clip from camera, built from the intrinsics: x_ndc = 2 (u + 0.5) / W - 1 with u = fx X/Z + cx, likewise y
  // with v (window y = v + 0.5, so the read-back rows are in image order); z maps [near, far] to [-1, 1].
  const double W = view.width;
  const double H = view.height;
  const double n = view.near;
  const double f = view.far;
  Eigen::Matrix4d clip_from_cam = Eigen::Matrix4d::Zero();
  clip_from_cam(0, 0) = 2.0 * view.fx / W;
  clip_from_cam(0, 2) = 2.0 * (view.cx + 0.5) / W - 1.0;
  clip_from_cam(1, 1) = 2.0 * view.fy / H;
  clip_from_cam(1, 2) = 2.0 * (view.cy + 0.5) / H - 1.0;
  clip_from_cam(2, 2) = (f + n) / (f - n);
  clip_from_cam(2, 3) = -2.0 * f * n / (f - n);
  clip_from_cam(3, 2) = 1.0;
  const Eigen::Matrix4d cam_from_world = view.T_w_c.inverse().matrix();
  const Eigen::Matrix4f clip_from_world = (clip_from_cam * cam_from_world).cast<float>();
  const Eigen::Vector4f cam_z_row = cam_from_world.row(2).transpose().cast<float>();
  gl.UniformMatrix4fv(m.uniform("u_clip_from_world"), 1, GL_FALSE, clip_from_world.data());
  const Eigen::Vector3f sun = scene_->sun_direction_w.cast<float>();
  gl.Uniform3f(m.uniform("u_sun"), sun.x(), sun.y(), sun.z());
  gl.Uniform1f(m.uniform("u_ambient"), static_cast<float>(scene_->ambient));
  gl.Uniform1f(m.uniform("u_diffuse"), static_cast<float>(scene_->diffuse));
  gl.Uniform1f(m.uniform("u_scale"), static_cast<float>(view.illumination.global / RawFrame::kRadianceRange));
  if (ground_truth) gl.Uniform4fv(m.uniform("u_cam_z_row"), 1, cam_z_row.data());
  if (clouds) {
    gl.Uniform1f(m.uniform("u_cloud_shadow"), static_cast<float>(view.illumination.cloud_shadow));
    gl.Uniform1f(m.uniform("u_cloud_inv_scale"), static_cast<float>(1.0 / view.illumination.cloud_scale));
    gl.Uniform2f(m.uniform("u_cloud_offset"), static_cast<float>(view.illumination.cloud_offset_w.x()),
                static_cast<float>(view.illumination.cloud_offset_w.y()));
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_2D, m.cloud_texture);
  }
  if (m.zone_count > 0) {
    std::vector<float> zmin;
    std::vector<float> zmax;
    for (const LightZone& z : scene_->light_zones) {
      zmin.insert(zmin.end(), {static_cast<float>(z.min_w.x()), static_cast<float>(z.min_w.y()),
                               static_cast<float>(z.min_w.z()), static_cast<float>(z.factor)});
      zmax.insert(zmax.end(), {static_cast<float>(z.max_w.x()), static_cast<float>(z.max_w.y()),
                               static_cast<float>(z.max_w.z()), static_cast<float>(z.soft_edge)});
    }
    gl.Uniform4fv(m.uniform("u_zone_min"), m.zone_count, zmin.data());
    gl.Uniform4fv(m.uniform("u_zone_max"), m.zone_count, zmax.data());
  }
  if (m.segment_zone_count > 0) {
    std::vector<float> a, b, u;
    for (const SegmentZone& z : scene_->segment_zones) {
      const double length = (z.b - z.a).norm();
      const Eigen::Vector2d dir = (z.b - z.a) / length;
      a.insert(a.end(), {static_cast<float>(z.a.x()), static_cast<float>(z.a.y()), static_cast<float>(z.z_min),
                         static_cast<float>(z.factor)});
      b.insert(b.end(), {static_cast<float>(z.b.x()), static_cast<float>(z.b.y()), static_cast<float>(z.z_max),
                         static_cast<float>(z.soft_edge)});
      u.insert(u.end(), {static_cast<float>(dir.x()), static_cast<float>(dir.y()), static_cast<float>(length),
                         static_cast<float>(z.half_width)});
    }
    gl.Uniform4fv(m.uniform("u_seg_a"), m.segment_zone_count, a.data());
    gl.Uniform4fv(m.uniform("u_seg_b"), m.segment_zone_count, b.data());
    gl.Uniform4fv(m.uniform("u_seg_u"), m.segment_zone_count, u.data());
  }

  // Moving objects first, then the static cells in view nearest first: llvmpipe's early depth test then skips the
  // shading of most hidden fragments (overdraw is what costs on a CPU rasterizer).
  for (const MovingObject& object : scene_->moving) {
    if (static_cast<int>(object.level) > static_cast<int>(view.dynamic_level)) continue;
    const Eigen::Matrix4f world_from_model = object.path.poseAt(view.scene_time).matrix().cast<float>();
    gl.UniformMatrix4fv(m.uniform("u_world_from_model"), 1, GL_FALSE, world_from_model.data());
    if (ground_truth) gl.Uniform1ui(m.uniform("u_instance"), object.instance_id);
    for (const GpuMesh& mesh : m.object_meshes.at(object.model.get())) m.drawMesh(mesh);
  }
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  gl.UniformMatrix4fv(m.uniform("u_world_from_model"), 1, GL_FALSE, identity.data());
  if (ground_truth) gl.Uniform1ui(m.uniform("u_instance"), 0u);
  m.drawStatic(view, cam_from_world);
  gl.BindVertexArray(0);
}

SceneRenderer::DrawStats SceneRenderer::lastDrawStats() const { return impl_->stats; }

void SceneRenderer::readBack(const PinholeView& view, RawFrame* out) {
  [[maybe_unused]] const ThirdPartyAllocations exempt;  // read-back paths built on first use (lsan_exemption.h)
  Impl& m = *impl_;
  const GlFunctions& gl = *m.gl;
  m.context->makeCurrent();  // another renderer's context may have been current since draw()
  gl.BindFramebuffer(GL_FRAMEBUFFER, m.fbo);
  out->width = view.width;
  out->height = view.height;
  const size_t count = static_cast<size_t>(view.width) * view.height;
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  out->radiance.resize(count);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.ReadPixels(0, 0, view.width, view.height, GL_RED, GL_UNSIGNED_SHORT, out->radiance.data());
  if (view.depth) {
    out->depth.resize(count);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT1);
    gl.ReadPixels(0, 0, view.width, view.height, GL_RED, GL_FLOAT, out->depth.data());
  } else {
    out->depth.clear();
  }
  if (view.instance_mask) {
    out->instance.resize(count);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT2);
    gl.ReadPixels(0, 0, view.width, view.height, GL_RED_INTEGER, GL_UNSIGNED_SHORT, out->instance.data());
  } else {
    out->instance.clear();
  }
  const GLenum error = gl.GetError();
  if (error != GL_NO_ERROR) {
    throw InputError(std::string(glBackendName(m.context->backend())) + ": GL error " + std::to_string(error) +
                     " while rendering");
  }
}

void SceneRenderer::flush() {
  [[maybe_unused]] const ThirdPartyAllocations exempt;  // llvmpipe's rasterizer scene (lsan_exemption.h)
  impl_->context->makeCurrent();
  impl_->gl->Flush();
}

void SceneRenderer::render(const PinholeView& view, RawFrame* out) {
  draw(view);
  readBack(view, out);
}

}  // namespace gvins::sim::render
