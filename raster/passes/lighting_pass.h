#pragma once
// Lighting pass: one full-screen triangle resolves the G-buffer with the
// shared shading contract (common/shading/shading.glsl):
//   diffuse:  Σ_lights lambert_direct(albedo, n, sample_light(light, p), V) + lambert_ambient(albedo, L̄_env)
//   phong:    Σ_lights phong_direct(albedo, specular, exponent, n, wo, sample_light(light, p), V)
//             + phong_ambient(albedo, specular, L̄_env)
//   mirror:   mirror_ambient(reflectance, L_env(reflect(−wo, n)))  (the environment only, no geometry)
//   emissive: the material's radiance
//   background (no geometry): L_env along the pixel's primary ray
// L̄_env is environment_mean_radiance (unoccluded ambient, the real-time
// approximation the AO/env-map issues refine); L_env(d) the environment's
// radiance from d (constant, equirect texture, or sky), as common/scene/environment.h.
// Lights are evaluated by sample_light: an area light as its centre with a
// cosine lobe (area_point_sample), lights with a radius or angular radius as
// their centre. V in [0, 1] is the light's shadow-map visibility by the
// configured filter and receiver-side biases (raster/shadow/shadow_options.h;
// raster/shaders/shadow_map.glsl, shadow_receiver.glsl, shadow_<filter>.glsl),
// also written out as the visibility.<light> channels.
//
// Inputs: the G-buffer, the shadow maps, the shadow options, the scene's
// lights and environment.
// Cascaded shadow maps (shadow.cascades > 1, a program variant): a
// directional light with cascades reads the cascade of the point's view depth
// z = dot(p − camera position, camera forward) (cascade_index,
// raster/shaders/shadow_cascade.glsl) at layer layers[i] + c with that
// cascade's matrix, extent (so texel-unit biases use its texel) and depth
// range, and cross-fades into cascade c + 1 by cascade_blend_weight.
// Output: beauty (RGBA32F) and ⌈lights/4⌉ RGBA32F visibility targets, at the
// G-buffer's size (aa × the image's, raster/supersampling_options.h); with
// cascades also ⌈lights/4⌉ cascade targets (c + blend weight, −1 for a light
// without cascades), read back as the cascade.<light> channels.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/scene/scene.h"
#include "raster/gl/program.h"
#include "raster/ibl/ibl_technique.h"
#include "raster/passes/gbuffer_pass.h"
#include "raster/passes/moment_pass.h"
#include "raster/passes/shadow_pass.h"

namespace duo::raster {

struct Lighting {
  gl::Texture beauty;                   // rgb: radiance, W/(m²·sr)
  std::vector<gl::Texture> visibility;  // target k holds lights 4k … 4k+3 in r, g, b, a
  // shadow.cascades > 1 only: RGBA32F, target k lights 4k … 4k+3's cascade
  // index plus blend weight (−1: the light has no cascades, or background).
  std::vector<gl::Texture> cascade;
  gl::Framebuffer framebuffer;
};

// What the lighting pass reads besides the G-buffer and the depth maps, by technique.
struct LightingExtras {
  GLuint materials = 0;  // the scene's material buffer (GpuScene::material_buffer), read by the material word
  const MomentMaps* moments = nullptr;     // moment filters: every light's moment map (layer ShadowMaps::layers[i])
  std::vector<glm::mat4> moment_matrices;  // moment filters: per light, moment_matrix() of its standard-depth view
  GLuint visibility_masks = 0;  // planar, lightmap: GL_TEXTURE_2D_ARRAY at the G-buffer's size, layer i = light i's visibility
  // ao.technique ≠ none (raster/ao/ao_options.h): R32F at the G-buffer's size,
  // the occlusion that scales each pixel's ambient term; also written to the
  // beauty's alpha (1 without it), which readback turns into the `ao` channel.
  GLuint ambient_occlusion = 0;
  // A mirror in the scene (raster/reflection/reflection_frame.h): RGBA32F at the
  // G-buffer's size, each mirror pixel's radiance, used as its beauty.
  GLuint reflection = 0;
  // Metallic-roughness frames: the IBL technique's environment (raster/ibl/ibl_technique.h).
  IblLighting ibl;
};

// The program comes in variants, one per shadow configuration (filter,
// reversed depth, which receiver-side biases are on), compiled on first use
// and kept: llvmpipe executes both sides of a branch on a uniform, so the
// configuration is a set of constants the compiler folds (the default
// variant then runs no code of the techniques it does not use).
// The equirect map as an RGB32F texture, row 0 (v = 0, straight up) at t = 0,
// filtered as environment_radiance does: bilinear, repeat in u, clamp in v, no mipmaps.
gl::Texture upload_equirect(const Image& map);

// The shading contract's u_lights[i] (shading::light_params) of a program
// that includes common/shading/shading.glsl: the lighting pass's, and the
// reflection passes' forward shading.
void set_light_uniforms(const gl::Program& program, const std::vector<Light>& lights);

class LightingPass {
 public:
  LightingPass();  // compiles the default variant; needs a current context
  // `shadows` holds one view per light (kind DUO_SHADOW_NONE: always visible).
  // `extras` carries the moment maps (a moment filter's) or the planar masks.
  Lighting execute(const GBuffer& gbuffer, const ShadowMaps& shadows, const ShadowOptions& options,
                   const Scene& scene, const LightingExtras& extras = {}) const;
  // Builds the variant execute() will use and draws it once into 1×1
  // targets, so its compile, link and the driver's first-draw code
  // generation (llvmpipe JITs on first draw) happen here, outside the timed
  // lighting pass. Same arguments as execute(); writes nothing execute() reads.
  // Once per variant and light count (the draw's outputs): later calls return at once.
  void prepare(const GBuffer& gbuffer, const ShadowMaps& shadows, const ShadowOptions& options, const Scene& scene,
               const LightingExtras& extras = {}) const;

 private:
  // execute() with targets of target_width × target_height (the viewport stays the G-buffer's).
  Lighting draw(const GBuffer& gbuffer, const ShadowMaps& shadows, const ShadowOptions& options, const Scene& scene,
                const LightingExtras& extras, int target_width, int target_height) const;
  // The variant for `options` (reversed_z from the maps) and what the frame
  // has (the shadow-map kinds, the material types), built on first use.
  const gl::Program& program(const std::string& configuration, const ShadowOptions& options) const;

  mutable std::map<std::string, gl::Program> programs_;  // by their configuration text; the device lock serialises use
  mutable std::set<std::pair<std::string, std::size_t>> warmed_;  // (configuration, lights) prepare() has drawn
  // The environment-BRDF table (common/shading/dfg_table.h) as a texture,
  // made on the first frame with a metallic-roughness material.
  GLuint dfg_texture() const;
  mutable gl::Texture dfg_;
  mutable gl::Buffer cascade_block_;  // the CascadeBlock uniform buffer of cascaded variants
  gl::Sampler compare_sampler_;  // the shadow maps read through GL_COMPARE_REF_TO_TEXTURE, bilinear
  gl::VertexArray no_vertices_;  // core profile draws need a vertex array, even an empty one
};

}  // namespace duo::raster
