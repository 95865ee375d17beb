#include "raster/gl/framebuffer.h"

#include <cstdio>
#include <string>

#include "common/util/error.h"

namespace duo::raster::gl {
namespace {

void set_target_parameters(GLuint texture) {
  glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTextureParameteri(texture, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glTextureParameteri(texture, GL_TEXTURE_MAX_LEVEL, 0);
}

}  // namespace

void require_texture_size(std::string_view what, int width, int height) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (width > max_size || height > max_size)
    throw InputError(std::string(what) + " " + std::to_string(width) + "x" + std::to_string(height) +
                     " exceeds the GL limit of " + std::to_string(max_size));
}

Texture create_target_2d(GLenum internal_format, int width, int height) {
  Texture texture = create_texture(GL_TEXTURE_2D);
  glTextureStorage2D(texture.get(), 1, internal_format, width, height);
  set_target_parameters(texture.get());
  return texture;
}

Texture create_target_layers(GLenum target, GLenum internal_format, int size, int layers) {
  Texture texture = create_texture(target);
  glTextureStorage3D(texture.get(), 1, internal_format, size, size, layers);
  set_target_parameters(texture.get());
  return texture;
}

Framebuffer create_framebuffer(std::string_view what, const std::vector<GLuint>& colors, GLuint depth,
                               int depth_layer) {
  Framebuffer fbo = gl::create_framebuffer();
  std::vector<GLenum> draw_buffers;
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const GLenum attachment = GLenum(GL_COLOR_ATTACHMENT0 + i);
    if (colors[i] != 0) glNamedFramebufferTexture(fbo.get(), attachment, colors[i], 0);
    draw_buffers.push_back(colors[i] != 0 ? attachment : GL_NONE);
  }
  if (draw_buffers.empty()) {
    glNamedFramebufferDrawBuffer(fbo.get(), GL_NONE);  // depth only
    glNamedFramebufferReadBuffer(fbo.get(), GL_NONE);
  } else {
    glNamedFramebufferDrawBuffers(fbo.get(), GLsizei(draw_buffers.size()), draw_buffers.data());
  }
  if (depth != 0) {
    if (depth_layer >= 0)
      glNamedFramebufferTextureLayer(fbo.get(), GL_DEPTH_ATTACHMENT, depth, 0, depth_layer);
    else
      glNamedFramebufferTexture(fbo.get(), GL_DEPTH_ATTACHMENT, depth, 0);
  }
  const GLenum status = glCheckNamedFramebufferStatus(fbo.get(), GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04X", status);
    throw RuntimeFailure("framebuffer '" + std::string(what) + "' is incomplete (status " + code + ")");
  }
  return fbo;
}

}  // namespace duo::raster::gl
