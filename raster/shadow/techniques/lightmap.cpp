// shadow.technique=lightmap: fixed shadows. Each directional light's
// visibility is baked into a lightmap of the scene at rest (frame 0 of an
// animation, scene.h's bake_pose) and read back every frame, as engines
// ship static lights baked (Unity's and Unreal's "baked" lights; Hašan et
// al. 2007 survey the trade-off). It costs a lookup per pixel, and is wrong
// wherever anything moved after the bake: a moving object's shadow stays
// where it was at rest, and a moving sun's shadows do not follow it.
//
// The bake is baked AO's (raster/ao/baked_ao.h) with the directions of the
// light's disc instead of the sphere's: (Σ V·cos θ) / (Σ cos θ) over
// `samples` directions spread over the sun's angular radius (Vogel's spiral,
// Vogel 1979), so a sun with a radius bakes its penumbrae. The renderer keeps
// nothing between frames, so each frame bakes the same pose again; those
// passes are reported apart (shadow_bake*), as an engine's offline bake.
#include <cmath>

#include <glm/gtc/constants.hpp>

#include "raster/ao/baked_ao.h"
#include "raster/frame_passes.h"
#include "raster/gl/framebuffer.h"
#include "raster/passes/pass_scope.h"
#include "raster/shadow/techniques/shadow_technique.h"

namespace duo::raster {
namespace {

using Type = SettingSpec::Type;
const SettingSpec kSamples{.key = "shadow.lightmap_samples", .type = Type::Integer, .fallback = 16, .lo = 1, .hi = 1024,
                           .unit = "directions", .doc = "over the sun's disc, a depth map each (1 for a hard sun)"};
// The upper limit is the GL's, checked where the maps are made (a context is needed).
const SettingSpec kMapResolution{.key = "shadow.lightmap_map_resolution", .type = Type::Integer, .fallback = 2048,
                                 .lo = 16, .unit = "texels", .doc = "texels per side of each direction's depth map"};
const SettingSpec kDensity{.key = "shadow.lightmap_texels_per_unit", .type = Type::Real, .fallback = 0.0, .lo = 0,
                           .hi = 1e30, .unit = "texels per world unit",
                           .doc = "the lightmap atlas's density; 0: 256 texels across the scene's diagonal"};
const SettingSpec kBias{.key = "shadow.lightmap_bias", .type = Type::Real, .fallback = 1.0, .lo = 0, .hi = 64,
                        .unit = "depth-map texels", .doc = "how far a baked texel moves along its normal"};

std::vector<SettingSpec> settings() { return {kSamples, kMapResolution, kDensity, kBias}; }

void read(Settings& settings, const ShadowOptions& d, ShadowOptions& o) {
  refuse_map_settings(settings, "lightmap", "a baked lightmap renders no shadow map each frame");
  o = ShadowOptions{};  // the plain defaults, so reports and program variants show no map settings
  o.preset = d.preset;
  o.technique = &shadow_technique("lightmap");
  o.bias = BiasMethods{};
  o.lightmap.samples = read_setting(settings, kSamples).get<int>();
  o.lightmap.map_resolution = read_setting(settings, kMapResolution).get<int>();
  o.lightmap.texels_per_unit = read_setting(settings, kDensity).get<float>();
  o.lightmap.bias = read_setting(settings, kBias).get<float>();
}

std::string describe(const ShadowOptions& o) {
  const ShadowOptions::Lightmap& l = o.lightmap;
  return "technique lightmap, baked at rest: " + std::to_string(l.samples) + " samples of the disc, maps " +
         std::to_string(l.map_resolution) + ", bias " + std::to_string(l.bias) + " texels, " +
         (l.texels_per_unit > 0.0f ? std::to_string(l.texels_per_unit) + " texels per unit" : "auto density");
}

// Unit directions towards the light over its disc: Vogel's spiral of
// `samples` points, area-uniform over the disc of radius tan(angular radius)
// in the plane one unit from the surface. A hard sun has one.
std::vector<glm::vec3> disc_directions(const Light& light, int samples) {
  const glm::vec3 w = -glm::normalize(light.direction);
  const float spread = std::tan(glm::radians(light.angular_radius_deg));
  if (spread <= 0.0f) return {w};
  const glm::vec3 u = glm::normalize(glm::cross(std::abs(w.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0), w));
  const glm::vec3 v = glm::cross(w, u);
  const float golden_angle = glm::pi<float>() * (3.0f - std::sqrt(5.0f));
  std::vector<glm::vec3> out;
  for (int k = 0; k < samples; ++k) {
    const float r = spread * std::sqrt((float(k) + 0.5f) / float(samples));
    const float phi = golden_angle * float(k);
    out.push_back(glm::normalize(w + r * (std::cos(phi) * u + std::sin(phi) * v)));
  }
  return out;
}

void render(Frame& f) {
  const Scene& pose = f.scene.bake_pose ? *f.scene.bake_pose : f.scene;
  for (const Light& light : f.scene.lights)
    if (light.type != LightType::Directional)
      throw InputError("--set shadow.technique=lightmap bakes directional lights only; light '" + light.name +
                       "' is " + light_type_name(light.type));
  if (pose.lights.size() != f.scene.lights.size())
    throw InputError(f.scene.source.string() + ": frame 0, which the lightmap bakes, has other lights than this frame");
  const ShadowOptions::Lightmap& l = f.shadow_options.lightmap;
  BakedAoOptions bake;
  bake.storage = AoStorage::Lightmap;
  bake.map_resolution = l.map_resolution;
  bake.lightmap_texels_per_unit = l.texels_per_unit;
  bake.bias = l.bias;
  const int layers = int(f.scene.lights.size());
  gl::Texture masks = gl::create_texture(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(masks.get(), 1, GL_R32F, f.gbuffer.width, f.gbuffer.height, std::max(1, layers));
  const BakedAoPass& baker = f.device.pass<BakedAoPass>();
  for (int i = 0; i < layers; ++i) {
    const std::string& name = f.scene.lights[std::size_t(i)].name;
    const VisibilityBake light_bake{.directions = disc_directions(pose.lights[std::size_t(i)], l.samples),
                                    .setup = "shadow_bake_setup." + name, .bake = "shadow_bake." + name,
                                    .dilate = "shadow_bake_dilate." + name, .apply = "shadow_lightmap." + name,
                                    .what = "shadow.technique=lightmap",
                                    .map_resolution_key = "shadow.lightmap_map_resolution"};
    const gl::Texture visibility = baker.bake_and_apply(f.errors, f.timer, f.scene, f.gbuffer, light_bake, bake, f.world_origin);
    glCopyImageSubData(visibility.get(), GL_TEXTURE_2D, 0, 0, 0, 0, masks.get(), GL_TEXTURE_2D_ARRAY, 0, 0, 0, i,
                       f.gbuffer.width, f.gbuffer.height, 1);
  }
  f.extras.visibility_masks = masks.get();
  f.lightmap_masks = std::move(masks);
}

}  // namespace

ShadowTechniqueType lightmap_shadow_technique() {
  return {.name = "lightmap",
          .summary = "directional lights' visibility baked once into a lightmap at rest, read each frame",
          .renders_maps = false,
          .settings = settings,
          .read = read,
          .describe = describe,
          .render = render};
}

}  // namespace duo::raster
