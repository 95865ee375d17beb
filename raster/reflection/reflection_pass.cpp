#include "raster/reflection/reflection_pass.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "common/scene/environment.h"
#include "common/shading/shading.h"
#include "common/util/error.h"
#include "raster/gl/framebuffer.h"
#include "raster/ibl/dfg_texture.h"
#include "raster/passes/lighting_pass.h"
#include "raster/reflection/reflection_shared.h"
#include "raster/shaders/shader_sources.h"

namespace duo::raster {
namespace {

using namespace reflection_shared;

// The environment uniforms of reflection_environment.glsl.
void set_environment(const gl::Program& program, const Environment& environment) {
  using namespace shared;
  const bool equirect = environment.type == EnvironmentType::Equirect && environment.equirect;
  const int type = equirect ? DUO_ENVIRONMENT_EQUIRECT
                   : environment.type == EnvironmentType::Sky ? DUO_ENVIRONMENT_SKY
                                                              : DUO_ENVIRONMENT_CONSTANT;
  program.set("u_environment_type", type);
  program.set("u_environment_constant",
              environment.type == EnvironmentType::Constant ? environment.radiance : glm::vec3(0.0f));
  program.set("u_environment_rotation", glm::radians(environment.rotation_deg));
  program.set("u_environment_scale", environment.scale);
  program.set("u_sun_direction", environment.sun_direction);
}

// Those uniforms, and the equirect map bound on DUO_UNIT_ENVIRONMENT; the
// returned texture must outlive the draw.
gl::Texture bind_environment(const gl::Program& program, const Environment& environment) {
  using namespace shared;
  set_environment(program, environment);
  const bool equirect = environment.type == EnvironmentType::Equirect && environment.equirect;
  gl::Texture texture = equirect ? upload_equirect(*environment.equirect) : gl::Texture();
  glBindTextureUnit(GLuint(DUO_UNIT_ENVIRONMENT), texture.get());
  return texture;
}

void bind_gbuffer(const GBuffer& gbuffer) {
  using namespace shared;
  for (int i : {DUO_GBUFFER_POSITION, DUO_GBUFFER_NORMAL, DUO_GBUFFER_ALBEDO, DUO_GBUFFER_OBJECT_ID})
    glBindTextureUnit(GLuint(DUO_UNIT_GBUFFER + i), gbuffer.targets[std::size_t(i)].get());
}

void unbind_units() {
  for (int unit = 0; unit <= shared::DUO_UNIT_ENVIRONMENT; ++unit) glBindTextureUnit(GLuint(unit), 0);
  glBindTextureUnit(GLuint(shared::DUO_UNIT_REFLECTION_CUBE), 0);
  glBindTextureUnit(GLuint(shared::DUO_UNIT_DFG), 0);
}

void check_complete(GLuint fbo, const char* what) {
  if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RuntimeFailure(std::string("framebuffer '") + what + "' is incomplete");
}

// GL's perspective remapped to reversed depth (clip z from w at near to 0 at
// far), as CameraDepth's default (raster/camera_depth.h).
glm::mat4 reversed_perspective(float fovy, float aspect, float near, float far) {
  glm::mat4 reverse(1.0f);
  reverse[2][2] = -0.5f;
  reverse[3][2] = 0.5f;
  return reverse * glm::perspectiveRH_NO(fovy, aspect, near, far);
}

// The depth state of the forward draws: reversed, into a float depth buffer cleared to 0.
void forward_state() {
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);  // one-sided quads are seen from either side, mirrored winding too
  glDisable(GL_CLIP_DISTANCE0);
}

struct Face {
  glm::vec3 forward, up;
};
// GL's cube faces +X, −X, +Y, −Y, +Z, −Z, oriented so the face's NDC (x, y)
// are its (sc, tc) (env_cube.h): right = forward × up.
constexpr Face kFaces[6] = {{{1, 0, 0}, {0, -1, 0}}, {{-1, 0, 0}, {0, -1, 0}}, {{0, 1, 0}, {0, 0, 1}},
                            {{0, -1, 0}, {0, 0, -1}}, {{0, 0, 1}, {0, -1, 0}}, {{0, 0, -1}, {0, -1, 0}}};

// The forward program with the texture-map lookups or without (maps_variant).
gl::Program forward_program(bool maps) {
  return gl::Program::build(
      maps ? "reflection forward (texture maps)" : "reflection forward",
      {shader_stage(GL_VERTEX_SHADER, {{"reflection_forward_vs.glsl", glsl::reflection_forward_vs}}),
       shader_stage(GL_FRAGMENT_SHADER,
                    {{"variant configuration", maps_variant(maps)},
                     {"reflection_environment.glsl", glsl::reflection_environment},
                     {"materials.glsl", glsl::materials},
                     {"material_maps.glsl", glsl::material_maps},
                     {"reflection_forward_fs.glsl", glsl::reflection_forward_fs}},
                    WithShading::Yes)});
}

}  // namespace


void require_cube_size(int size) {
  GLint limit = 0;
  glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &limit);
  if (size > limit)
    throw InputError("--set reflection.resolution=" + std::to_string(size) + ": exceeds the GL limit of " +
                     std::to_string(limit) + " (GL_MAX_CUBE_MAP_TEXTURE_SIZE)");
}

gl::Texture upload_cube(const CubeImage& cube) {
  require_cube_size(cube.size);
  gl::Texture texture = gl::create_texture(GL_TEXTURE_CUBE_MAP);
  glTextureStorage2D(texture.get(), 1, GL_RGB32F, cube.size, cube.size);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  for (int face = 0; face < 6; ++face)  // DSA cube maps take the face as the layer
    glTextureSubImage3D(texture.get(), 0, 0, 0, face, cube.size, cube.size, 1, GL_RGB, GL_FLOAT,
                        cube.faces[std::size_t(face)].data());
  glTextureParameteri(texture.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(texture.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  return texture;
}

ReflectionPass::ReflectionPass() : no_vertices_(gl::create_vertex_array()) {
  const gl::SourcePart shared_part{"reflection_shared.glsl", glsl::reflection_shared};
  const gl::SourcePart environment{"reflection_environment.glsl", glsl::reflection_environment};
  const gl::Stage fullscreen = shader_stage(GL_VERTEX_SHADER, {{"fullscreen_vs.glsl", glsl::fullscreen_vs}});
  apply_ = gl::Program::build(
      "reflection apply",
      {fullscreen, shader_stage(GL_FRAGMENT_SHADER,
                                {shared_part, environment, {"reflection_apply_fs.glsl", glsl::reflection_apply_fs}},
                                WithShading::Yes)});
  forward_ = forward_program(false);
  sky_ = gl::Program::build(
      "reflection sky",
      {fullscreen, shader_stage(GL_FRAGMENT_SHADER, {environment, {"reflection_sky_fs.glsl", glsl::reflection_sky_fs}},
                                WithShading::Yes)});
}

Reflection ReflectionPass::begin(const GBuffer& gbuffer) const {
  Reflection r;
  r.width = gbuffer.width;
  r.height = gbuffer.height;
  r.radiance = gl::create_target_2d(GL_RGBA32F, r.width, r.height);
  r.depth_stencil = gl::create_target_2d(GL_DEPTH32F_STENCIL8, r.width, r.height);
  r.framebuffer = gl::create_framebuffer();
  glNamedFramebufferTexture(r.framebuffer.get(), GL_COLOR_ATTACHMENT0, r.radiance.get(), 0);
  glNamedFramebufferTexture(r.framebuffer.get(), GL_DEPTH_STENCIL_ATTACHMENT, r.depth_stencil.get(), 0);
  glNamedFramebufferDrawBuffer(r.framebuffer.get(), GL_COLOR_ATTACHMENT0);
  check_complete(r.framebuffer.get(), "reflection");
  glDisable(GL_STENCIL_TEST);  // passes assume nothing of each other; only planar() turns it on
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  const float zero[4] = {0, 0, 0, 0};
  glClearNamedFramebufferfv(r.framebuffer.get(), GL_COLOR, 0, zero);
  return r;
}

void ReflectionPass::apply_environment(const GBuffer& gbuffer, const Scene& scene, Reflection& out,
                                       std::uint32_t object_id) const {
  gl::bind_fullscreen_target(out.framebuffer.get(), out.width, out.height);
  bind_gbuffer(gbuffer);
  const gl::Texture equirect = bind_environment(apply_, scene.environment);
  apply_.set("u_mode", DUO_REFLECTION_ENVIRONMENT);
  apply_.set("u_object", unsigned(object_id));
  apply_.set("u_camera_position", scene.camera.position);
  apply_.set("u_parallax", 0);
  draw_apply();
}

void ReflectionPass::draw_apply() const {
  glUseProgram(apply_.get());
  glBindVertexArray(no_vertices_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glUseProgram(0);
  unbind_units();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void ReflectionPass::apply_cube(const GBuffer& gbuffer, const Scene& scene, const CubeLookup& cube, Reflection& out,
                                std::uint32_t object_id) const {
  gl::bind_fullscreen_target(out.framebuffer.get(), out.width, out.height);
  bind_gbuffer(gbuffer);
  glBindTextureUnit(GLuint(shared::DUO_UNIT_REFLECTION_CUBE), cube.cube);
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // bilinear taps at face edges blend across the seam
  apply_.set("u_mode", DUO_REFLECTION_CUBE);
  apply_.set("u_object", unsigned(object_id));
  apply_.set("u_camera_position", scene.camera.position);
  apply_.set("u_parallax", cube.parallax_box ? 1 : 0);
  apply_.set("u_probe", cube.probe);
  apply_.set("u_box_min", cube.parallax_box ? cube.parallax_box->min : glm::vec3(0.0f));
  apply_.set("u_box_max", cube.parallax_box ? cube.parallax_box->max : glm::vec3(0.0f));
  draw_apply();
}

const gl::Program& ReflectionPass::forward(const GpuScene& gpu) const {
  if (!gpu.maps().any()) return forward_;
  if (!forward_mapped_.get()) forward_mapped_ = forward_program(true);
  return forward_mapped_;
}

void ReflectionPass::set_shading(const Scene& scene, const gl::Program& program) const {
  program.set("u_light_count", int(scene.lights.size()));
  program.set("u_ambient", environment_mean_radiance(scene.environment));
  set_light_uniforms(program, scene.lights);
  if (scene.has_material(MaterialType::MetallicRoughness)) {  // the DFG table, uploaded on first use
    if (!dfg_) dfg_ = upload_dfg_table();
    glBindTextureUnit(GLuint(shared::DUO_UNIT_DFG), dfg_.get());
  }
}

gl::Texture ReflectionPass::capture_cube(const GpuScene& gpu, const Scene& scene, glm::vec3 probe, int size,
                                         std::uint32_t own_object) const {
  const gl::Program& scene_program = forward(gpu);
  require_cube_size(size);
  gl::Texture cube = gl::create_texture(GL_TEXTURE_CUBE_MAP);
  glTextureStorage2D(cube.get(), 1, GL_RGBA32F, size, size);
  glTextureParameteri(cube.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(cube.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl::Texture depth = gl::create_target_2d(GL_DEPTH_COMPONENT32F, size, size);
  // Far reaches the scene's farthest corner from the probe; reversed float depth makes a tiny near cheap.
  const Bounds3 bounds = scene.bounds();
  float far = 1e-3f;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 corner((c & 1) ? bounds.max.x : bounds.min.x, (c & 2) ? bounds.max.y : bounds.min.y,
                           (c & 4) ? bounds.max.z : bounds.min.z);
    if (!bounds.empty()) far = std::max(far, 1.01f * glm::length(corner - probe));
  }
  const glm::mat4 projection = reversed_perspective(glm::radians(90.0f), 1.0f, far * 1e-5f, far);
  const gl::Texture equirect = bind_environment(sky_, scene.environment);
  set_environment(scene_program, scene.environment);  // the same map stays bound for the mirrors' lookups
  set_shading(scene, scene_program);
  scene_program.set("u_own_object", own_object);
  scene_program.set("u_mirror", glm::mat4(1.0f));
  scene_program.set("u_clip_plane", glm::vec4(0, 0, 0, 1));
  scene_program.set("u_eye", probe);
  scene_program.set("u_tint", glm::vec3(1.0f));
  sky_.set("u_size", glm::vec2(float(size)));
  for (int face = 0; face < 6; ++face) {
    const Face& f = kFaces[face];
    gl::Framebuffer fbo = gl::create_framebuffer();
    glNamedFramebufferTextureLayer(fbo.get(), GL_COLOR_ATTACHMENT0, cube.get(), 0, face);
    glNamedFramebufferTexture(fbo.get(), GL_DEPTH_ATTACHMENT, depth.get(), 0);
    glNamedFramebufferDrawBuffer(fbo.get(), GL_COLOR_ATTACHMENT0);
    check_complete(fbo.get(), "reflection cube face");
    const float far_depth = 0.0f;
    glClearNamedFramebufferfv(fbo.get(), GL_DEPTH, 0, &far_depth);
    // The environment beneath, then the scene over it.
    gl::bind_fullscreen_target(fbo.get(), size, size);
    sky_.set("u_face_forward", f.forward);
    sky_.set("u_face_right", glm::cross(f.forward, f.up));
    sky_.set("u_face_up", f.up);
    glUseProgram(sky_.get());
    glBindVertexArray(no_vertices_.get());  // the scene's draw binds its own
    glDrawArrays(GL_TRIANGLES, 0, 3);
    if (gpu.empty()) continue;
    forward_state();
    scene_program.set("u_view_projection", projection * glm::lookAt(probe, probe + f.forward, f.up));
    glUseProgram(scene_program.get());
    gpu.draw_with_maps(scene_program);
  }
  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_DEPTH_TEST);
  unbind_units();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return cube;
}

void ReflectionPass::planar(const GpuScene& gpu, const GBuffer& gbuffer, const Scene& scene, const Mirror& mirror,
                            Reflection& out) const {
  const gl::Program& scene_program = forward(gpu);
  // The plane faces the camera, so the clip keeps what lies in front of the mirror.
  glm::vec4 plane = mirror.plane;
  if (glm::dot(glm::vec3(plane), scene.camera.position) + plane.w < 0.0f) plane = -plane;
  const glm::mat4 reflect = mirror_matrix(plane);
  // Near and far fitted to the scene and its mirror image (what the reflected view sees).
  Bounds3 bounds = scene.bounds();
  const Bounds3 original = bounds;
  for (int c = 0; c < 8 && !original.empty(); ++c) {
    const glm::vec4 corner((c & 1) ? original.max.x : original.min.x, (c & 2) ? original.max.y : original.min.y,
                           (c & 4) ? original.max.z : original.min.z, 1.0f);
    bounds.extend(glm::vec3(reflect * corner));
  }
  // The mirrored view's own depth: reversed float32 (CameraDepth's default), whatever the G-buffer's.
  const glm::mat4 view_projection = CameraDepth{}.view_projection(scene.camera, bounds);

  const float far_depth = 0.0f;
  glClearNamedFramebufferfi(out.framebuffer.get(), GL_DEPTH_STENCIL, 0, far_depth, 0);
  // 1. The mirror's pixels: the environment along the reflected ray (what a
  //    reflected ray that hits nothing sees), each marked 1 in the stencil.
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0xFF);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  apply_environment(gbuffer, scene, out, mirror.object_id);
  // 2. The scene mirrored about the plane, only where the stencil is 1.
  glStencilMask(0x00);
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  if (!gpu.empty()) {
    glBindFramebuffer(GL_FRAMEBUFFER, out.framebuffer.get());
    glViewport(0, 0, out.width, out.height);
    forward_state();
    glEnable(GL_CLIP_DISTANCE0);
    const gl::Texture equirect = bind_environment(scene_program, scene.environment);  // other mirrors' lookups
    set_shading(scene, scene_program);
    scene_program.set("u_own_object", mirror.object_id);
    scene_program.set("u_view_projection", view_projection);
    scene_program.set("u_mirror", reflect);
    scene_program.set("u_clip_plane", plane);
    scene_program.set("u_eye", glm::vec3(reflect * glm::vec4(scene.camera.position, 1.0f)));
    scene_program.set("u_tint", mirror.reflectance);
    glUseProgram(scene_program.get());
    gpu.draw_with_maps(scene_program);
    glUseProgram(0);
    glDisable(GL_CLIP_DISTANCE0);
    glDisable(GL_DEPTH_TEST);
    unbind_units();
  }
  glStencilMask(0xFF);
  glDisable(GL_STENCIL_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace duo::raster
