#include "raster/passes/lighting_pass.h"

#include <string>

#include "common/shading/shading.h"
#include "raster/gl/framebuffer.h"
#include "raster/shaders/shader_sources.h"

namespace duo::raster {

LightingPass::LightingPass()
    : program_(gl::Program::build(
          "lighting", {shader_stage(GL_VERTEX_SHADER, {{"fullscreen_vs.glsl", glsl::fullscreen_vs}}),
                       shader_stage(GL_FRAGMENT_SHADER,
                                    {{"shadow_hard.glsl", glsl::shadow_hard}, {"lighting_fs.glsl", glsl::lighting_fs}},
                                    WithShading::Yes)})),
      no_vertices_(gl::create_vertex_array()) {}

Lighting LightingPass::execute(const GBuffer& gbuffer, const ShadowMaps& shadows, const Scene& scene) const {
  using namespace shared;
  Lighting out;
  out.beauty = gl::create_target_2d(GL_RGBA32F, gbuffer.width, gbuffer.height);
  std::vector<GLuint> colors = {out.beauty.get()};
  const std::size_t targets = (scene.lights.size() + DUO_VISIBILITY_PER_TARGET - 1) / DUO_VISIBILITY_PER_TARGET;
  for (std::size_t k = 0; k < targets; ++k) {
    out.visibility.push_back(gl::create_target_2d(GL_RGBA32F, gbuffer.width, gbuffer.height));
    colors.push_back(out.visibility.back().get());
  }
  out.framebuffer = gl::create_framebuffer("lighting", colors, 0);

  program_.set("u_light_count", int(scene.lights.size()));
  program_.set("u_environment", scene.environment.radiance);
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const shading::LightParams light = shading::light_params(scene.lights[i]);
    const std::string l = "u_lights[" + std::to_string(i) + "].";
    program_.set((l + "type").c_str(), light.type);
    program_.set((l + "position").c_str(), light.position);
    program_.set((l + "direction").c_str(), light.direction);
    program_.set((l + "color").c_str(), light.color);
    program_.set((l + "cos_inner").c_str(), light.cos_inner);
    program_.set((l + "cos_outer").c_str(), light.cos_outer);
    const LightView& view = shadows.views[i];
    const std::string s = "u_shadows[" + std::to_string(i) + "].";
    program_.set((s + "kind").c_str(), view.kind);
    program_.set((s + "layer").c_str(), shadows.layers[i]);
    program_.set((s + "view_projection").c_str(), view.view_projection);
    program_.set((s + "near_far").c_str(), glm::vec2(view.depth.near, view.depth.far));
  }

  glBindFramebuffer(GL_FRAMEBUFFER, out.framebuffer.get());
  glViewport(0, 0, gbuffer.width, gbuffer.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  for (int i : {DUO_GBUFFER_POSITION, DUO_GBUFFER_NORMAL, DUO_GBUFFER_ALBEDO, DUO_GBUFFER_EMISSION})
    glBindTextureUnit(GLuint(DUO_UNIT_GBUFFER + i), gbuffer.targets[std::size_t(i)].get());
  glBindTextureUnit(GLuint(DUO_UNIT_SHADOW_2D), shadows.maps_2d.get());
  glBindTextureUnit(GLuint(DUO_UNIT_SHADOW_CUBE), shadows.cubes.get());
  glUseProgram(program_.get());
  glBindVertexArray(no_vertices_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glUseProgram(0);
  for (int unit = 0; unit <= DUO_UNIT_SHADOW_CUBE; ++unit) glBindTextureUnit(GLuint(unit), 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return out;
}

}  // namespace duo::raster
