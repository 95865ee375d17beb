#include "raster/ao/screen_space_ao_pass.h"

#include <cmath>

#include "common/util/error.h"
#include "raster/ao/screen_space_ao_shared.h"
#include "raster/gl/framebuffer.h"
#include "raster/passes/pass_scope.h"
#include "raster/shaders/raster_shared.h"
#include "raster/shaders/shader_sources.h"

namespace duo::raster {
namespace {

gl::Program build(const char* name, gl::SourcePart fragment, bool noise) {
  gl::Stage fs = shader_stage(GL_FRAGMENT_SHADER, {{"screen_space_ao_shared.glsl", glsl::screen_space_ao_shared}});
  if (noise) fs.parts.push_back({"ao_noise.glsl", glsl::ao_noise});
  fs.parts.push_back(fragment);
  return gl::Program::build(name, {shader_stage(GL_VERTEX_SHADER, {{"fullscreen_vs.glsl", glsl::fullscreen_vs}}), fs});
}

// Radians one pixel subtends at the image centre: 2·tan(vfov/2)/height (of the G-buffer).
float pixel_angle(const Camera& camera, int height) {
  return 2.0f * std::tan(glm::radians(camera.vfov_deg) * 0.5f) / float(height);
}

void bind_gbuffer(const GBuffer& g) {
  using namespace shared;
  for (int i : {DUO_GBUFFER_POSITION, DUO_GBUFFER_NORMAL, DUO_GBUFFER_ALBEDO})
    glBindTextureUnit(GLuint(DUO_UNIT_GBUFFER + i), g.targets[std::size_t(i)].get());
}

void unbind_all() {
  using namespace shared;
  for (int i : {DUO_GBUFFER_POSITION, DUO_GBUFFER_NORMAL, DUO_GBUFFER_ALBEDO})
    glBindTextureUnit(GLuint(DUO_UNIT_GBUFFER + i), 0);
  glBindTextureUnit(GLuint(shared::DUO_UNIT_AO_SOURCE), 0);
  glBindVertexArray(0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// Draws `program` over all of `target` (R32F, `width` × `height`: the G-buffer's size, or 1 × 1 to warm up).
void draw_into(const char* what, const gl::Texture& target, int width, int height, const gl::Program& program,
               const gl::VertexArray& no_vertices) {
  const gl::Framebuffer fbo = gl::create_framebuffer(what, {target.get()}, 0);
  gl::bind_fullscreen_target(fbo.get(), width, height);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glUseProgram(program.get());
  glBindVertexArray(no_vertices.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace

ScreenSpaceAoPass::ScreenSpaceAoPass()
    : ssao_(build("ssao", {"ssao_fs.glsl", glsl::ssao_fs}, true)),
      gtao_(build("gtao", {"gtao_fs.glsl", glsl::gtao_fs}, true)),
      blur_(build("ao_blur", {"ao_blur_fs.glsl", glsl::ao_blur_fs}, false)),
      no_vertices_(gl::create_vertex_array()) {}

gl::Texture ScreenSpaceAoPass::estimate(const GBuffer& g, const Camera& camera,
                                        const ScreenSpaceAoOptions& o, int size) const {
  const int width = size > 0 ? size : g.width, height = size > 0 ? size : g.height;
  gl::Texture raw = gl::create_target_2d(GL_R32F, width, height);
  const gl::Program& program = o.gtao ? gtao_ : ssao_;
  program.set("u_camera_position", camera.position);
  program.set("u_radius", o.radius);
  if (o.gtao) {
    const CameraFrame frame = camera_frame(camera);
    program.set("u_camera_forward", frame.forward);
    program.set("u_camera_right", frame.right);
    program.set("u_camera_up", frame.up);
    program.set("u_focal_pixels", 1.0f / pixel_angle(camera, g.height));
    program.set("u_slices", o.slices);
    program.set("u_steps", o.steps_per_side());
    program.set("u_thickness", o.thickness);
    program.set("u_multibounce", o.multibounce ? 1 : 0);
    program.set("u_clamp", o.blur_radius == 0 ? 1 : 0);
  } else {
    program.set("u_view_projection", g.view_projection);
    program.set("u_samples", o.samples);
    program.set("u_pixel_angle", pixel_angle(camera, g.height));
  }
  bind_gbuffer(g);
  draw_into(o.gtao ? "gtao" : "ssao", raw, width, height, program, no_vertices_);
  unbind_all();
  return raw;
}

gl::Texture ScreenSpaceAoPass::blur(const GBuffer& g, const Camera& camera, const ScreenSpaceAoOptions& o,
                                    const gl::Texture& raw, int size) const {
  const int width = size > 0 ? size : g.width, height = size > 0 ? size : g.height;
  gl::Texture half = gl::create_target_2d(GL_R32F, width, height);
  gl::Texture out = gl::create_target_2d(GL_R32F, width, height);
  blur_.set("u_blur_radius", o.blur_radius);
  blur_.set("u_radius", o.radius);
  blur_.set("u_pixel_angle", pixel_angle(camera, g.height));
  bind_gbuffer(g);
  // Horizontal into `half`, vertical into `out`: no draw samples its own target.
  glBindTextureUnit(GLuint(shared::DUO_UNIT_AO_SOURCE), raw.get());
  glProgramUniform2i(blur_.get(), glGetUniformLocation(blur_.get(), "u_axis"), 1, 0);
  blur_.set("u_clamp", 0);
  draw_into("ao_blur", half, width, height, blur_, no_vertices_);
  glBindTextureUnit(GLuint(shared::DUO_UNIT_AO_SOURCE), half.get());
  glProgramUniform2i(blur_.get(), glGetUniformLocation(blur_.get(), "u_axis"), 0, 1);
  blur_.set("u_clamp", 1);
  draw_into("ao_blur", out, width, height, blur_, no_vertices_);
  unbind_all();
  return out;
}

void ScreenSpaceAoPass::warm_up(const GBuffer& gbuffer, const Camera& camera,
                                const ScreenSpaceAoOptions& options) const {
  const gl::Texture raw = estimate(gbuffer, camera, options, 1);
  if (options.blur_radius > 0) blur(gbuffer, camera, options, raw, 1);
  glFinish();
}

gl::Texture ScreenSpaceAoPass::render(gl::ErrorLog& errors, gl::PassTimer& timer, const GBuffer& gbuffer,
                                      const Camera& camera,
                                      const ScreenSpaceAoOptions& options) const {
  gl::Texture raw;
  run_pass(errors, timer, options.gtao ? "gtao" : "ssao",
           [&] { raw = estimate(gbuffer, camera, options); });
  if (options.blur_radius == 0) return raw;
  gl::Texture blurred;
  run_pass(errors, timer, "ao_blur", [&] { blurred = blur(gbuffer, camera, options, raw); });
  return blurred;
}

}  // namespace duo::raster
