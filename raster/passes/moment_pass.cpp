#include "raster/passes/moment_pass.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "common/util/error.h"
#include "raster/gl/framebuffer.h"
#include "raster/shaders/raster_shared.h"
#include "raster/shaders/shader_sources.h"
#include "raster/shadow/moments.h"

namespace duo::raster {
namespace {

GLenum gl_format(MomentFormat format) {
  switch (format) {
    case MomentFormat::Rg32f: return GL_RG32F;
    case MomentFormat::Rgba32f: return GL_RGBA32F;
    case MomentFormat::Rgba16f: return GL_RGBA16F;
  }
  return GL_RGBA32F;
}

// Rows of a GLM (column-major) matrix.
glm::vec4 row(const glm::mat4& m, int r) { return {m[0][r], m[1][r], m[2][r], m[3][r]}; }
void set_row(glm::mat4& m, int r, glm::vec4 v) {
  for (int c = 0; c < 4; ++c) m[c][r] = v[c];
}

// A framebuffer drawing into level 0 of one layer of `color`, with `depth`.
gl::Framebuffer layer_framebuffer(GLuint color, int layer, GLuint depth) {
  gl::Framebuffer fbo = gl::create_framebuffer();
  glNamedFramebufferTextureLayer(fbo.get(), GL_COLOR_ATTACHMENT0, color, 0, layer);
  if (depth != 0) glNamedFramebufferTexture(fbo.get(), GL_DEPTH_ATTACHMENT, depth, 0);
  glNamedFramebufferDrawBuffer(fbo.get(), GL_COLOR_ATTACHMENT0);
  const GLenum status = glCheckNamedFramebufferStatus(fbo.get(), GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04X", status);
    throw RuntimeFailure(std::string("framebuffer 'moment map' is incomplete (status ") + code + ")");
  }
  return fbo;
}

// State every full-screen or scene draw of this pass relies on, set in full:
// passes assume nothing of each other.
void common_state(int resolution) {
  glViewport(0, 0, resolution, resolution);
  glDisable(GL_CULL_FACE);  // every surface casts, whichever way it faces
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

}  // namespace

glm::mat4 moment_matrix(const glm::mat4& view_projection, DepthRange depth) {
  glm::mat4 m = view_projection;
  const glm::vec4 w = row(view_projection, 3);
  const bool perspective = w.x != 0.0f || w.y != 0.0f || w.z != 0.0f;  // orthographic: w = 1 everywhere
  if (perspective)
    set_row(m, 2, (w - glm::vec4(0, 0, 0, depth.near)) / (depth.far - depth.near));
  else
    set_row(m, 2, 0.5f * row(view_projection, 2) + 0.5f * w);
  return m;
}

std::vector<float> moment_blur_weights(float width) {
  const int radius = std::min(int(width / 2.0f), moments::DUO_MOMENTS_MAX_BLUR_RADIUS);
  if (radius < 1) return {1.0f};
  const float sigma = width / 6.0f;
  std::vector<float> weights(std::size_t(radius) + 1);
  float sum = 0.0f;
  for (int i = 0; i <= radius; ++i) {
    weights[std::size_t(i)] = std::exp(-0.5f * float(i * i) / (sigma * sigma));
    sum += (i == 0 ? 1.0f : 2.0f) * weights[std::size_t(i)];
  }
  for (float& w : weights) w /= sum;  // taps −radius … radius sum to 1: flat regions keep their moments
  return weights;
}

void require_moment_views(const std::vector<Light>& lights, const std::vector<LightView>& views,
                          const ShadowFilterType& filter) {
  for (std::size_t i = 0; i < views.size() && i < lights.size(); ++i)
    if (views[i].kind == shared::DUO_SHADOW_CUBE)
      throw InputError("shadow.filter=" + filter.name +
                       ": point lights are not supported (cube moment maps are not implemented): light '" +
                       lights[i].name + "' needs a cube map (point and area lights, spots wider than " +
                       std::to_string(int(kMaxSpotHalfAngleDeg)) + "°)");
}

MomentMaps allocate_moment_maps(const VsmOptions& options, int resolution, int layers) {
  gl::require_render_target_size("moment map", resolution, resolution);
  GLint max_layers = 0;
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &max_layers);
  if (layers > max_layers)
    throw InputError(std::to_string(layers) + " moment maps exceed the GL limit of " + std::to_string(max_layers) +
                     " array layers");
  MomentMaps maps;
  maps.filter = options.filter;
  maps.resolution = resolution;
  maps.layers = std::max(layers, 1);
  maps.levels = options.mipmaps ? int(std::log2(double(resolution))) + 1 : 1;
  const GLenum format = gl_format(options.format);
  maps.moments = gl::create_texture(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(maps.moments.get(), maps.levels, format, resolution, resolution, maps.layers);
  // Bilinear filtering is half of VSM's point: moments interpolate, depths do not.
  glTextureParameteri(maps.moments.get(), GL_TEXTURE_MIN_FILTER, options.mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTextureParameteri(maps.moments.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(maps.moments.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(maps.moments.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTextureParameteri(maps.moments.get(), GL_TEXTURE_MAX_LEVEL, maps.levels - 1);
  maps.scratch = gl::create_target_layers(GL_TEXTURE_2D_ARRAY, format, resolution, 1);
  maps.depth = gl::create_target_2d(GL_DEPTH_COMPONENT32F, resolution, resolution);
  return maps;
}

MomentPass::MomentPass() : no_vertices_(gl::create_vertex_array()) {}

const gl::Program& MomentPass::render_program(const ShadowFilterType& filter) const {
  auto it = render_programs_.find(filter.name);
  if (it != render_programs_.end()) return it->second;
  gl::Stage fragment = shader_stage(GL_FRAGMENT_SHADER, {{"moments_shared.glsl", glsl::moments_shared},
                                                         {"moment pass", "#define DUO_MOMENT_PASS\n"}});
  for (std::string_view part : filter.glsl) fragment.parts.push_back({filter.name, part});
  fragment.parts.push_back({"moments_fs.glsl", glsl::moments_fs});
  gl::Program program = gl::Program::build(
      "moments (" + filter.name + ")",
      {shader_stage(GL_VERTEX_SHADER, {{"moments_vs.glsl", glsl::moments_vs}}), std::move(fragment)});
  return render_programs_.emplace(filter.name, std::move(program)).first->second;
}

void MomentPass::render(const GpuScene& scene, const LightView& view, const VsmOptions& options, MomentMaps& maps,
                        int layer) const {
  if (view.kind == shared::DUO_SHADOW_CUBE)
    throw InputError("shadow.filter: cube moment maps are not implemented (see require_moment_views)");
  if (view.kind != shared::DUO_SHADOW_2D) return;
  const gl::Framebuffer fbo = layer_framebuffer(maps.moments.get(), layer, maps.depth.get());
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
  common_state(maps.resolution);
  glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);

  // Texels no caster covers hold the moments of the far plane, d = 1: every
  // receiver is in front of them.
  const glm::vec4 far = options.filter->far_moments(options);
  glClearNamedFramebufferfv(fbo.get(), GL_COLOR, 0, &far.x);
  const float far_depth = 1.0f;
  glClearNamedFramebufferfv(fbo.get(), GL_DEPTH, 0, &far_depth);

  const gl::Program& program = render_program(*options.filter);
  program.set("u_light_view_projection", view.view_projection);
  program.set("u_moment_matrix", moment_matrix(view));
  program.set("u_evsm_exponents", options.exponents);
  glUseProgram(program.get());
  scene.draw();
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

const gl::Program& MomentPass::blur_program(const std::vector<float>& weights) const {
  std::string taps = "const int DUO_BLUR_RADIUS = " + std::to_string(weights.size() - 1) +
                     ";\nconst float DUO_BLUR_WEIGHTS[" + std::to_string(weights.size()) + "] = float[](";
  for (std::size_t i = 0; i < weights.size(); ++i) {
    char number[32];
    std::snprintf(number, sizeof number, "%s%.9g", i == 0 ? "" : ", ", double(weights[i]));  // round-trips a float
    taps += number;
  }
  taps += ");\n";
  auto it = blur_programs_.find(taps);
  if (it == blur_programs_.end()) {
    gl::Program program = gl::Program::build(
        "moments blur", {shader_stage(GL_VERTEX_SHADER, {{"fullscreen_vs.glsl", glsl::fullscreen_vs}}),
                         shader_stage(GL_FRAGMENT_SHADER, {{"moments_shared.glsl", glsl::moments_shared},
                                                           {"blur taps", taps},
                                                           {"moments_blur_fs.glsl", glsl::moments_blur_fs}})});
    it = blur_programs_.emplace(taps, std::move(program)).first;
  }
  return it->second;
}

void MomentPass::prepare_blur(const VsmOptions& options) const {
  const std::vector<float> weights = moment_blur_weights(options.blur);
  if (weights.size() >= 2) blur_program(weights);
}

void MomentPass::blur(const VsmOptions& options, MomentMaps& maps, int layer) const {
  const std::vector<float> weights = moment_blur_weights(options.blur);
  if (weights.size() < 2) return;
  const gl::Program& program = blur_program(weights);
  common_state(maps.resolution);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(program.get());
  glBindVertexArray(no_vertices_.get());
  // Horizontal: the layer into the scratch layer; vertical: back. Neither
  // pass samples the texture it draws into.
  auto pass = [&](GLuint source, int source_layer, GLuint target, int target_layer, int horizontal) {
    const gl::Framebuffer fbo = layer_framebuffer(target, target_layer, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
    glBindTextureUnit(GLuint(shared::DUO_UNIT_MOMENT_BLUR), source);
    program.set("u_layer", source_layer);
    program.set("u_horizontal", horizontal);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  };
  pass(maps.moments.get(), layer, maps.scratch.get(), 0, 1);
  pass(maps.scratch.get(), 0, maps.moments.get(), layer, 0);
  glBindTextureUnit(GLuint(shared::DUO_UNIT_MOMENT_BLUR), 0);
  glBindVertexArray(0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void MomentPass::build_mipmaps(MomentMaps& maps) const {
  if (maps.levels > 1) glGenerateTextureMipmap(maps.moments.get());
}

}  // namespace duo::raster
