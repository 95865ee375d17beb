#include "raster/passes/lighting_pass.h"

#include <cmath>
#include <string>
#include <vector>

#include "common/scene/environment.h"
#include "common/shading/shading.h"
#include "raster/gl/framebuffer.h"
#include "raster/ibl/dfg_texture.h"
#include "raster/reflection/reflection_shared.h"
#include "raster/shaders/shader_sources.h"
#include "raster/shaders/shadow_shared.h"
#include "raster/shadow/moments.h"

namespace duo::raster {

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

namespace {

int shader_unit(BiasLength::Unit unit) {
  using namespace shadow_shared;
  switch (unit) {
    case BiasLength::Unit::World: return DUO_SHADOW_LENGTH_WORLD;
    case BiasLength::Unit::Texels: return DUO_SHADOW_LENGTH_TEXELS;
    case BiasLength::Unit::DepthRange: break;
  }
  return DUO_SHADOW_LENGTH_DEPTH;
}

// The receiver-plane bias's epsilon: 2 depth steps of the format (for
// float32 the step of depths in [0.5, 1), the coarsest a map stores), which
// covers the rounding of the stored depth and of the receiver's recomputed one.
float receiver_plane_epsilon(DepthFormat format) {
  return 2.0f * (format == DepthFormat::Unorm16 ? 0x1p-16f : 0x1p-24f);
}

// What a frame has that the lighting shader branches on: which map kinds its
// lights' shadows use, which material types its meshes have. As constants of
// the variant, the code for what the frame lacks is compiled out (llvmpipe
// runs both sides of a branch on a uniform; measured on the Cornell box, a
// cube map and diffuse and emissive materials only: lighting 58.5 → 49.5 ms),
// and the environment's kind, so a constant environment runs no sky model.
struct FrameContent {
  bool maps_2d = true, maps_cube = true, phong = true, mirror = true, metallic_roughness = true;  // default: everything
  int environment = -1;  // DUO_ENVIRONMENT_*; -1: any
};

// The environment kind the shader evaluates (an equirect without its map is the constant 0).
int environment_kind(const Environment& environment) {
  if (environment.type == EnvironmentType::Equirect && environment.equirect) return shared::DUO_ENVIRONMENT_EQUIRECT;
  return environment.type == EnvironmentType::Sky ? shared::DUO_ENVIRONMENT_SKY : shared::DUO_ENVIRONMENT_CONSTANT;
}

FrameContent frame_content(const ShadowMaps& shadows, const Scene& scene) {
  FrameContent c{false, false, false, false, false, environment_kind(scene.environment)};
  for (const LightView& view : shadows.views) {
    c.maps_2d = c.maps_2d || view.kind == shared::DUO_SHADOW_2D;
    c.maps_cube = c.maps_cube || view.kind == shared::DUO_SHADOW_CUBE;
  }
  c.phong = scene.has_material(MaterialType::Phong);
  c.mirror = scene.has_material(MaterialType::Mirror);
  c.metallic_roughness = scene.has_material(MaterialType::MetallicRoughness);
  return c;
}

// The constants of a program variant (see LightingPass): the shadow
// configuration and what the frame has.
std::string variant_configuration(const ShadowOptions& options, bool reversed_z, const FrameContent& content = {}) {
  auto flag = [](bool on) { return on ? "true" : "false"; };
  // The filter's parts follow (LightingPass::program); its map kind picks
  // the lookup lighting_fs.glsl's map_visibility makes.
  return "// Constants of this program variant (raster/passes/lighting_pass.cpp), shadow filter " +
         options.filter->name + ".\n#define DUO_LIGHTING_PASS\n#define DUO_SHADOW_MOMENTS " +
         (options.moments() ? "1" : "0") + "\n" +
         "const bool DUO_SHADOW_REVERSED_Z = " + flag(reversed_z) + ";\n" +
         // With shadow.bias_side=caster the shadow pass has applied these two.
         "const bool DUO_SHADOW_BIAS_CONSTANT = " + flag(options.bias.constant && options.receiver_moves()) + ";\n" +
         "const bool DUO_SHADOW_BIAS_NORMAL = " + flag(options.bias.normal_offset && options.receiver_moves()) + ";\n" +
         "const bool DUO_SHADOW_BIAS_PLANE = " + flag(options.bias.receiver_plane) + ";\n" +
         "const bool DUO_VSM_MIPMAPS = " + flag(options.moments() && options.vsm.mipmaps) + ";\n" +
         "const bool DUO_SHADOW_MASKS = " + flag(!options.technique->renders_maps) + ";\n" +
         "const bool DUO_SHADOW_CASCADES = " + flag(options.cascades.count > 1) + ";\n" +
         "const bool DUO_SHADOW_MAPS_2D = " + flag(content.maps_2d) + ";\n" +
         "const bool DUO_SHADOW_MAPS_CUBE = " + flag(content.maps_cube) + ";\n" +
         "const bool DUO_FRAME_PHONG = " + flag(content.phong) + ";\n" +
         "const bool DUO_FRAME_MIRROR = " + flag(content.mirror) + ";\n" +
         "const bool DUO_FRAME_METALLIC_ROUGHNESS = " + flag(content.metallic_roughness) + ";\n" +
         "const int DUO_FRAME_ENVIRONMENT = " + std::to_string(content.environment) + ";\n";
}

// One light's entry of lighting_fs.glsl's CascadeBlock, std140: every
// member a vec4 or mat4, so the C++ layout is the GLSL one.
struct CascadeBlockEntry {
  glm::mat4 matrix[4];
  glm::vec4 far_splits;
  glm::vec4 extent_depth[4];
  glm::vec4 misc;
};
static_assert(sizeof(CascadeBlockEntry) == 4 * 64 + 16 + 4 * 16 + 16, "std140 layout");

}  // namespace

const gl::Program& LightingPass::program(const std::string& configuration, const ShadowOptions& options) const {
  auto found = programs_.find(configuration);
  if (found != programs_.end()) return found->second;
  gl::Stage fragment = shader_stage(GL_FRAGMENT_SHADER,
                                    {{"shadow_shared.glsl", glsl::shadow_shared},
                                     {"variant configuration", configuration},
                                     {"shadow_map.glsl", glsl::shadow_map},
                                     {"shadow_receiver.glsl", glsl::shadow_receiver},
                                     {"moments_shared.glsl", glsl::moments_shared},
                                     {"shadow_vsm.glsl", glsl::shadow_vsm},
                                     {"moment_lookup.glsl", glsl::moment_lookup}},
                                    WithShading::Yes);
  for (std::string_view part : options.filter->glsl) fragment.parts.push_back({options.filter->name, part});
  for (auto [name, source] : {std::pair{"shadow_cascade.glsl", glsl::shadow_cascade},
                              {"reflection_shared.glsl", glsl::reflection_shared},
                              {"reflection_environment.glsl", glsl::reflection_environment},
                              {"materials.glsl", glsl::materials},
                              {"lighting_fs.glsl", glsl::lighting_fs}})
    fragment.parts.push_back({name, source});
  gl::Program program = gl::Program::build(
      "lighting (" + options.to_string() + ")",
      {shader_stage(GL_VERTEX_SHADER, {{"fullscreen_vs.glsl", glsl::fullscreen_vs}}), std::move(fragment)});
  return programs_.emplace(configuration, std::move(program)).first->second;
}

LightingPass::LightingPass() : no_vertices_(gl::create_vertex_array()) {
  // The default variant now, so a shader that does not build fails at startup.
  program(variant_configuration(ShadowOptions{}, false), ShadowOptions{});
  compare_sampler_ = gl::create_sampler();
  const GLuint sampler = compare_sampler_.get();
  glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glSamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glSamplerParameteri(sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(sampler, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(sampler, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
}

GLuint LightingPass::dfg_texture() const {
  if (!dfg_) dfg_ = upload_dfg_table();
  return dfg_.get();
}

void set_light_uniforms(const gl::Program& program, const std::vector<Light>& lights) {
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const shading::LightParams light = shading::light_params(lights[i]);
    const std::string l = "u_lights[" + std::to_string(i) + "].";
    program.set((l + "type").c_str(), light.type);
    program.set((l + "position").c_str(), light.position);
    program.set((l + "direction").c_str(), light.direction);
    program.set((l + "color").c_str(), light.color);
    program.set((l + "cos_inner").c_str(), light.cos_inner);
    program.set((l + "cos_outer").c_str(), light.cos_outer);
    program.set((l + "two_sided").c_str(), light.two_sided);
  }
}

Lighting LightingPass::execute(const GBuffer& gbuffer, const ShadowMaps& shadows, const ShadowOptions& options,
                               const Scene& scene, const LightingExtras& extras) const {
  return draw(gbuffer, shadows, options, scene, extras, gbuffer.width, gbuffer.height);
}

void LightingPass::prepare(const GBuffer& gbuffer, const ShadowMaps& shadows, const ShadowOptions& options,
                           const Scene& scene, const LightingExtras& extras) const {
  const std::string configuration = variant_configuration(options, shadows.reversed_z, frame_content(shadows, scene));
  if (!warmed_.emplace(configuration, scene.lights.size()).second) return;
  draw(gbuffer, shadows, options, scene, extras, 1, 1);
}

Lighting LightingPass::draw(const GBuffer& gbuffer, const ShadowMaps& shadows, const ShadowOptions& options,
                            const Scene& scene, const LightingExtras& extras, int target_width,
                            int target_height) const {
  using namespace shared;
  const FrameContent content = frame_content(shadows, scene);
  const gl::Program& shader = program(variant_configuration(options, shadows.reversed_z, content), options);
  Lighting out;
  out.beauty = gl::create_target_2d(GL_RGBA32F, target_width, target_height);
  std::vector<GLuint> colors = {out.beauty.get()};
  const std::size_t targets = (scene.lights.size() + DUO_VISIBILITY_PER_TARGET - 1) / DUO_VISIBILITY_PER_TARGET;
  for (std::size_t k = 0; k < targets; ++k) {
    out.visibility.push_back(gl::create_target_2d(GL_RGBA32F, target_width, target_height));
    colors.push_back(out.visibility.back().get());
  }
  const bool cascaded = options.cascades.count > 1;
  if (cascaded) {
    // The cascade targets take locations 3 and 4: with one visibility target, an unused location 2 first.
    if (targets < 2) colors.push_back(0);
    for (std::size_t k = 0; k < targets; ++k) {
      out.cascade.push_back(gl::create_target_2d(GL_RGBA32F, target_width, target_height));
      colors.push_back(out.cascade.back().get());
    }
  }
  out.framebuffer = gl::create_framebuffer("lighting", colors, 0);

  shader.set("u_light_count", int(scene.lights.size()));
  const Environment& environment = scene.environment;
  shader.set("u_ambient", environment_mean_radiance(environment));
  const int environment_type = environment_kind(environment);
  shader.set("u_environment_type", environment_type);
  shader.set("u_environment_constant", environment.type == EnvironmentType::Constant ? environment.radiance
                                                                                        : glm::vec3(0.0f));
  shader.set("u_environment_rotation", glm::radians(environment.rotation_deg));
  shader.set("u_environment_scale", environment.scale);
  shader.set("u_sun_direction", environment.sun_direction);
  const CameraFrame frame = camera_frame(scene.camera);
  const float tan_half = std::tan(glm::radians(scene.camera.vfov_deg) * 0.5f);
  shader.set("u_camera_position", scene.camera.position);
  shader.set("u_camera_forward", frame.forward);
  shader.set("u_camera_right", frame.right * (tan_half * scene.camera.aspect()));
  shader.set("u_camera_up", frame.up * tan_half);
  shader.set("u_film_size", glm::vec2(float(gbuffer.width), float(gbuffer.height)));
  shader.set("u_pixel_angle", 2.0f * tan_half / float(gbuffer.height));
  const gl::Texture equirect = environment_type == DUO_ENVIRONMENT_EQUIRECT ? upload_equirect(*environment.equirect)
                                                                            : gl::Texture();
  set_light_uniforms(shader, scene.lights);
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const LightView& view = shadows.views[i];
    const std::string s = "u_shadows[" + std::to_string(i) + "].";
    shader.set((s + "kind").c_str(), view.kind);
    shader.set((s + "layer").c_str(), shadows.layers[i]);
    shader.set((s + "view_projection").c_str(), view.view_projection);
    shader.set((s + "near_far").c_str(), glm::vec2(view.depth.near, view.depth.far));
    shader.set((s + "perspective").c_str(), int(view.perspective));
    shader.set((s + "eye").c_str(), view.eye);
    shader.set((s + "forward").c_str(), view.forward);
    shader.set((s + "extent").c_str(), view.extent);
    shader.set((s + "light_size").c_str(), view.light_size);
    const glm::mat4 moments = i < extras.moment_matrices.size() ? extras.moment_matrices[i] : glm::mat4(1.0f);
    shader.set(("u_moment_matrices[" + std::to_string(i) + "]").c_str(), moments);
  }

  // The shadow parameters (raster/shadow/shadow_options.h) the variant
  // reads as uniforms; every one is set, so a frame never sees a previous
  // frame's values.
  shader.set("u_shadow_resolution", float(shadows.resolution));
  shader.set("u_shadow_constant_unit", shader_unit(options.constant_bias.unit));
  shader.set("u_shadow_constant_bias", options.constant_bias.value);
  shader.set("u_shadow_normal_bias", options.normal_bias);
  shader.set("u_shadow_normal_angle", shader_code(options.normal_bias_angle));
  shader.set("u_shadow_rpdb_epsilon", receiver_plane_epsilon(shadows.format));
  options.filter->set_uniforms(shader, options.filter_values);
  shader.set("u_vsm_min_variance", options.vsm.min_variance);
  shader.set("u_vsm_bleed_reduction", options.vsm.bleed_reduction);
  shader.set("u_evsm_exponents", options.vsm.exponents);
  if (cascaded) {
    std::vector<CascadeBlockEntry> block(static_cast<std::size_t>(shading::DUO_MAX_LIGHTS));
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
      CascadeBlockEntry& e = block[i];
      const Cascades& c = shadows.cascades[i];
      e.misc = glm::vec4(c.splits.empty() ? 0.0f : c.splits.front(), float(c.cascades.size()), 0.0f, 0.0f);
      if (c.cascades.size() < 2) continue;
      e.far_splits = c.far_splits();
      for (std::size_t k = 0; k < c.cascades.size(); ++k) {
        const LightView& v = c.cascades[k].view;
        e.matrix[k] = v.view_projection;
        e.extent_depth[k] = glm::vec4(v.extent, v.depth.near, v.depth.far);
      }
    }
    if (!cascade_block_) cascade_block_ = gl::create_buffer();
    glNamedBufferData(cascade_block_.get(), GLsizeiptr(block.size() * sizeof(CascadeBlockEntry)), block.data(),
                      GL_DYNAMIC_DRAW);
    glBindBufferBase(GL_UNIFORM_BUFFER, GLuint(shadow_shared::DUO_BINDING_CASCADES), cascade_block_.get());
    shader.set("u_cascade_blend", options.cascades.blend);
  }
  // Standard depth: lit when the reference is at most the stored depth; reversed: at least.
  glSamplerParameteri(compare_sampler_.get(), GL_TEXTURE_COMPARE_FUNC, shadows.reversed_z ? GL_GEQUAL : GL_LEQUAL);

  gl::bind_fullscreen_target(out.framebuffer.get(), gbuffer.width, gbuffer.height);
  for (int i : {DUO_GBUFFER_POSITION, DUO_GBUFFER_NORMAL, DUO_GBUFFER_ALBEDO, DUO_GBUFFER_OBJECT_ID})
    glBindTextureUnit(GLuint(DUO_UNIT_GBUFFER + i), gbuffer.targets[std::size_t(i)].get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(DUO_BINDING_MATERIALS), extras.materials);
  // Planar shadows: the masks take the depth maps' unit (the variant reads no map).
  glBindTextureUnit(GLuint(DUO_UNIT_SHADOW_2D), extras.visibility_masks != 0 ? extras.visibility_masks : shadows.maps_2d.get());
  const auto moment_unit = GLuint(shared::DUO_UNIT_MOMENT_MAPS);
  glBindTextureUnit(moment_unit, extras.moments != nullptr ? extras.moments->moments.get() : 0);
  glBindTextureUnit(GLuint(DUO_UNIT_SHADOW_CUBE), shadows.cubes.get());
  // Filtered cube taps cross face edges (shadow_map.glsl): bilinear footprints there take the neighbour face's texels.
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  const auto compare_2d = GLuint(shared::DUO_UNIT_SHADOW_2D_COMPARE);
  const auto compare_cube = GLuint(shared::DUO_UNIT_SHADOW_CUBE_COMPARE);
  glBindTextureUnit(compare_2d, shadows.maps_2d.get());
  glBindTextureUnit(compare_cube, shadows.cubes.get());
  glBindSampler(compare_2d, compare_sampler_.get());
  glBindSampler(compare_cube, compare_sampler_.get());
  glBindTextureUnit(GLuint(DUO_UNIT_ENVIRONMENT), equirect.get());
  glBindTextureUnit(GLuint(DUO_UNIT_AMBIENT_OCCLUSION), extras.ambient_occlusion);
  shader.set("u_ambient_occlusion_on", extras.ambient_occlusion != 0);
  glBindTextureUnit(GLuint(shared::DUO_UNIT_REFLECTION), extras.reflection);
  shader.set("u_reflection_on", extras.reflection != 0);
  if (content.metallic_roughness) {
    glBindTextureUnit(GLuint(DUO_UNIT_DFG), dfg_texture());
    glBindTextureUnit(GLuint(DUO_UNIT_IBL_CUBE), extras.ibl.cube);
    shader.set("u_ibl_mode", extras.ibl.mode);
    shader.set("u_ibl_max_lod", float(extras.ibl.levels - 1));
    for (std::size_t k = 0; k < extras.ibl.sh.size(); ++k)
      shader.set(("u_ibl_sh[" + std::to_string(k) + "]").c_str(), extras.ibl.sh[k]);
    shader.set("u_ibl_dominant_direction", extras.ibl.dominant_direction);
    shader.set("u_ibl_multiscatter", extras.ibl.multiscatter);
    shader.set("u_ibl_specular_occlusion", extras.ibl.specular_occlusion && extras.ambient_occlusion != 0);
  }
  glUseProgram(shader.get());
  glBindVertexArray(no_vertices_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glUseProgram(0);
  for (int unit = 0; unit <= DUO_UNIT_ENVIRONMENT; ++unit) glBindTextureUnit(GLuint(unit), 0);
  glBindTextureUnit(moment_unit, 0);
  glBindTextureUnit(GLuint(DUO_UNIT_AMBIENT_OCCLUSION), 0);
  glBindTextureUnit(GLuint(shared::DUO_UNIT_REFLECTION), 0);
  glBindTextureUnit(GLuint(DUO_UNIT_DFG), 0);
  glBindTextureUnit(GLuint(DUO_UNIT_IBL_CUBE), 0);
  for (GLuint unit : {compare_2d, compare_cube}) {
    glBindTextureUnit(unit, 0);
    glBindSampler(unit, 0);
  }
  if (cascaded) glBindBufferBase(GL_UNIFORM_BUFFER, GLuint(shadow_shared::DUO_BINDING_CASCADES), 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(DUO_BINDING_MATERIALS), 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return out;
}

}  // namespace duo::raster
