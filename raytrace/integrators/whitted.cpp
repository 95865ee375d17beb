// Whitted ray tracing ("raytrace"): the shading contract's direct lighting plus
// perfect mirror reflections (Whitted, "An Improved Illumination Model for
// Shaded Display", CACM 1980), the reference for the rasterizer's shadows and
// reflections.
//
// Per camera sample, at the visible point:
//   diffuse:  Σ_lights lambert_direct(albedo, n, sample, visibility) + lambert_ambient(albedo, L_env)
//   phong:    Σ_lights phong_direct(albedo, specular, exponent, n, wo, sample, visibility)
//             + phong_ambient(albedo, specular, L_env), wo = −(ray direction): the
//             rasterizer's lighting pass term for term (raster/shaders/lighting_fs.glsl)
//   metallic_roughness: Σ_lights metallic_roughness_direct(…) + metallic_roughness_ambient
//             of L_env with the environment-BRDF table (common/shading/dfg_table.h) at
//             (n·wo, roughness), as the rasterizer's split-sum under a constant
//             environment; a smooth one (α < DUO_SMOOTH_ALPHA) reflects
//             F(n·wo)·L(reflected ray), followed as a mirror's, in place of the
//             specular ambient
//   mirror:   reflectance · L(reflected ray), the reflected ray shaded by these same
//             rules, to raytrace.max_depth mirror bounces; past it mirror_ambient
//             of the environment along the reflected ray (no geometry: what the
//             rasterizer's mirrors show without a reflection technique, and a
//             mirror inside its single-bounce reflections)
//   an emitter (an area light's mesh: every emissive surface is one): its
//     radiance on the emitting side(s), nothing reflected
//   a miss (camera or reflected ray): environment_radiance.
// L_env of the ambient terms: the constant radiance (its mean for equirect/sky).
//
// Visibility of a hard light: one shadow ray, 1 or 0; 0 without a ray where the
// light cannot arrive (shading::light_reaches), as the rasterizer's lighting pass.
// Soft lights (point/spot with a radius, directional with an angular radius):
// raytrace.light_samples shadow rays to points sampled on the light
// (raytrace/lights.h); visibility = fraction unoccluded and above the horizon,
// and the beauty is lambert_direct (phong_direct) of the light's centre times
// that fraction. Area lights: the same number of samples by area; visibility =
// fraction of the samples that reach (front side, above the horizon) which are
// unoccluded, and the beauty the Monte Carlo estimate (1/N)·Σ f·L·cos θ/pdf·V,
// f = albedo/π, or phong_brdf(…, wi, wo) at each sample. A sample on an
// emitter that is not flat may face p and still be hidden behind the
// emitter's own near side: such a sample does not reach p (its shadow ray's
// first hit is the emitter itself), so visibility counts only what other
// geometry blocks.
//
// Shadow rays start at the robust offset of the hit point (raytrace.offset,
// raytrace/surface.h); rays to a point end at (1 − 1e-4) of the segment.
//
// Channels: standard (the visible point's, visibility per light), then
// reflection.R/G/B: the radiance the visible point sends back via its mirror
// bounces (reflectance × reflected radiance; equal to the beauty on mirrors, 0
// elsewhere).
//
// Parameters:
//   raytrace.max_depth      int, default 8: mirror bounces followed (0: mirrors show the environment only)
//   raytrace.light_samples  int, default 16: shadow rays per soft or area light
//   spp                     int, default 1: camera samples per aa stratum
#include <algorithm>
#include <array>
#include <cmath>

#include "common/shading/dfg_table.h"
#include "common/util/error.h"
#include "raytrace/integrators/integrator.h"
#include "raytrace/lights.h"
#include "raytrace/sampling/sampling.h"

namespace duo::raytrace {
namespace {

using Type = SettingSpec::Type;
const SettingSpec kSpp{.key = "spp", .type = Type::Integer, .fallback = 1, .lo = 1, .hi = double(kMaxSamplesPerPixel),
                       .unit = "samples per pixel stratum", .doc = "light-sample sets per stratum (aa² strata per pixel)"};
const SettingSpec kMaxDepth{.key = "raytrace.max_depth", .type = Type::Integer, .fallback = 8, .lo = 0, .hi = 1000,
                            .unit = "bounces", .doc = "mirror reflections followed; 0: direct light only"};
const SettingSpec kLightSamples{.key = "raytrace.light_samples", .type = Type::Integer, .fallback = 16, .lo = 1,
                                .hi = 65536, .unit = "shadow rays",
                                .doc = "shadow rays per area or soft light at each shaded point"};

class WhittedIntegrator final : public Integrator {
 public:
  WhittedIntegrator(const IntegratorInputs& in, Settings& settings)
      : scene_(in.scene), bvh_(in.bvh), offset_(in.offset), lights_(in.scene),
        layout_(channels::standard_layout(in.scene)), ambient_(ambient_radiance(in.scene)) {
    const int first = int(channels::standard(in.scene).size());  // reflection.R, after the standard channels
    reflection_ = {first, first + 1, first + 2};
    max_depth_ = read_setting(settings, kMaxDepth).get<int>();
    light_samples_ = read_setting(settings, kLightSamples).get<int>();
    spp_ = read_setting(settings, kSpp).get<int>();
  }

  std::vector<std::string> extra_channels() const override { return {"reflection.R", "reflection.G", "reflection.B"}; }
  int samples_per_stratum() const override { return spp_; }

  void sample(const embree::Ray& ray, const embree::Hit& hit, Rng& rng, std::span<float> out,
              RayCount& rays) const override {
    const glm::vec3 beauty = shade(ray, hit, 0, rng, &out, rays);
    write3(out, layout_.beauty, beauty);
  }

  std::string to_string() const override {
    return "WhittedIntegrator[max_depth=" + std::to_string(max_depth_) + ", light_samples=" +
           std::to_string(light_samples_) + ", spp=" + std::to_string(spp_) + ", " + std::to_string(lights_.size()) +
           " lights, " + offset_.to_string() + "]";
  }

 private:
  // Radiance along `ray` (unit direction), whose closest hit is `hit`. `out` is
  // the pixel at depth 0 (the visible point writes the standard channels), null deeper.
  glm::vec3 shade(const embree::Ray& ray, const embree::Hit& hit, int depth, Rng& rng, std::span<float>* out,
                  RayCount& rays) const {
    if (!hit.found()) return environment_radiance(scene_, ray.direction);

    SurfacePoint s = surface_point(bvh_, hit, ray.direction);
    const TriangleMesh& mesh = scene_.meshes[s.mesh];
    const SurfaceMaterial material = material_at(scene_, hit, ray.direction, s);
    if (out) write_visible_point(*out, layout_, hit.t, s, albedo_channel(material), mesh);
    glm::vec3 beauty(0.0f);
    switch (material.type) {
      case MaterialType::Diffuse:
        beauty = shading::lambert_ambient(material.albedo, ambient_);
        break;
      case MaterialType::Phong:
        beauty = shading::phong_ambient(material.albedo, material.specular, ambient_);
        break;
      case MaterialType::Mirror:
        beauty = material.reflectance * reflected(ray, s, depth, rng, rays);
        if (out) write3(*out, reflection_, beauty);
        break;
      case MaterialType::MetallicRoughness: {
        const float mu = glm::dot(s.n, -ray.direction);
        glm::vec3 dfg = shading::DfgTable::get().lookup(mu, material.roughness);
        glm::vec3 specular = ambient_;
        if (shading::mirror_lobe(material.roughness * material.roughness)) {  // a mirror: Schlick's F(μ) exactly
          dfg = glm::vec3(shading::schlick_weights(mu), dfg.z);
          specular = reflected(ray, s, depth, rng, rays);
          if (out)
            write3(*out, reflection_,
                   shading::metallic_roughness_ambient(material.albedo, material.metallic, {dfg.x, dfg.y, 0.0f},
                                                       specular, glm::vec3(0.0f)));
        }
        beauty = shading::metallic_roughness_ambient(material.albedo, material.metallic, dfg, specular, ambient_);
        break;
      }
      case MaterialType::Emissive:  // every emitter is an area light's mesh (validate_meshes)
        beauty = lights_.area_hit(std::size_t(mesh.area_light), ray, hit.t, s.ng, material.radiance).radiance;
        break;
    }

    for (std::size_t i = 0; i < lights_.size(); ++i) {
      float visibility = 0.0f;
      glm::vec3 direct(0.0f);
      light(i, s, material, -ray.direction, rng, rays, visibility, direct);
      if (out) (*out)[layout_.visibility[i]] = visibility;
      beauty += direct;
    }
    return beauty;
  }

  // Radiance arriving at s along the mirror direction of `ray`: the reflected
  // ray shaded, or past raytrace.max_depth the environment along it.
  glm::vec3 reflected(const embree::Ray& ray, const SurfacePoint& s, int depth, Rng& rng, RayCount& rays) const {
    const glm::vec3 direction = mirror_direction(ray.direction, s.n);
    if (depth >= max_depth_) return environment_radiance(scene_, direction);
    ++rays.secondary;
    const embree::Ray next = s.spawn(offset_, direction);
    return shade(next, bvh_.bvh.intersect(next), depth + 1, rng, nullptr, rays);
  }

  // Visibility of light i at s and its direct contribution to a diffuse, phong
  // or metallic-roughness surface seen from unit direction wo.
  void light(std::size_t i, const SurfacePoint& s, const SurfaceMaterial& material, glm::vec3 wo, Rng& rng, RayCount& rays,
             float& visibility, glm::vec3& direct) const {
    const bool diffuse = material.type == MaterialType::Diffuse;
    const bool phong = material.type == MaterialType::Phong;
    const bool metallic_roughness = material.type == MaterialType::MetallicRoughness;
    if (scene_.lights[i].type != LightType::Area) {
      const shading::LightSample centre = lights_.centre_sample(i, s.p);
      if (!shading::light_reaches(s.n, centre)) return;  // visibility stays 0, no ray
      if (lights_.is_hard(i)) {
        const glm::vec3 wi = centre.wi;
        const embree::Ray shadow = scene_.lights[i].type == LightType::Directional
                                       ? s.spawn(offset_, wi)
                                       : s.spawn_to(offset_, scene_.lights[i].position);
        ++rays.shadow;
        visibility = bvh_.bvh.occluded(shadow) ? 0.0f : 1.0f;
      } else {
        int unoccluded = 0;
        for (int k = 0; k < light_samples_; ++k) {
          const LightArrival a = lights_.sample(i, s.p, stratified2(k, light_samples_, rng.uniform2()));
          if (!a.valid || !(glm::dot(s.n, a.wi) > 0.0f)) continue;
          ++rays.shadow;
          unoccluded += !bvh_.bvh.occluded(a.infinite ? s.spawn(offset_, a.wi) : s.spawn_to(offset_, a.target));
        }
        visibility = float(unoccluded) / float(light_samples_);
      }
      if (diffuse) direct = shading::lambert_direct(material.albedo, s.n, centre, visibility);
      if (phong)
        direct = shading::phong_direct(material.albedo, material.specular, material.exponent, s.n, wo, centre, visibility);
      if (metallic_roughness)
        direct = shading::metallic_roughness_direct(material.albedo, material.metallic, material.roughness, s.n, wo,
                                                    centre, visibility);
      return;
    }
    const Light& emitter = scene_.lights[i];
    int reaching = 0, unoccluded = 0;
    glm::vec3 sum(0.0f);
    for (int k = 0; k < light_samples_; ++k) {
      const LightArrival a = lights_.sample(i, s.p, stratified2(k, light_samples_, rng.uniform2()));
      const float cos_theta = glm::dot(s.n, a.wi);
      if (!a.valid || !(cos_theta > 0.0f)) continue;
      ++rays.shadow;
      const embree::Ray shadow = s.spawn_to(offset_, a.target);
      if (emitter.flat) {  // a flat emitter cannot hide its own points
        ++reaching;
        if (bvh_.bvh.occluded(shadow)) continue;
      } else {
        const embree::Hit blocker = bvh_.bvh.intersect(shadow);
        if (blocker.found() && bvh_.mesh_of_geometry[blocker.geometry] == std::uint32_t(emitter.mesh)) continue;
        ++reaching;
        if (blocker.found()) continue;
      }
      ++unoccluded;
      if (phong)
        sum += shading::phong_brdf(material.albedo, material.specular, material.exponent, s.n, a.wi, wo) * a.weight *
               cos_theta;
      else if (metallic_roughness)
        sum += shading::metallic_roughness_brdf(material.albedo, material.metallic, material.roughness, s.n, a.wi, wo) *
               a.weight * cos_theta;
      else
        sum += a.weight * cos_theta;
    }
    visibility = reaching ? float(unoccluded) / float(reaching) : 0.0f;
    if (diffuse) direct = material.albedo * (1.0f / kPi) * sum / float(light_samples_);
    if (phong || metallic_roughness) direct = sum / float(light_samples_);
  }

  const Scene& scene_;
  const SceneBvh& bvh_;
  const OffsetRule& offset_;
  SceneLights lights_;
  channels::StandardLayout layout_;
  glm::vec3 ambient_;  // computed once: for a sky it is a 512×1024 quadrature
  std::array<int, 3> reflection_;  // the reflection.R/G/B channels
  int max_depth_, light_samples_, spp_;
};

}  // namespace

std::vector<SettingSpec> whitted_settings() { return {kSpp, kMaxDepth, kLightSamples}; }

std::unique_ptr<Integrator> make_whitted_integrator(const IntegratorInputs& in, Settings& settings) {
  return std::make_unique<WhittedIntegrator>(in, settings);
}

}  // namespace duo::raytrace
