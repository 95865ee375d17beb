#include "raster/passes/shadow_pass.h"

#include "raster/gl/framebuffer.h"
#include "raster/shaders/raster_shared.h"
#include "raster/shaders/shader_sources.h"

namespace duo::raster {

ShadowMaps allocate_shadow_maps(const std::vector<Light>& lights, const Bounds3& bounds, int resolution) {
  ShadowMaps maps;
  maps.resolution = resolution;
  int count_2d = 0, count_cube = 0;
  for (const Light& light : lights) {
    LightView view = fit_light_view(light, bounds);
    maps.layers.push_back(view.kind == shared::DUO_SHADOW_2D ? count_2d++
                          : view.kind == shared::DUO_SHADOW_CUBE ? count_cube++
                                                                 : -1);
    maps.views.push_back(view);
  }
  if (count_2d > 0)
    maps.maps_2d = gl::create_target_layers(GL_TEXTURE_2D_ARRAY, GL_DEPTH_COMPONENT24, resolution, count_2d);
  if (count_cube > 0)
    maps.cubes = gl::create_target_layers(GL_TEXTURE_CUBE_MAP_ARRAY, GL_DEPTH_COMPONENT24, resolution, 6 * count_cube);
  return maps;
}

ShadowPass::ShadowPass()
    : program_(gl::Program::build("shadow", {shader_stage(GL_VERTEX_SHADER, {{"shadow_vs.glsl", glsl::shadow_vs}}),
                                             shader_stage(GL_FRAGMENT_SHADER, {{"shadow_fs.glsl", glsl::shadow_fs}})})) {}

void ShadowPass::execute(const GpuScene& scene, const ShadowOptions& options, ShadowMaps& maps,
                         std::size_t light) const {
  const LightView& view = maps.views[light];
  if (view.kind == shared::DUO_SHADOW_NONE) return;

  glViewport(0, 0, maps.resolution, maps.resolution);
  glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);  // standard depth: polygon offset pushes away from the light
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);  // every surface casts, whichever way it faces
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(options.polygon_offset_factor, options.polygon_offset_units);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glUseProgram(program_.get());

  // One framebuffer per layer drawn: attaching a layer is cheap next to the draw.
  auto draw_layer = [&](GLuint texture, int layer, const glm::mat4& view_projection) {
    gl::Framebuffer fbo = gl::create_framebuffer("shadow map", {}, texture, layer);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
    const float far_depth = 1.0f;
    glClearNamedFramebufferfv(fbo.get(), GL_DEPTH, 0, &far_depth);
    program_.set("u_light_view_projection", view_projection);
    scene.draw();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  };
  const int layer = maps.layers[light];
  if (view.kind == shared::DUO_SHADOW_2D) {
    draw_layer(maps.maps_2d.get(), layer, view.view_projection);
  } else {
    for (int face = 0; face < 6; ++face) draw_layer(maps.cubes.get(), 6 * layer + face, view.faces[std::size_t(face)]);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glUseProgram(0);
}

}  // namespace duo::raster
