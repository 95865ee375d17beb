#include "raster/gl/framebuffer.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "common/util/error.h"
#include "raster/gl/target_cache.h"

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

void require_size(std::string_view what, int width, int height, int max_width, int max_height) {
  if (width <= max_width && height <= max_height) return;
  const std::string limit =
      max_width == max_height ? std::to_string(max_width) : std::to_string(max_width) + "x" + std::to_string(max_height);
  throw InputError(std::string(what) + " " + std::to_string(width) + "x" + std::to_string(height) +
                   " exceeds the GL limit of " + limit);
}

}  // namespace

void require_texture_size(std::string_view what, int width, int height) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  require_size(what, width, height, max_size, max_size);
}

void require_render_target_size(std::string_view what, int width, int height) {
  GLint texture = 0, framebuffer_width = 0, framebuffer_height = 0, viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
  glGetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &framebuffer_width);
  glGetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, &framebuffer_height);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  require_size(what, width, height, std::min({texture, framebuffer_width, viewport[0]}),
               std::min({texture, framebuffer_height, viewport[1]}));
}

Texture create_target_2d(GLenum internal_format, int width, int height) {
  const TargetShape shape{GL_TEXTURE_2D, internal_format, width, height, 1, 1};
  if (const GLuint reused = target_cache::take(shape)) {
    set_target_parameters(reused);  // a pass may have changed the filter it samples with
    return Texture(reused);
  }
  Texture texture = create_texture(GL_TEXTURE_2D);
  target_cache::register_target(texture.get(), shape);
  glTextureStorage2D(texture.get(), 1, internal_format, width, height);
  set_target_parameters(texture.get());
  return texture;
}

Texture create_target_2d_multisample(GLenum internal_format, int width, int height, int samples) {
  const TargetShape shape{GL_TEXTURE_2D_MULTISAMPLE, internal_format, width, height, 1, samples};
  if (const GLuint reused = target_cache::take(shape)) return Texture(reused);
  Texture texture = create_texture(GL_TEXTURE_2D_MULTISAMPLE);
  target_cache::register_target(texture.get(), shape);
  glTextureStorage2DMultisample(texture.get(), samples, internal_format, width, height, GL_TRUE);
  return texture;
}

Texture create_target_layers(GLenum target, GLenum internal_format, int size, int layers) {
  const TargetShape shape{target, internal_format, size, size, layers, 1};
  if (const GLuint reused = target_cache::take(shape)) {
    set_target_parameters(reused);
    return Texture(reused);
  }
  Texture texture = create_texture(target);
  target_cache::register_target(texture.get(), shape);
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

void bind_fullscreen_target(GLuint framebuffer, int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace duo::raster::gl
