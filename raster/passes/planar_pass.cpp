#include "raster/passes/planar_pass.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/util/error.h"
#include "raster/gl/framebuffer.h"
#include "raster/shaders/shader_sources.h"

namespace duo::raster {
namespace {

constexpr int kMarkReceiver = 0, kMarkOthers = 1, kShadow = 2;  // planar_fs.glsl's u_mode

struct MeshPlane {
  bool planar = false;
  float area = 0.0f;
  glm::vec4 plane{0.0f};
};

MeshPlane mesh_plane(const TriangleMesh& mesh, float tolerance) {
  MeshPlane out;
  glm::dvec3 normal(0.0), centroid(0.0);
  double area = 0.0;
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
    const glm::dvec3 cross = glm::cross(b - a, c - a);
    const double triangle = 0.5 * glm::length(cross);
    normal += cross;  // area-weighted (twice)
    centroid += triangle * (a + b + c) / 3.0;
    area += triangle;
  }
  if (!(area > 0.0) || !(glm::length(normal) > 0.0)) return out;
  const glm::vec3 n = glm::vec3(glm::normalize(normal));
  const glm::vec3 p = glm::vec3(centroid / area);
  out.area = float(area);
  out.plane = glm::vec4(n, -glm::dot(n, p));
  out.planar = std::all_of(mesh.positions.begin(), mesh.positions.end(), [&](const glm::vec3& v) {
    return std::abs(glm::dot(n, v) + out.plane.w) <= tolerance;
  });
  return out;
}

void check_framebuffer(GLuint fbo) {
  const GLenum status = glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04X", status);
    throw RuntimeFailure(std::string("framebuffer 'planar shadows' is incomplete (status ") + code + ")");
  }
}

}  // namespace

PlanarReceiver find_planar_receiver(const Scene& scene, const std::string& name) {
  const Bounds3 bounds = scene.bounds();
  const float tolerance = 1e-4f * std::max(glm::length(bounds.max - bounds.min), 1e-6f);
  PlanarReceiver best;
  float best_area = -1.0f;
  for (const TriangleMesh& mesh : scene.meshes) {
    if (!name.empty() && mesh.name != name) continue;
    const MeshPlane plane = mesh_plane(mesh, tolerance);
    if (!name.empty() && !plane.planar)
      throw InputError("--set shadow.planar_receiver=" + name + ": mesh '" + name +
                       "' is not planar (planar projected shadows need a flat receiver)");
    if (plane.planar && plane.area > best_area) {
      best_area = plane.area;
      best = {mesh.object_id, mesh.name, plane.plane};
    }
  }
  if (best.object_id != 0) return best;
  if (!name.empty()) throw InputError("--set shadow.planar_receiver=" + name + ": the scene has no shape or mesh called '" + name + "'");
  throw InputError("shadow.technique=planar: the scene has no planar mesh to receive the shadows (name one with "
                   "--set shadow.planar_receiver=...)");
}

bool planar_projection(const Light& light, glm::vec4 plane, glm::mat4& projection, glm::vec4& oriented_plane) {
  glm::vec4 l(-light.direction, 0.0f);  // the light, homogeneous: towards it (directional as initialised)
  switch (light.type) {
    case LightType::Directional: break;
    case LightType::Area:  // its centroid
    case LightType::Spot:
    case LightType::Point: l = glm::vec4(light.position, 1.0f); break;
  }
  float pl = glm::dot(plane, l);
  if (pl < 0.0f) {  // orient n towards the light
    plane = -plane;
    pl = -pl;
  }
  if (!(pl > 0.0f)) return false;  // the light lies in the plane: no caster projects onto it
  oriented_plane = plane;
  // M = (P·L) I − L Pᵀ; GLM is column-major: M[c][r] = (P·L)δ_rc − L_r P_c.
  projection = glm::mat4(pl) - glm::outerProduct(l, plane);
  return true;
}

PlanarPass::PlanarPass()
    : program_(gl::Program::build("planar shadows",
                                  {shader_stage(GL_VERTEX_SHADER, {{"planar_vs.glsl", glsl::planar_vs}}),
                                   shader_stage(GL_FRAGMENT_SHADER, {{"planar_fs.glsl", glsl::planar_fs}})})) {}

PlanarMasks PlanarPass::prepare(const GpuScene& gpu, const GBuffer& gbuffer, const PlanarReceiver& receiver,
                                int lights) const {
  const int width = gbuffer.width, height = gbuffer.height;
  const CameraDepth& depth = gbuffer.camera_depth;
  PlanarMasks m;
  m.width = width;
  m.height = height;
  m.camera_depth = depth;
  m.view_projection = gbuffer.view_projection;
  m.layers = std::max(lights, 1);
  m.masks = gl::create_texture(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(m.masks.get(), 1, GL_R8, width, height, m.layers);
  glTextureParameteri(m.masks.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(m.masks.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  m.depth_stencil = gl::create_target_2d(depth.internal_format(true), width, height);
  const float one[4] = {1, 1, 1, 1};
  for (int i = 0; i < m.layers; ++i) glClearTexSubImage(m.masks.get(), 0, 0, 0, i, width, height, 1, GL_RGBA, GL_FLOAT, one);
  if (gpu.empty()) return m;

  gl::Framebuffer fbo = gl::create_framebuffer();
  glNamedFramebufferTexture(fbo.get(), GL_DEPTH_STENCIL_ATTACHMENT, m.depth_stencil.get(), 0);
  glNamedFramebufferDrawBuffer(fbo.get(), GL_NONE);
  check_framebuffer(fbo.get());
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
  glViewport(0, 0, width, height);
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);  // the G-buffer's depth
  glDisable(GL_CULL_FACE);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CLIP_DISTANCE0);
  glDisable(GL_CLIP_DISTANCE1);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(depth.nearer());
  glDepthMask(GL_TRUE);
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0xFF);
  glClearNamedFramebufferfi(fbo.get(), GL_DEPTH_STENCIL, 0, depth.far_value(), 0);
  program_.set("u_view_projection", m.view_projection);
  program_.set("u_receiver", unsigned(receiver.object_id));
  glUseProgram(program_.get());
  // The receiver marks its pixels 0xFF (one bit per light), then every
  // nearer surface of another mesh puts 0 back.
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glStencilFunc(GL_ALWAYS, 0xFF, 0xFF);
  program_.set("u_mode", kMarkReceiver);
  gpu.draw();
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  program_.set("u_mode", kMarkOthers);
  gpu.draw();
  glUseProgram(0);
  glDisable(GL_STENCIL_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return m;
}

void PlanarPass::execute(const GpuScene& gpu, const PlanarReceiver& receiver, const Light& light, int i,
                         PlanarMasks& masks) const {
  glm::mat4 projection;
  glm::vec4 plane;
  if (gpu.empty() || !planar_projection(light, receiver.plane, projection, plane)) return;
  gl::Framebuffer fbo = gl::create_framebuffer();
  glNamedFramebufferTextureLayer(fbo.get(), GL_COLOR_ATTACHMENT0, masks.masks.get(), 0, i);
  glNamedFramebufferTexture(fbo.get(), GL_DEPTH_STENCIL_ATTACHMENT, masks.depth_stencil.get(), 0);
  glNamedFramebufferDrawBuffer(fbo.get(), GL_COLOR_ATTACHMENT0);
  check_framebuffer(fbo.get());
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
  glViewport(0, 0, masks.width, masks.height);
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_CLIP_DISTANCE0);
  glEnable(GL_CLIP_DISTANCE1);
  // The flattened casters lie in the receiver's plane: pulled towards the
  // camera by 1 slope and 4 depth steps, and compared nearer-or-equal, they
  // pass where the receiver is the visible surface.
  const CameraDepth& depth = masks.camera_depth;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(depth.nearer_or_equal());
  glDepthMask(GL_FALSE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(depth.towards_camera() * 1.0f, depth.towards_camera() * 4.0f);
  // Stencil: bit i set (a receiver pixel not yet shadowed for this light);
  // a passing fragment clears it, so the pixel is written once.
  const GLuint bit = 1u << unsigned(i);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, GLint(bit), bit);
  glStencilMask(bit);
  glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
  program_.set("u_view_projection", masks.view_projection);
  program_.set("u_projection", projection);
  program_.set("u_plane", plane);
  program_.set("u_receiver", unsigned(receiver.object_id));
  program_.set("u_mode", kShadow);
  glUseProgram(program_.get());
  gpu.draw();
  glUseProgram(0);
  glDisable(GL_STENCIL_TEST);
  glStencilMask(0xFF);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_CLIP_DISTANCE0);
  glDisable(GL_CLIP_DISTANCE1);
  glDepthMask(GL_TRUE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace duo::raster
