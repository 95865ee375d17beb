#pragma once
// A headless OpenGL core context through EGL, with no window system: the
// context has no surface and renders only into framebuffer objects.
//
// Displays are tried in this order, and every attempt that fails is recorded:
//   1. each device from EGL_EXT_device_enumeration, through
//      EGL_EXT_platform_device (the path that reaches a GPU on NVIDIA and on
//      Mesa's DRM devices; Mesa also lists its software device here);
//   2. Mesa's surfaceless platform (EGL_MESA_platform_surfaceless), which
//      gives llvmpipe on a machine without a GPU.
// eglGetDisplay(EGL_DEFAULT_DISPLAY) is never used: it picks a window system
// (X11 when DISPLAY is set) and fails on headless machines.
#include <string>

#include <EGL/egl.h>

namespace duo::raster::gl {

struct ContextOptions {
  int major = 4;       // requested OpenGL version, core profile
  int minor = 5;
  bool debug = true;   // request a debug context, so KHR_debug reports every error
};

class EglContext {
 public:
  // Creates the first context that works, makes it current on this thread and
  // checks its GL version. Throws RuntimeFailure listing every attempt and why
  // it failed when none does.
  static EglContext create(const ContextOptions& options = {});

  EglContext(EglContext&& other) noexcept;
  EglContext& operator=(EglContext&&) = delete;
  EglContext(const EglContext&) = delete;
  ~EglContext();

  // Makes the context current on the calling thread (a no-op when it is).
  void make_current() const;
  // Unbinds it from the calling thread, so another thread may make it current.
  void release() const;

  // "device 0 (EGL_EXT_platform_device)" or "surfaceless (EGL_MESA_platform_surfaceless)".
  const std::string& display_description() const { return display_description_; }
  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6".
  const std::string& renderer() const { return renderer_; }
  int gl_major() const { return gl_major_; }
  int gl_minor() const { return gl_minor_; }

 private:
  EglContext() = default;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string display_description_;
  std::string renderer_;
  int gl_major_ = 0, gl_minor_ = 0;
};

}  // namespace duo::raster::gl
