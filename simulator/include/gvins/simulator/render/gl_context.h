#pragma once
/// Offscreen OpenGL contexts for the renderer, behind one interface with two backends, both CPU-only through
/// Mesa llvmpipe (no window system, no X, no GPU): OSMesa, and EGL on the surfaceless platform
/// (EGL_MESA_platform_surfaceless), which replaces OSMesa on Mesa >= 25.1 where OSMesa was removed.
/// Rendering always goes into a framebuffer object, so both backends run the same GL code.

#include <memory>
#include <string>

namespace gvins::sim::render {

struct GlFunctions;

/// Which offscreen context implementation to use.
enum class GlBackend {
  kOsMesa,          ///< OSMesaCreateContextAttribs, core profile
  kEglSurfaceless,  ///< eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA), EGL_NO_CONFIG_KHR, no surface
};

/// "osmesa" / "egl" -> backend; throws InputError naming `where` and the value otherwise.
GlBackend parseGlBackend(const std::string& name, const std::string& where);
/// "osmesa" / "egl".
const char* glBackendName(GlBackend backend);

/// What to ask of the context. The renderer needs GL 3.3 core; a higher version may be granted.
struct GlContextOptions {
  GlBackend backend = GlBackend::kOsMesa;
  int major_version = 3;  ///< requested core-profile version
  int minor_version = 3;
};

/// One offscreen GL context with its loaded entry points. Not thread-safe: use it from one thread at a time, and
/// call makeCurrent() before issuing GL calls on a thread (the renderer does).
class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Binds the context to the calling thread. Throws InputError if the backend refuses.
  virtual void makeCurrent() = 0;
  /// The GL 3.3 functions, loaded through the backend's GetProcAddress.
  virtual const GlFunctions& gl() const = 0;
  virtual GlBackend backend() const = 0;
  /// GL_RENDERER and GL_VERSION strings, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core Profile) Mesa 22.3.6".
  virtual std::string description() const = 0;
};

/// Creates and makes current a context. Throws InputError naming the backend and the failing call when the
/// context cannot be created (library missing, version not available, no surfaceless platform).
std::unique_ptr<GlContext> createGlContext(const GlContextOptions& options);

}  // namespace gvins::sim::render
