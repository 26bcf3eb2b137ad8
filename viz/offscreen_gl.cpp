#include "viz/offscreen_gl.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <stdexcept>
#include <string>

// --- the two hooks that let VTK's GLEW run on OSMesa (see offscreen_gl.hpp) -------------------
extern "C" {
using GlProc = void (*)();

// GLEW resolves every GL entry point through this GLX function: hand out OSMesa's.
__attribute__((visibility("default"))) GlProc glXGetProcAddressARB(const unsigned char* name) {
  return reinterpret_cast<GlProc>(OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
}

// GLEW's own codes (GL/glew.h): 3 = GLEW_ERROR_GLX_VERSION_11_ONLY, 4 = GLEW_ERROR_NO_GLX_DISPLAY.
// They concern GLX only and come after the GL entry points were loaded.
__attribute__((visibility("default"))) unsigned int glewInit() {
  using GlewInit = unsigned int (*)();
  static const GlewInit real = reinterpret_cast<GlewInit>(dlsym(RTLD_NEXT, "glewInit"));
  if (!real) return 1;  // GLEW_ERROR_NO_GL_VERSION
  const unsigned int r = real();
  return (r == 3 || r == 4) ? 0 : r;
}
}

namespace ringtwist::viz {

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
  if (width < 16 || height < 16 || width > 16384 || height > 16384)
    throw std::runtime_error("image size must be in [16, 16384] pixels, got " +
                             std::to_string(width) + " x " + std::to_string(height));
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         2,
                         0};
  context_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context_) throw std::runtime_error("OSMesa could not create a core-profile 3.2 context");
  buffer_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  make_current();
}

OffscreenContext::~OffscreenContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OffscreenContext::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_, height_))
    throw std::runtime_error("OSMesa could not make its context current");
}

}  // namespace ringtwist::viz
