#include "raster/passes/gbuffer_pass.h"

#include <utility>

#include "common/util/error.h"
#include "raster/gl/framebuffer.h"
#include "raster/shaders/shader_sources.h"

namespace duo::raster {
namespace {

// The G-buffer program, with the texture-map lookups or without (maps_variant).
gl::Program gbuffer_program(bool maps) {
  return gl::Program::build(maps ? "gbuffer (texture maps)" : "gbuffer",
                            {shader_stage(GL_VERTEX_SHADER, {{"gbuffer_vs.glsl", glsl::gbuffer_vs}}),
                             shader_stage(GL_FRAGMENT_SHADER,
                                          {{"variant configuration", maps_variant(maps)},
                                           {"materials.glsl", glsl::materials},
                                           {"material_maps.glsl", glsl::material_maps},
                                           {"gbuffer_outputs.glsl", glsl::gbuffer_outputs},
                                           {"gbuffer_fs.glsl", glsl::gbuffer_fs}},
                                          WithShading::Yes)});
}

}  // namespace

GBufferPass::GBufferPass()
    : program_(gbuffer_program(false)),
      unpack_program_(gl::Program::build(
          "gbuffer unpack", {shader_stage(GL_VERTEX_SHADER, {{"fullscreen_vs.glsl", glsl::fullscreen_vs}}),
                             shader_stage(GL_FRAGMENT_SHADER, {{"gbuffer_outputs.glsl", glsl::gbuffer_outputs},
                                                {"gbuffer_unpack_fs.glsl", glsl::gbuffer_unpack_fs}})})),
      no_vertices_(gl::create_vertex_array()) {}

const gl::Program& GBufferPass::mapped_program() const {
  if (!mapped_program_.get()) mapped_program_ = gbuffer_program(true);
  return mapped_program_;
}

const std::array<GLenum, shared::DUO_GBUFFER_COUNT>& gbuffer_formats() {
  static constexpr std::array<GLenum, shared::DUO_GBUFFER_COUNT> formats = {GL_RGBA32F, GL_RGBA32F, GL_RGBA32F,
                                                                           GL_RG32UI};
  return formats;
}

namespace {

// The G-buffer's formats take `samples` samples: float colour, depth and the
// integer object id each have their own GL limit (queried, never assumed).
void require_sample_limits(int samples) {
  for (const auto& [limit, name] : {std::pair{GL_MAX_COLOR_TEXTURE_SAMPLES, "GL_MAX_COLOR_TEXTURE_SAMPLES"},
                                    std::pair{GL_MAX_DEPTH_TEXTURE_SAMPLES, "GL_MAX_DEPTH_TEXTURE_SAMPLES"},
                                    std::pair{GL_MAX_INTEGER_SAMPLES, "GL_MAX_INTEGER_SAMPLES"}}) {
    GLint value = 0;
    glGetIntegerv(limit, &value);
    if (value < samples)
      throw InputError("--set msaa=" + std::to_string(samples) + ": the GL driver's " + name + " is " +
                       std::to_string(value));
  }
}

// Targets of width × height, multisampled when samples > 1; the ids target
// RGBA32UI when `surface_words` (metallic, roughness or emission per texel,
// raster_shared.glsl's DUO_GBUFFER_OBJECT_ID), else RG32UI.
GBuffer create_targets(int width, int height, int samples, const CameraDepth& depth, bool surface_words) {
  using namespace shared;
  if (samples > 1) require_sample_limits(samples);
  GBuffer g;
  g.width = width;
  g.height = height;
  auto target = [&](GLenum format) {
    return samples > 1 ? gl::create_target_2d_multisample(format, width, height, samples)
                       : gl::create_target_2d(format, width, height);
  };
  std::vector<GLuint> colors;
  for (int i = 0; i < DUO_GBUFFER_COUNT; ++i) {
    const bool wide = i == DUO_GBUFFER_OBJECT_ID && surface_words;
    g.targets[std::size_t(i)] = target(wide ? GLenum(GL_RGBA32UI) : gbuffer_formats()[std::size_t(i)]);
    colors.push_back(g.targets[std::size_t(i)].get());
  }
  g.depth = target(depth.internal_format());
  g.camera_depth = depth;
  g.framebuffer = gl::create_framebuffer(samples > 1 ? "gbuffer (multisampled)" : "gbuffer", colors, g.depth.get());
  return g;
}

}  // namespace

GBuffer GBufferPass::execute(const GpuScene& scene, const Camera& camera, const Bounds3& bounds,
                             const SupersamplingOptions& supersampling, const CameraDepth& depth) const {
  using namespace shared;
  // The projection depends only on the aspect ratio, which aa keeps, so a
  // finer frame samples the same film at aa × aa points per pixel.
  const bool msaa = supersampling.msaa > 1;
  const int scale = msaa ? 1 : supersampling.aa;
  GBuffer g = create_targets(scale * camera.width, scale * camera.height, supersampling.msaa, depth,
                             scene.surface_words());
  g.view_projection = depth.view_projection(camera, bounds);

  // State this pass relies on, set in full: passes assume nothing of each other.
  glBindFramebuffer(GL_FRAMEBUFFER, g.framebuffer.get());
  glViewport(0, 0, g.width, g.height);
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(depth.nearer());
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);  // scene quads are one-sided surfaces seen from either side
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (msaa) glEnable(GL_MULTISAMPLE);

  // Background: every attachment 0 (distance 0 marks it), depth at the far end.
  const float zero[4] = {0, 0, 0, 0};
  const GLuint zero_id[4] = {0, 0, 0, 0};
  for (int i = 0; i < DUO_GBUFFER_COUNT; ++i) {
    if (i == DUO_GBUFFER_OBJECT_ID)
      glClearNamedFramebufferuiv(g.framebuffer.get(), GL_COLOR, i, zero_id);
    else
      glClearNamedFramebufferfv(g.framebuffer.get(), GL_COLOR, i, zero);
  }
  const float far_depth = depth.far_value();
  glClearNamedFramebufferfv(g.framebuffer.get(), GL_DEPTH, 0, &far_depth);

  const gl::Program& program = scene.maps().any() ? mapped_program() : program_;
  program.set("u_view_projection", g.view_projection);
  program.set("u_camera_position", camera.position);
  glUseProgram(program.get());
  scene.draw_with_maps(program);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!msaa) return g;
  GBuffer out = create_targets(2 * camera.width, 2 * camera.height, 1, depth, scene.surface_words());
  out.view_projection = g.view_projection;
  unpack(g, out);
  return out;
}

void GBufferPass::unpack(const GBuffer& multisampled, GBuffer& out) const {
  using namespace shared;
  // Which sample lies in which quadrant of the pixel: cell cy·2 + cx, cy = 1 the upper half.
  std::array<int, 4> cell_sample = {-1, -1, -1, -1};
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled.framebuffer.get());
  std::string positions;
  for (int s = 0; s < 4; ++s) {
    GLfloat p[2] = {0.5f, 0.5f};
    glGetMultisamplefv(GL_SAMPLE_POSITION, GLuint(s), p);
    positions += (s ? " " : "") + std::string("(") + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ")";
    const int cell = (p[1] >= 0.5f ? 2 : 0) + (p[0] >= 0.5f ? 1 : 0);
    if (cell_sample[std::size_t(cell)] >= 0)
      throw RuntimeFailure("--set msaa=4: the driver's sample positions " + positions +
                           " put two samples in one quadrant of the pixel; the 2x2 unpack needs one in each");
    cell_sample[std::size_t(cell)] = s;
  }
  out.sample_positions = positions;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  gl::bind_fullscreen_target(out.framebuffer.get(), out.width, out.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);  // every texel takes its sample's depth
  glDepthMask(GL_TRUE);
  for (int i = 0; i < DUO_GBUFFER_COUNT; ++i)
    glBindTextureUnit(GLuint(DUO_UNIT_GBUFFER + i), multisampled.targets[std::size_t(i)].get());
  glBindTextureUnit(GLuint(DUO_UNIT_GBUFFER + DUO_GBUFFER_COUNT), multisampled.depth.get());
  for (int c = 0; c < 4; ++c)
    unpack_program_.set(("u_cell_sample[" + std::to_string(c) + "]").c_str(), cell_sample[std::size_t(c)]);
  glUseProgram(unpack_program_.get());
  glBindVertexArray(no_vertices_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glUseProgram(0);
  for (int i = 0; i <= DUO_GBUFFER_COUNT; ++i) glBindTextureUnit(GLuint(DUO_UNIT_GBUFFER + i), 0);
  glDisable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace duo::raster
