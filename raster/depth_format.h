#pragma once
// Depth-buffer formats, shared by the camera's depth (raster/camera_depth.h)
// and the shadow maps (raster/shadow/shadow_options.h).
#include <string>
#include <string_view>
#include <utility>

#include "raster/gl/gl.h"

namespace duo::raster {

enum class DepthFormat { Unorm16, Unorm24, Float32 };

inline constexpr std::pair<std::string_view, DepthFormat> kDepthFormats[] = {
    {"unorm16", DepthFormat::Unorm16}, {"unorm24", DepthFormat::Unorm24}, {"float32", DepthFormat::Float32}};

// GL_DEPTH_COMPONENT16 / 24 / 32F; with a stencil, GL_DEPTH24_STENCIL8 or
// GL_DEPTH32F_STENCIL8 (GL has no 16-bit depth with stencil: unorm16 takes 24).
inline GLenum depth_internal_format(DepthFormat format, bool stencil = false) {
  switch (format) {
    case DepthFormat::Unorm16: return stencil ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT16;
    case DepthFormat::Unorm24: return stencil ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT24;
    case DepthFormat::Float32: break;
  }
  return stencil ? GL_DEPTH32F_STENCIL8 : GL_DEPTH_COMPONENT32F;
}

}  // namespace duo::raster
