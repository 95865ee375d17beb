#include "raster/passes/resolve_pass.h"

#include "raster/gl/framebuffer.h"
#include "raster/shaders/shader_sources.h"

namespace duo::raster {

ImageTargets image_targets(const Resolved& r) {
  ImageTargets targets{r.width,        r.height,       r.beauty.get(),    r.position.get(),
                       r.normal.get(), r.albedo.get(), r.object_id.get(), {},
                       {},             1};
  for (const gl::Texture& t : r.visibility) targets.visibility.push_back(t.get());
  targets.coverage_samples = r.samples;
  return targets;
}

ResolvePass::ResolvePass()
    : program_(
          gl::Program::build("resolve", {shader_stage(GL_VERTEX_SHADER, {{"fullscreen_vs.glsl", glsl::fullscreen_vs}}),
                                         shader_stage(GL_FRAGMENT_SHADER, {{"resolve_fs.glsl", glsl::resolve_fs}})})),
      no_vertices_(gl::create_vertex_array()) {}

Resolved ResolvePass::execute(const GBuffer& gbuffer, const Lighting& lighting, int aa) const {
  using namespace shared;
  Resolved out;
  out.width = gbuffer.width / aa;
  out.height = gbuffer.height / aa;
  out.beauty = gl::create_target_2d(GL_RGBA32F, out.width, out.height);
  out.position = gl::create_target_2d(GL_RGBA32F, out.width, out.height);
  out.normal = gl::create_target_2d(GL_RGBA32F, out.width, out.height);
  out.albedo = gl::create_target_2d(GL_RGBA32F, out.width, out.height);
  out.object_id = gl::create_target_2d(GL_RG32UI, out.width, out.height);
  out.samples = aa * aa;
  std::vector<GLuint> colors(std::size_t(DUO_RESOLVED_VISIBILITY), 0);
  colors[DUO_RESOLVED_BEAUTY] = out.beauty.get();
  colors[DUO_RESOLVED_POSITION] = out.position.get();
  colors[DUO_RESOLVED_NORMAL] = out.normal.get();
  colors[DUO_RESOLVED_ALBEDO] = out.albedo.get();
  colors[DUO_RESOLVED_OBJECT_ID] = out.object_id.get();
  for (std::size_t k = 0; k < lighting.visibility.size(); ++k) {
    out.visibility.push_back(gl::create_target_2d(GL_RGBA32F, out.width, out.height));
    colors.push_back(out.visibility.back().get());
  }
  out.framebuffer = gl::create_framebuffer("resolve", colors, 0);

  program_.set("u_aa", aa);
  program_.set("u_visibility_targets", int(lighting.visibility.size()));

  gl::bind_fullscreen_target(out.framebuffer.get(), out.width, out.height);
  for (int i : {DUO_GBUFFER_POSITION, DUO_GBUFFER_NORMAL, DUO_GBUFFER_ALBEDO, DUO_GBUFFER_OBJECT_ID})
    glBindTextureUnit(GLuint(DUO_UNIT_GBUFFER + i), gbuffer.targets[std::size_t(i)].get());
  glBindTextureUnit(GLuint(DUO_UNIT_RESOLVE_BEAUTY), lighting.beauty.get());
  for (std::size_t k = 0; k < lighting.visibility.size(); ++k)
    glBindTextureUnit(GLuint(DUO_UNIT_RESOLVE_VISIBILITY) + GLuint(k), lighting.visibility[k].get());
  glUseProgram(program_.get());
  glBindVertexArray(no_vertices_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glUseProgram(0);
  for (int unit = 0; unit <= DUO_UNIT_RESOLVE_VISIBILITY + 1; ++unit) glBindTextureUnit(GLuint(unit), 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return out;
}

}  // namespace duo::raster
