#include "raster/passes/gbuffer_pass.h"

#include <cmath>

#include "raster/frustum_fit.h"
#include "raster/gl/framebuffer.h"
#include "raster/shaders/shader_sources.h"

namespace duo::raster {
namespace {

// With reversed depth the only cost of a small near is clipping, so near may
// be as small as far/10⁵ (the remap below keeps ~3e-8/1e-5 relative accuracy
// in its depth row, well inside the fit's 1% margin).
constexpr float kCameraMinNearOverFar = 1e-5f;

}  // namespace

glm::mat4 camera_view_projection(const Camera& camera, const Bounds3& bounds) {
  const CameraFrame frame = camera_frame(camera);
  const float tan_half = std::tan(glm::radians(camera.vfov_deg) * 0.5f);
  // The frustum's corner rays: tan θ = tan(vfov/2)·√(1 + aspect²).
  const float tan_corner = tan_half * std::sqrt(1.0f + camera.aspect() * camera.aspect());
  const float cos_corner = 1.0f / std::sqrt(1.0f + tan_corner * tan_corner);
  const DepthRange depth =
      fit_perspective_depth(camera.position, frame.forward, cos_corner, bounds, kCameraMinNearOverFar);
  // Clip z' = (w − z)/2 takes GL's z ∈ [−w, w] (near → −w) to [w, 0]; x, y and w,
  // and so every pixel's ray, stay those of projection_matrix.
  glm::mat4 reverse(1.0f);
  reverse[2][2] = -0.5f;
  reverse[3][2] = 0.5f;
  return reverse * projection_matrix(camera, depth.near, depth.far) * view_matrix(camera);
}

GBufferPass::GBufferPass()
    : program_(gl::Program::build("gbuffer", {shader_stage(GL_VERTEX_SHADER, {{"gbuffer_vs.glsl", glsl::gbuffer_vs}}),
                                              shader_stage(GL_FRAGMENT_SHADER, {{"gbuffer_fs.glsl", glsl::gbuffer_fs}})})) {}

GBuffer GBufferPass::execute(const GpuScene& scene, const Camera& camera, const Bounds3& bounds, int aa) const {
  using namespace shared;
  GBuffer g;
  // The projection depends only on the aspect ratio, which aa keeps, so a
  // finer frame samples the same film at aa × aa points per pixel.
  g.width = aa * camera.width;
  g.height = aa * camera.height;
  const GLenum formats[DUO_GBUFFER_COUNT] = {GL_RGBA32F, GL_RGBA32F, GL_RGBA32F, GL_RGBA32F, GL_R32UI,
                                             GL_RGBA32F};
  std::vector<GLuint> colors;
  for (int i = 0; i < DUO_GBUFFER_COUNT; ++i) {
    g.targets[std::size_t(i)] = gl::create_target_2d(formats[i], g.width, g.height);
    colors.push_back(g.targets[std::size_t(i)].get());
  }
  g.depth = gl::create_target_2d(GL_DEPTH_COMPONENT32F, g.width, g.height);
  g.framebuffer = gl::create_framebuffer("gbuffer", colors, g.depth.get());

  // State this pass relies on, set in full: passes assume nothing of each other.
  glBindFramebuffer(GL_FRAMEBUFFER, g.framebuffer.get());
  glViewport(0, 0, g.width, g.height);
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);  // reversed: nearer is larger
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);  // scene quads are one-sided surfaces seen from either side
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

  // Background: every attachment 0 (distance 0 marks it), depth at the far end.
  const float zero[4] = {0, 0, 0, 0};
  const GLuint zero_id[4] = {0, 0, 0, 0};
  for (int i = 0; i < DUO_GBUFFER_COUNT; ++i) {
    if (i == DUO_GBUFFER_OBJECT_ID)
      glClearNamedFramebufferuiv(g.framebuffer.get(), GL_COLOR, i, zero_id);
    else
      glClearNamedFramebufferfv(g.framebuffer.get(), GL_COLOR, i, zero);
  }
  const float far_depth = 0.0f;
  glClearNamedFramebufferfv(g.framebuffer.get(), GL_DEPTH, 0, &far_depth);

  program_.set("u_view_projection", camera_view_projection(camera, bounds));
  program_.set("u_camera_position", camera.position);
  glUseProgram(program_.get());
  scene.draw();
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return g;
}

}  // namespace duo::raster
