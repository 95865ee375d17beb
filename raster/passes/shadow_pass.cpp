#include "raster/passes/shadow_pass.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include <EGL/egl.h>

#include "common/util/error.h"
#include "raster/gl/framebuffer.h"
#include "raster/shaders/raster_shared.h"
#include "raster/shaders/shader_sources.h"
#include "raster/shaders/shadow_shared.h"

namespace duo::raster {
namespace {

// Bytes a texel takes: 24-bit depth is stored in 32 bits by every driver we know.
double texel_bytes(DepthFormat format) { return format == DepthFormat::Unorm16 ? 2.0 : 4.0; }

int shader_format(DepthFormat format) {
  switch (format) {
    case DepthFormat::Unorm16: return shadow_shared::DUO_SHADOW_DEPTH_UNORM16;
    case DepthFormat::Unorm24: return shadow_shared::DUO_SHADOW_DEPTH_UNORM24;
    case DepthFormat::Float32: break;
  }
  return shadow_shared::DUO_SHADOW_DEPTH_FLOAT32;
}

GLint gl_limit(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  return value;
}

[[noreturn]] void refuse(int resolution, const std::string& why) {
  throw InputError("--set shadow.resolution=" + std::to_string(resolution) + ": " + why);
}

bool has_gl_extension(std::string_view name) {
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
    if (e && name == e) return true;
  }
  return false;
}

// glPolygonOffsetClamp (GL 4.6) or its ARB/EXT forms, looked up at run time:
// the context is 4.5, and libOpenGL need not export 4.6 entry points.
PFNGLPOLYGONOFFSETCLAMPPROC find_polygon_offset_clamp() {
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  const char* name = nullptr;
  if (major > 4 || (major == 4 && minor >= 6) || has_gl_extension("GL_ARB_polygon_offset_clamp"))
    name = "glPolygonOffsetClamp";
  else if (has_gl_extension("GL_EXT_polygon_offset_clamp"))
    name = "glPolygonOffsetClampEXT";
  if (!name) return nullptr;
  return reinterpret_cast<PFNGLPOLYGONOFFSETCLAMPPROC>(eglGetProcAddress(name));
}

// The slope bias's cap for this map, in depth-range units (0: none). A cap in
// texels becomes that many texels of depth along an orthographic map's axis;
// perspective maps are left uncapped by it (shadow_options.h).
float slope_clamp(const ShadowOptions& options, const LightView& view) {
  const BiasLength& c = options.slope_bias_clamp;
  if (!options.slope_clamped()) return 0.0f;
  if (c.unit == BiasLength::Unit::DepthRange) return c.value;
  if (view.perspective) return 0.0f;
  const float texel = std::max(view.extent.x, view.extent.y) / float(options.resolution);
  return c.value * texel / (view.depth.far - view.depth.near);
}

// shadow_vs.glsl's caster-side constant and normal offsets (shadow.bias_side=caster).
void set_caster_bias(const gl::Program& program, const ShadowOptions& options, const LightView& view) {
  const bool on = !options.receiver_moves() && (options.bias.constant || options.bias.normal_offset);
  program.set("u_caster_bias", on);
  if (!on) return;
  const bool texels = options.constant_bias.unit == BiasLength::Unit::Texels;
  const float constant = options.bias.constant ? options.constant_bias.value : 0.0f;
  program.set("u_caster_kind", view.kind);
  program.set("u_caster_perspective", view.perspective);
  program.set("u_caster_eye", view.eye);
  program.set("u_caster_forward", view.forward);
  program.set("u_caster_texel", (view.perspective ? view.extent.x : std::max(view.extent.x, view.extent.y)) /
                                    float(options.resolution));
  program.set("u_caster_constant", texels ? 0.0f : constant);
  program.set("u_caster_constant_texels", texels ? constant : 0.0f);
  program.set("u_caster_normal_bias", options.bias.normal_offset ? options.normal_bias : 0.0f);
  program.set("u_caster_normal_angle", shader_code(options.normal_bias_angle));
}

}  // namespace

ShadowMaps allocate_shadow_maps(const std::vector<Light>& lights, const Bounds3& bounds, const ShadowOptions& options,
                                const Camera* camera) {
  ShadowMaps maps;
  maps.resolution = options.resolution;
  maps.format = options.depth_format;
  maps.reversed_z = options.reversed_z;
  int count_2d = 0, count_cube = 0;
  for (const Light& light : lights) {
    const LightView view = fit_light_view(light, bounds, options.reversed_z);
    Cascades cascades;
    if (options.cascades.count > 1 && light.type == LightType::Directional && view.kind == shared::DUO_SHADOW_2D) {
      if (camera == nullptr) throw std::logic_error("allocate_shadow_maps: cascades need the camera");
      cascades = fit_cascades(*camera, light.direction, bounds, options.cascades, options.resolution,
                              options.reversed_z);
      for (Cascade& c : cascades.cascades) {  // what the receiver biases and PCSS read, as fit_light_view's
        c.view.extent = c.extent;
        c.view.forward = view.forward;
        c.view.light_size = view.light_size;
        c.view.perspective = false;
      }
    }
    const int layers = cascades.cascades.empty() ? 1 : int(cascades.cascades.size());
    maps.layers.push_back(view.kind == shared::DUO_SHADOW_2D     ? (count_2d += layers) - layers
                          : view.kind == shared::DUO_SHADOW_CUBE ? count_cube++
                                                                 : -1);
    maps.views.push_back(view);
    maps.cascades.push_back(std::move(cascades));
  }

  // Moment filters render moment maps and planar shadows masks instead
  // (raster/passes/moment_pass.h, planar_pass.h): the views and layers
  // above are all they read, so no depth map is allocated or checked.
  if (!options.technique->renders_maps || options.moments()) return maps;

  // GL limits are queried, never assumed.
  const int r = options.resolution;
  if (count_2d > 0 && r > gl_limit(GL_MAX_TEXTURE_SIZE))
    refuse(r, "exceeds GL_MAX_TEXTURE_SIZE " + std::to_string(gl_limit(GL_MAX_TEXTURE_SIZE)));
  if (count_cube > 0 && r > gl_limit(GL_MAX_CUBE_MAP_TEXTURE_SIZE))
    refuse(r, "exceeds GL_MAX_CUBE_MAP_TEXTURE_SIZE " + std::to_string(gl_limit(GL_MAX_CUBE_MAP_TEXTURE_SIZE)) +
                  " (a point, area or wide spot light needs a cube map)");
  if (std::max(count_2d, 6 * count_cube) > gl_limit(GL_MAX_ARRAY_TEXTURE_LAYERS))
    refuse(r, "the maps need more layers than GL_MAX_ARRAY_TEXTURE_LAYERS " +
                  std::to_string(gl_limit(GL_MAX_ARRAY_TEXTURE_LAYERS)));
  const double bytes = double(r) * double(r) * double(count_2d + 6 * count_cube) * texel_bytes(options.depth_format);
  if (bytes > kShadowMemoryBudgetBytes) {
    std::ostringstream why;
    why << count_2d << " map(s) and " << count_cube << " cube(s) of " << raster::to_string(options.depth_format)
        << " need " << bytes / (1024.0 * 1024.0 * 1024.0) << " GiB, over the "
        << kShadowMemoryBudgetBytes / (1024.0 * 1024.0 * 1024.0) << " GiB shadow-map budget";
    refuse(r, why.str());
  }

  const GLenum format = depth_internal_format(options.depth_format);
  if (count_2d > 0) maps.maps_2d = gl::create_target_layers(GL_TEXTURE_2D_ARRAY, format, r, count_2d);
  if (count_cube > 0) maps.cubes = gl::create_target_layers(GL_TEXTURE_CUBE_MAP_ARRAY, format, r, 6 * count_cube);
  return maps;
}

ShadowPass::ShadowPass()
    : program_(gl::Program::build("shadow", {shader_stage(GL_VERTEX_SHADER, {{"shadow_shared.glsl", glsl::shadow_shared},
                                                                             {"shadow_vs.glsl", glsl::shadow_vs}}),
                                             shader_stage(GL_FRAGMENT_SHADER, {{"shadow_fs.glsl", glsl::shadow_fs}})})),
      slope_program_(gl::Program::build(
          "shadow (slope bias in shader)",
          {shader_stage(GL_VERTEX_SHADER, {{"shadow_shared.glsl", glsl::shadow_shared}, {"shadow_vs.glsl", glsl::shadow_vs}}),
           shader_stage(GL_FRAGMENT_SHADER, {{"shadow_shared.glsl", glsl::shadow_shared},
                                             {"shadow_slope_fs.glsl", glsl::shadow_slope_fs}})})),
      polygon_offset_clamp_(find_polygon_offset_clamp()) {}

void ShadowPass::execute(const GpuScene& scene, const ShadowOptions& options, ShadowMaps& maps,
                         std::size_t light, int cascade) const {
  const LightView& view = cascade < 0 ? maps.views[light] : maps.cascades[light].cascades[std::size_t(cascade)].view;
  if (view.kind == shared::DUO_SHADOW_NONE) return;

  // Pushing "away from the light" is towards larger depth in standard depth
  // and towards smaller depth in reversed depth, so every offset flips sign.
  const float away = maps.reversed_z ? -1.0f : 1.0f;
  const bool slope = options.bias.slope;
  const float clamp = slope_clamp(options, view);
  const bool slope_in_shader = slope && (options.slope_bias_in_shader || (clamp > 0.0f && !has_polygon_offset_clamp()));

  glViewport(0, 0, maps.resolution, maps.resolution);
  glClipControl(GL_LOWER_LEFT, maps.reversed_z ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(maps.reversed_z ? GL_GREATER : GL_LESS);
  glDepthMask(GL_TRUE);
  if (options.cull == CullMode::None) {
    glDisable(GL_CULL_FACE);  // every surface casts, whichever way it faces
  } else {
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CCW);  // as seen from the light: the light views are not mirrored (see light_view.cpp)
    glCullFace(options.cull == CullMode::Back ? GL_BACK : GL_FRONT);
  }
  if (slope && !slope_in_shader) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    if (clamp > 0.0f)
      polygon_offset_clamp_(away * options.polygon_offset_factor, away * options.polygon_offset_units, away * clamp);
    else
      glPolygonOffset(away * options.polygon_offset_factor, away * options.polygon_offset_units);
  } else {
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  const gl::Program& program = slope_in_shader ? slope_program_ : program_;
  if (slope_in_shader) {
    program.set("u_slope_factor", options.polygon_offset_factor);
    program.set("u_slope_units", options.polygon_offset_units);
    program.set("u_slope_clamp", clamp);
    program.set("u_depth_format", shader_format(maps.format));
    program.set("u_away", away);
  }
  set_caster_bias(program, options, view);
  program.set("u_excluded_vertices", scene.vertex_range(view.excluded_mesh));
  glEnable(GL_CLIP_DISTANCE0);
  glUseProgram(program.get());

  // One framebuffer per layer drawn: attaching a layer is cheap next to the draw.
  auto draw_layer = [&](GLuint texture, int layer, const glm::mat4& view_projection) {
    gl::Framebuffer fbo = gl::create_framebuffer("shadow map", {}, texture, layer);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
    const float far_depth = maps.reversed_z ? 0.0f : 1.0f;
    glClearNamedFramebufferfv(fbo.get(), GL_DEPTH, 0, &far_depth);
    program.set("u_light_view_projection", view_projection);
    scene.draw();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  };
  const int layer = maps.layers[light] + std::max(cascade, 0);
  if (view.kind == shared::DUO_SHADOW_2D) {
    draw_layer(maps.maps_2d.get(), layer, view.view_projection);
  } else {
    for (int face = 0; face < 6; ++face) draw_layer(maps.cubes.get(), 6 * layer + face, view.faces[std::size_t(face)]);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_CULL_FACE);
  glDisable(GL_CLIP_DISTANCE0);
  glUseProgram(0);
}

}  // namespace duo::raster
