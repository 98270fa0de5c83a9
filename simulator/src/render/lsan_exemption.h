#pragma once
// Exemption of third-party (Mesa / GLVND) allocations from LeakSanitizer, in ASan builds only.
//
// Mesa 22.3's OSMesa never frees the framebuffer object it allocates for a context made current (a few hundred bytes
// per context, inside libOSMesa), and its EGL/llvmpipe stack keeps ~100 bytes per context after eglTerminate.
// LeakSanitizer would fail every rendering test on them, so the allocations made inside these GL/EGL/OSMesa calls
// are exempted from leak checking; allocations outside the guarded scopes stay checked.

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

namespace gvins::sim::render {

/// While alive, allocations are not reported as leaks (a no-op without ASan). Scopes must not nest across threads.
struct ThirdPartyAllocations {
#if defined(__SANITIZE_ADDRESS__)
  ThirdPartyAllocations() { __lsan_disable(); }
  ~ThirdPartyAllocations() { __lsan_enable(); }
#else
  ThirdPartyAllocations() = default;
#endif
  ThirdPartyAllocations(const ThirdPartyAllocations&) = delete;
  ThirdPartyAllocations& operator=(const ThirdPartyAllocations&) = delete;
};

}  // namespace gvins::sim::render
