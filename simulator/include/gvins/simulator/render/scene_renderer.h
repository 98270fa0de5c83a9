#pragma once
/// The GL part of the camera: renders ideal (distortion-free) pinhole images of a Scene — scene radiance before
/// any sensor effect — with optional metric depth and instance ids. Lens distortion, exposure, noise and blur are
/// applied afterwards by CameraRenderer (camera_renderer.h).
///
/// Projection: the GL clip transform is built from fx, fy, cx, cy directly, with pixel (0, 0) the centre of the
/// top-left pixel (DESIGN §3), so a camera-frame point (X, Y, Z) lands exactly at u = fx X/Z + cx, v = fy Y/Z + cy;
/// rows are read back top row first. Shading: albedo (texture x material x vertex colour) x
/// (ambient + diffuse |n·sun|) x light-zone factor x cloud shadow x global illumination; the sky has
/// Scene::sky_radiance x global illumination.

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gvins/simulator/render/gl_context.h"
#include "gvins/simulator/render/scene.h"

namespace gvins::sim::render {

/// Time-varying illumination applied by the shader.
struct Illumination {
  double global = 1.0;                ///< factor on all light (sudden darkening, schedules), >= 0
  double cloud_shadow = 0.0;          ///< 0..1: how much light a cloud shadow takes away (0 = no clouds)
  double cloud_scale = 60.0;          ///< m, size of the cloud pattern on the ground
  Eigen::Vector2d cloud_offset_w = Eigen::Vector2d::Zero();  ///< m, north/east shift of the pattern (wind x time)
};

/// One ideal pinhole view to render.
struct PinholeView {
  Eigen::Isometry3d T_w_c = Eigen::Isometry3d::Identity();  ///< camera pose (camera x right, y down, z forward)
  int width = 640;   ///< pixels
  int height = 480;  ///< pixels
  double fx = 400.0, fy = 400.0;  ///< pixels
  double cx = 319.5, cy = 239.5;  ///< pixels, pixel-centre convention
  double near = 0.1;              ///< m, near clip plane
  double far = 2000.0;            ///< m, far clip plane
  double scene_time = 0.0;        ///< s, time for moving objects' paths
  DynamicLevel dynamic_level = DynamicLevel::kHigh;  ///< objects above this level are not drawn
  Illumination illumination;
  bool depth = false;         ///< also produce metric depth
  bool instance_mask = false; ///< also produce instance ids
  int row_begin = 0;          ///< rows [row_begin, row_end) are drawn (rolling-shutter bands); row_end<=0: all
  int row_end = 0;
  bool clear = true;          ///< clear before drawing (false to add a band to the previous render)
};

/// Output of one render, all row-major, row 0 at the top.
struct RawFrame {
  int width = 0;
  int height = 0;
  /// Scene radiance, scaled: radiance = value / 65535 x kRadianceRange.
  std::vector<uint16_t> radiance;
  std::vector<float> depth;        ///< camera-frame z (m) per pixel; 0 where sky. Empty unless requested.
  std::vector<uint16_t> instance;  ///< MovingObject::instance_id per pixel, 0 = static world/sky. Empty unless requested.
  static constexpr double kRadianceRange = 4.0;  ///< radiance of a 65535 sample (headroom above lit albedo 1)
};

/// Texture minification filter: trilinear is smoother, bilinear-nearest-mip is faster on llvmpipe.
enum class TextureFilter { kTrilinear, kBilinearNearestMip };

/// Renderer options.
struct SceneRendererOptions {
  GlContextOptions context;  ///< backend and GL version
  TextureFilter texture_filter = TextureFilter::kTrilinear;
  /// Skip static cells whose image holds no pixel centre (they cannot produce a fragment, so the frames do not
  /// change; cell_visibility.h). Off only to check exactly that (render_cell_culling_test.cpp).
  bool pixel_centre_culling = true;
  /// Skip static cells wholly hidden behind the large triangles in view, building faces and walls (conservative,
  /// with the depth buffer's resolution as margin: the frames do not change; occlusion_buffer.h). Off only to
  /// check exactly that (render_cell_culling_test.cpp).
  bool occlusion_culling = true;
};

/// Owns a GL context and the scene's GPU resources. Not thread-safe; one render at a time.
class SceneRenderer {
 public:
  /// Creates the context, compiles the shaders and uploads the scene (static instances are baked into world-frame
  /// buffers, one per texture and 25 m ground cell, so a view draws only the cells in its frustum whose image holds a
  /// pixel centre and that are not hidden behind large triangles, nearest first). Throws InputError when the
  /// context cannot be created or a shader fails (naming the backend / the GL log).
  SceneRenderer(std::shared_ptr<const Scene> scene, const SceneRendererOptions& options);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Renders `view` into `out` (buffers reused across calls). Reads back only the requested channels.
  void render(const PinholeView& view, RawFrame* out);

  /// Draws a view without reading it back (the next render with clear = false adds to it); used for rolling-shutter
  /// bands. readBack() then fetches the whole frame.
  void draw(const PinholeView& view);
  /// Reads the current framebuffer of the last draw() (size and channels of that view).
  void readBack(const PinholeView& view, RawFrame* out);
  /// Hands what draw() queued to the rasterizer without waiting for it (llvmpipe rasterizes on its own threads, so
  /// the caller's thread is free until readBack()).
  void flush();

  /// What the last draw() did with the static cells (for tests and benchmarks).
  struct DrawStats {
    size_t cells_in_frustum = 0;      ///< cells meeting the frustum
    size_t triangles_in_frustum = 0;  ///< their triangles
    size_t cells_hidden = 0;          ///< of those, hidden behind occluders (not drawn)
    size_t cells_drawn = 0;           ///< of those, drawn (their image holds a pixel centre, not hidden)
    size_t triangles_drawn = 0;       ///< their triangles
  };
  DrawStats lastDrawStats() const;

  const Scene& scene() const { return *scene_; }
  /// Context description (renderer and GL version strings).
  std::string description() const;

 private:
  struct Impl;
  std::shared_ptr<const Scene> scene_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gvins::sim::render
