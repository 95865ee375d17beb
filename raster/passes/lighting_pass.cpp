#include "raster/passes/lighting_pass.h"

#include <cmath>
#include <string>
#include <vector>

#include "common/scene/environment.h"
#include "common/shading/shading.h"
#include "raster/gl/framebuffer.h"
#include "raster/shaders/shader_sources.h"

namespace duo::raster {
namespace {

// The equirect map as an RGB32F texture, row 0 (v = 0, straight up) at t = 0,
// filtered as environment_radiance does: bilinear, repeat in u, clamp in v, no mipmaps.
gl::Texture upload_equirect(const Image& map) {
  gl::require_texture_size("environment map", map.width(), map.height());
  std::vector<glm::vec3> texels;
  texels.reserve(std::size_t(map.width()) * std::size_t(map.height()));
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) texels.push_back(equirect_texel(map, x, y));
  gl::Texture texture = gl::create_texture(GL_TEXTURE_2D);
  glTextureStorage2D(texture.get(), 1, GL_RGB32F, map.width(), map.height());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(texture.get(), 0, 0, 0, map.width(), map.height(), GL_RGB, GL_FLOAT, texels.data());
  glTextureParameteri(texture.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(texture.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(texture.get(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(texture.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texture;
}

}  // namespace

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
  const Environment& environment = scene.environment;
  program_.set("u_ambient", environment_mean_radiance(environment));
  const int environment_type = environment.type == EnvironmentType::Equirect && environment.equirect
                                   ? DUO_ENVIRONMENT_EQUIRECT
                               : environment.type == EnvironmentType::Sky ? DUO_ENVIRONMENT_SKY
                                                                          : DUO_ENVIRONMENT_CONSTANT;
  program_.set("u_environment_type", environment_type);
  program_.set("u_environment_constant", environment.type == EnvironmentType::Constant ? environment.radiance
                                                                                        : glm::vec3(0.0f));
  program_.set("u_environment_rotation", glm::radians(environment.rotation_deg));
  program_.set("u_environment_scale", environment.scale);
  program_.set("u_sun_direction", environment.sun_direction);
  const CameraFrame frame = camera_frame(scene.camera);
  const float tan_half = std::tan(glm::radians(scene.camera.vfov_deg) * 0.5f);
  program_.set("u_camera_position", scene.camera.position);
  program_.set("u_camera_forward", frame.forward);
  program_.set("u_camera_right", frame.right * (tan_half * scene.camera.aspect()));
  program_.set("u_camera_up", frame.up * tan_half);
  program_.set("u_film_size", glm::vec2(float(gbuffer.width), float(gbuffer.height)));
  const gl::Texture equirect = environment_type == DUO_ENVIRONMENT_EQUIRECT ? upload_equirect(*environment.equirect)
                                                                            : gl::Texture();
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const shading::LightParams light = shading::light_params(scene.lights[i]);
    const std::string l = "u_lights[" + std::to_string(i) + "].";
    program_.set((l + "type").c_str(), light.type);
    program_.set((l + "position").c_str(), light.position);
    program_.set((l + "direction").c_str(), light.direction);
    program_.set((l + "color").c_str(), light.color);
    program_.set((l + "cos_inner").c_str(), light.cos_inner);
    program_.set((l + "cos_outer").c_str(), light.cos_outer);
    program_.set((l + "two_sided").c_str(), light.two_sided);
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
  for (int i : {DUO_GBUFFER_POSITION, DUO_GBUFFER_NORMAL, DUO_GBUFFER_ALBEDO, DUO_GBUFFER_EMISSION, DUO_GBUFFER_SPECULAR})
    glBindTextureUnit(GLuint(DUO_UNIT_GBUFFER + i), gbuffer.targets[std::size_t(i)].get());
  glBindTextureUnit(GLuint(DUO_UNIT_SHADOW_2D), shadows.maps_2d.get());
  glBindTextureUnit(GLuint(DUO_UNIT_SHADOW_CUBE), shadows.cubes.get());
  glBindTextureUnit(GLuint(DUO_UNIT_ENVIRONMENT), equirect.get());
  glUseProgram(program_.get());
  glBindVertexArray(no_vertices_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glUseProgram(0);
  for (int unit = 0; unit <= DUO_UNIT_ENVIRONMENT; ++unit) glBindTextureUnit(GLuint(unit), 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return out;
}

}  // namespace duo::raster
