#pragma once
// Render targets: textures that passes draw into and later passes read with
// texelFetch or sample, and the framebuffer objects that bind them.
#include <string_view>
#include <vector>

#include "raster/gl/object.h"

namespace duo::raster::gl {

// Throws InputError ("<what> WxH exceeds the GL limit of N") when a 2D texture
// of width × height would exceed GL_MAX_TEXTURE_SIZE.
void require_texture_size(std::string_view what, int width, int height);

// The same for a render target, which a pass also draws into with a viewport
// of its size: the limit is the least of GL_MAX_TEXTURE_SIZE,
// GL_MAX_FRAMEBUFFER_WIDTH/HEIGHT and GL_MAX_VIEWPORT_DIMS. (No renderbuffers
// are used, so GL_MAX_RENDERBUFFER_SIZE does not bind.)
void require_render_target_size(std::string_view what, int width, int height);

// A single-level 2D texture with nearest filtering (texelFetch on a texture
// whose default minification filter wants mipmaps would read as incomplete)
// and clamp-to-edge wrapping. internal_format: GL_RGBA32F, GL_R32UI,
// GL_DEPTH_COMPONENT32F, ...
Texture create_target_2d(GLenum internal_format, int width, int height);
// A multisampled render target (GL_TEXTURE_2D_MULTISAMPLE, fixed sample locations).
Texture create_target_2d_multisample(GLenum internal_format, int width, int height, int samples);

// The same for layered targets: GL_TEXTURE_2D_ARRAY (`layers` layers) or
// GL_TEXTURE_CUBE_MAP_ARRAY (`layers` = 6 × cubes, face-major within a cube).
Texture create_target_layers(GLenum target, GLenum internal_format, int size, int layers);

// A framebuffer with `colors` on attachments 0, 1, ... (draw buffers in that
// order; 0 leaves an attachment empty) and an optional depth texture. For a
// layered depth texture, `depth_layer` picks the layer (-1: not layered).
// Throws RuntimeFailure naming `what` when the result is incomplete.
Framebuffer create_framebuffer(std::string_view what, const std::vector<GLuint>& colors, GLuint depth,
                               int depth_layer = -1);

// Binds `framebuffer` at width × height for a fullscreen pass: one triangle
// over every pixel, so depth test, culling, polygon offset, blending and
// scissor are off, whatever an earlier pass left.
void bind_fullscreen_target(GLuint framebuffer, int width, int height);

}  // namespace duo::raster::gl
