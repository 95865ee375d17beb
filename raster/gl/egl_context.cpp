#include "raster/gl/egl_context.h"

#include <cstring>
#include <string_view>
#include <utility>
#include <vector>

#include <EGL/eglext.h>

#include "common/util/error.h"
#include "raster/gl/gl.h"

namespace duo::raster::gl {
namespace {

std::string egl_error_name(EGLint error) {
  switch (error) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
  }
  return "EGL error 0x" + std::to_string(error);
}

std::string failed(const char* call) { return std::string(call) + " failed: " + egl_error_name(eglGetError()); }

// Extension strings are space-separated names; match whole names only.
bool has_extension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    std::size_t end = rest.find(' ');
    if (rest.substr(0, end) == name) return true;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return false;
}

template <class Fn>
Fn proc(const char* name) {
  return reinterpret_cast<Fn>(eglGetProcAddress(name));
}

struct Made {
  EGLContext context = EGL_NO_CONTEXT;
  int major = 0, minor = 0;
  std::string renderer;
};

// Initialises `display`, creates a surfaceless core context on it and makes it
// current. On failure returns why in `why` and leaves nothing current.
bool make_context(EGLDisplay display, const ContextOptions& options, Made& made, std::string& why) {
  if (display == EGL_NO_DISPLAY) {
    why = failed("eglGetPlatformDisplayEXT");
    return false;
  }
  // The display is deliberately never terminated, not even on failure: EGL
  // displays are per-process singletons, so eglTerminate would also invalidate
  // any other context (the renderer's) made on the same display.
  EGLint egl_major = 0, egl_minor = 0;
  if (!eglInitialize(display, &egl_major, &egl_minor)) {
    why = failed("eglInitialize");
    return false;
  }
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  for (const char* required : {"EGL_KHR_no_config_context", "EGL_KHR_surfaceless_context", "EGL_KHR_create_context"}) {
    if (!has_extension(extensions, required)) {
      why = std::string("display lacks ") + required;
      return false;
    }
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why = failed("eglBindAPI(EGL_OPENGL_API)");
    return false;
  }
  auto create = [&](bool debug) {
    const EGLint attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION_KHR, options.major,
        EGL_CONTEXT_MINOR_VERSION_KHR, options.minor,
        EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR,
        EGL_CONTEXT_FLAGS_KHR, debug ? EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR : 0,
        EGL_NONE};
    return eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  };
  EGLContext context = create(options.debug);
  if (context == EGL_NO_CONTEXT && options.debug) context = create(false);  // debug is a nicety
  if (context == EGL_NO_CONTEXT) {
    why = failed(("eglCreateContext(OpenGL " + std::to_string(options.major) + "." +
                  std::to_string(options.minor) + " core, EGL_NO_CONFIG_KHR)").c_str());
    return false;
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    why = failed("eglMakeCurrent(EGL_NO_SURFACE)");
    eglDestroyContext(display, context);
    return false;
  }
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 100 + minor < options.major * 100 + options.minor) {
    why = "context reports OpenGL " + std::to_string(major) + "." + std::to_string(minor);
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context);
    return false;
  }
  auto text = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  made = {context, major, minor, text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION)};
  return true;
}

// What a device is, for messages: its DRM node, or "software".
std::string describe_device(EGLDeviceEXT device) {
  auto query = proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  if (query == nullptr) return "";
  const char* extensions = query(device, EGL_EXTENSIONS);
  if (has_extension(extensions, "EGL_EXT_device_drm")) {
    const char* file = query(device, EGL_DRM_DEVICE_FILE_EXT);
    if (file != nullptr) return std::string(", ") + file;
  }
  if (has_extension(extensions, "EGL_MESA_device_software")) return ", software";
  return "";
}

}  // namespace

EglContext EglContext::create(const ContextOptions& options) {
  std::vector<std::string> attempts;
  EglContext result;
  auto attempt = [&](EGLDisplay display, std::string description) {
    Made made;
    std::string why;
    if (!make_context(display, options, made, why)) {
      attempts.push_back(description + ": " + why);
      return false;
    }
    result.display_ = display;
    result.context_ = made.context;
    result.display_description_ = std::move(description);
    result.renderer_ = std::move(made.renderer);
    result.gl_major_ = made.major;
    result.gl_minor_ = made.minor;
    return true;
  };

  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display = proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (client == nullptr) {
    attempts.push_back("EGL client extensions: " + failed("eglQueryString(EGL_NO_DISPLAY)"));
  } else if (!has_extension(client, "EGL_EXT_platform_base") || get_platform_display == nullptr) {
    attempts.push_back("EGL client lacks EGL_EXT_platform_base");
  } else {
    // 1. Devices.
    auto query_devices = proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    if (!has_extension(client, "EGL_EXT_device_enumeration") || query_devices == nullptr) {
      attempts.push_back("devices: EGL client lacks EGL_EXT_device_enumeration");
    } else if (!has_extension(client, "EGL_EXT_platform_device")) {
      attempts.push_back("devices: EGL client lacks EGL_EXT_platform_device");
    } else {
      EGLint count = 0;
      std::vector<EGLDeviceEXT> devices(16);
      if (!query_devices(EGLint(devices.size()), devices.data(), &count)) {
        attempts.push_back("devices: " + failed("eglQueryDevicesEXT"));
      } else if (count == 0) {
        attempts.push_back("devices: eglQueryDevicesEXT found none");
      }
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (attempt(display, "device " + std::to_string(i) + " (EGL_EXT_platform_device" +
                                 describe_device(devices[i]) + ")"))
          return result;
      }
    }
    // 2. Mesa's surfaceless platform.
    if (!has_extension(client, "EGL_MESA_platform_surfaceless")) {
      attempts.push_back("surfaceless: EGL client lacks EGL_MESA_platform_surfaceless");
    } else {
      EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (attempt(display, "surfaceless (EGL_MESA_platform_surfaceless)")) return result;
    }
  }

  std::string message = "no headless OpenGL " + std::to_string(options.major) + "." +
                        std::to_string(options.minor) + " core context could be made; tried:";
  for (const std::string& a : attempts) message += "\n  - " + a;
  throw RuntimeFailure(message);
}

EglContext::EglContext(EglContext&& other) noexcept
    : display_(std::exchange(other.display_, EGL_NO_DISPLAY)),
      context_(std::exchange(other.context_, EGL_NO_CONTEXT)),
      display_description_(std::move(other.display_description_)),
      renderer_(std::move(other.renderer_)),
      gl_major_(other.gl_major_),
      gl_minor_(other.gl_minor_) {}

EglContext::~EglContext() {
  if (context_ == EGL_NO_CONTEXT) return;
  if (eglGetCurrentContext() == context_)
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
}

void EglContext::make_current() const {
  if (eglGetCurrentContext() == context_) return;
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    throw RuntimeFailure("OpenGL context (" + display_description_ + "): " + failed("eglMakeCurrent"));
}

void EglContext::release() const {
  if (eglGetCurrentContext() == context_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

}  // namespace duo::raster::gl
