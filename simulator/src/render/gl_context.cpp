#include "gvins/simulator/render/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

#include <mutex>
#include <string>
#include <vector>

#include "gl_functions.h"
#include "gvins/common/error.h"

#include "lsan_exemption.h"

namespace gvins::sim::render {

void GlFunctions::load(void* (*get_proc)(const char* name), const std::string& backend_name) {
#define GVINS_GL_LOAD(type, name)                                                                         \
  name = reinterpret_cast<type>(get_proc("gl" #name));                                                  \
  if (name == nullptr) {                                                                                \
    throw InputError(backend_name + ": cannot resolve GL function gl" #name " (GL 3.3 core required)"); \
  }
  GVINS_GL_FUNCTIONS(GVINS_GL_LOAD)
#undef GVINS_GL_LOAD
}

GlBackend parseGlBackend(const std::string& name, const std::string& where) {
  if (name == "osmesa") return GlBackend::kOsMesa;
  if (name == "egl") return GlBackend::kEglSurfaceless;
  throw InputError(where, 0, "backend", "unknown GL backend '" + name + "' (expected osmesa or egl)");
}

const char* glBackendName(GlBackend backend) { return backend == GlBackend::kOsMesa ? "osmesa" : "egl"; }

namespace {

std::string describe(const GlFunctions& gl) {
  const auto* renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
  return std::string(renderer != nullptr ? renderer : "?") + " / " + (version != nullptr ? version : "?");
}

void* osmesaProc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }
void* eglProc(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

class OsMesaContext final : public GlContext {
 public:
  explicit OsMesaContext(const GlContextOptions& options) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,  // the framebuffer object carries its own depth buffer
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              options.major_version,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              options.minor_version,
                              0};
    {
      [[maybe_unused]] const ThirdPartyAllocations exempt;
      context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    }
    if (context_ == nullptr) {
      throw InputError("osmesa: OSMesaCreateContextAttribs failed: cannot create a GL " +
                       std::to_string(options.major_version) + "." + std::to_string(options.minor_version) +
                       " core-profile context (Mesa with OSMesa < 25.1 needed; try backend egl)");
    }
    makeCurrent();
    gl_.load(&osmesaProc, "osmesa");
    description_ = describe(gl_);
  }
  ~OsMesaContext() override {
    // Unbind first: OSMesa keeps the framebuffer of a context that is destroyed while current.
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context_);
  }

  void makeCurrent() override {
    // OSMesa needs a client buffer to make the context current; all rendering goes to an FBO, so 1x1 suffices.
    [[maybe_unused]] const ThirdPartyAllocations exempt;
    if (!OSMesaMakeCurrent(context_, dummy_, GL_UNSIGNED_BYTE, 1, 1)) {
      throw InputError("osmesa: OSMesaMakeCurrent failed");
    }
  }
  const GlFunctions& gl() const override { return gl_; }
  GlBackend backend() const override { return GlBackend::kOsMesa; }
  std::string description() const override { return description_; }

 private:
  OSMesaContext context_ = nullptr;
  unsigned char dummy_[16] = {};
  GlFunctions gl_;
  std::string description_;
};

// EGL displays are per process and reference counted by eglInitialize/eglTerminate only loosely (one terminate
// destroys every context on the display), so we count our contexts and terminate with the last one.
std::mutex g_egl_mutex;
int g_egl_users = 0;
EGLDisplay g_egl_display = EGL_NO_DISPLAY;

std::string eglErrorName() {
  const EGLint e = eglGetError();
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error " + std::to_string(e);
  }
}

class EglContext final : public GlContext {
 public:
  explicit EglContext(const GlContextOptions& options) {
    {
      std::lock_guard<std::mutex> lock(g_egl_mutex);
      if (g_egl_users == 0) {
        [[maybe_unused]] const ThirdPartyAllocations exempt_display;
        const char* extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (extensions == nullptr || std::string(extensions).find("EGL_MESA_platform_surfaceless") == std::string::npos) {
          throw InputError("egl: the EGL client does not offer EGL_MESA_platform_surfaceless (Mesa EGL needed)");
        }
        auto get_platform_display =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (get_platform_display == nullptr) throw InputError("egl: eglGetPlatformDisplayEXT is not available");
        EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display == EGL_NO_DISPLAY) throw InputError("egl: no surfaceless display: " + eglErrorName());
        EGLint major = 0;
        EGLint minor = 0;
        [[maybe_unused]] const ThirdPartyAllocations exempt;
        if (!eglInitialize(display, &major, &minor)) throw InputError("egl: eglInitialize failed: " + eglErrorName());
        g_egl_display = display;
      }
      ++g_egl_users;
    }
    display_ = g_egl_display;
    try {
      const char* display_extensions = eglQueryString(display_, EGL_EXTENSIONS);
      if (display_extensions == nullptr ||
          std::string(display_extensions).find("EGL_KHR_no_config_context") == std::string::npos) {
        throw InputError("egl: the display lacks EGL_KHR_no_config_context");
      }
      if (!eglBindAPI(EGL_OPENGL_API)) throw InputError("egl: eglBindAPI(EGL_OPENGL_API) failed: " + eglErrorName());
      const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                   options.major_version,
                                   EGL_CONTEXT_MINOR_VERSION,
                                   options.minor_version,
                                   EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                   EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                   EGL_NONE};
      {
        [[maybe_unused]] const ThirdPartyAllocations exempt;
        context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
      }
      if (context_ == EGL_NO_CONTEXT) {
        throw InputError("egl: eglCreateContext failed: cannot create a GL " + std::to_string(options.major_version) +
                         "." + std::to_string(options.minor_version) + " core-profile context: " + eglErrorName());
      }
      makeCurrent();
      // GLVND builds dispatch stubs when entry points are first resolved (part of the Mesa/GLVND exemption).
      [[maybe_unused]] const ThirdPartyAllocations exempt;
      gl_.load(&eglProc, "egl");
      description_ = describe(gl_);
    } catch (...) {
      release();
      throw;
    }
  }
  ~EglContext() override { release(); }

  void makeCurrent() override {
    [[maybe_unused]] const ThirdPartyAllocations exempt;
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw InputError("egl: eglMakeCurrent failed: " + eglErrorName());
    }
  }
  const GlFunctions& gl() const override { return gl_; }
  GlBackend backend() const override { return GlBackend::kEglSurfaceless; }
  std::string description() const override { return description_; }

 private:
  void release() {
    [[maybe_unused]] const ThirdPartyAllocations exempt;
    if (context_ != EGL_NO_CONTEXT) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display_, context_);
      context_ = EGL_NO_CONTEXT;
    }
    std::lock_guard<std::mutex> lock(g_egl_mutex);
    if (display_ != EGL_NO_DISPLAY && --g_egl_users == 0) {
      eglTerminate(g_egl_display);
      g_egl_display = EGL_NO_DISPLAY;
    }
    display_ = EGL_NO_DISPLAY;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  GlFunctions gl_;
  std::string description_;
};

}  // namespace

std::unique_ptr<GlContext> createGlContext(const GlContextOptions& options) {
  if (options.backend == GlBackend::kOsMesa) return std::make_unique<OsMesaContext>(options);
  return std::make_unique<EglContext>(options);
}

}  // namespace gvins::sim::render
