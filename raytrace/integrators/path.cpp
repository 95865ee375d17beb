// Unidirectional path tracing ("pathtrace"), the reference for global
// illumination: Kajiya, "The Rendering Equation" (1986), with next-event
// estimation and multiple importance sampling (Veach & Guibas 1995, power
// heuristic), as pbrt-v4's PathIntegrator.
//
// Depth convention: vertex 0 is the camera ray's hit. Emission found at vertex b
// has been reflected b times; next-event estimation at vertex b adds light
// reflected b + 1 times. pathtrace.max_depth = N keeps light reflected at most N
// times: NEE runs and a bounce is sampled at vertices 0 … N−1, and vertex N adds
// only its emission. So N = 0 is emission only, N = 1 direct lighting, and a
// closed box of emission Le and albedo ρ renders Le·(1 − ρ^(N+1))/(1 − ρ).
//
// At each vertex:
//   diffuse (albedo ρ) and phong (shared phong_brdf): NEE to every scene light
//     (one sample each: delta lights exactly, soft spheres by solid angle, suns
//     by cone, area lights (every emitter) by area; raytrace/lights.h) and to an
//     equirect or sky environment (one sample, raytrace/environment_light.h),
//     each weighed with the BSDF f(wi, wo);
//     then a bounce sampled from the BSDF (raytrace/bsdf.h: cosine-weighted for
//     diffuse, throughput × ρ; for phong one of the diffuse and Blinn lobes by
//     luminance, throughput × f·cos/pdf with the lobes' mixture pdf).
//   metallic_roughness (shared metallic_roughness_brdf): as phong, its lobes
//     the diffuse one and GGX's visible normals (Heitz 2018); on a smooth
//     surface the specular lobe is a mirror, found as a mirror's is.
//   mirror: the reflected direction, throughput × reflectance (no NEE).
//   an emitter (an area light's mesh): adds its radiance towards the ray and
//     ends the path: emitters reflect nothing.
// MIS: area lights and a sampled environment can be found
// both ways, so NEE weighs a sample by w = p_light²/(p_light² + p_bsdf²) and a
// bounce that hits them by p_bsdf²/(…), all per steradian (p_bsdf the BSDF's
// mixture pdf); camera rays and bounces after a mirror count emission in full.
// Delta, sphere and sun lights are not hittable (weight 1).
// A miss adds environment_radiance (any type). A constant environment is found
// by BSDF sampling only (weight 1); an equirect map or the sky is also sampled
// by NEE, in proportion to luminance × sin θ over an equirect grid (the sky
// tabulated with its sun; raytrace/environment_light.h), unless
// pathtrace.env_sampling is false.
// Russian roulette from vertex pathtrace.rr_depth on: continue with probability
// q = min(1, max(throughput)), dividing by q.
//
// Channels: standard (the camera hit's; visibility.<light> = fraction of its
// NEE shadow rays that arrive unoccluded, 0 on mirrors and emitters), then
// `variance`: the variance of the pixel mean of (R+G+B)/3, from Σx and Σx² over
// the pixel's samples (renderer loop).
//
// Parameters:
//   spp                 int, default 16: paths per aa stratum
//   pathtrace.max_depth int, default 16: most reflections (see above)
//   pathtrace.rr_depth  int, default 3: first vertex where Russian roulette may end a path
//   pathtrace.clamp     float, default 0 = off: a sample whose largest component exceeds it is scaled down to it (biased)
//   pathtrace.env_sampling bool, default true: importance-sample an equirect or sky environment in NEE
//                       (false: BSDF sampling only, the reference the tests compare against)
#include <algorithm>
#include <cmath>

#include "common/util/error.h"
#include "raytrace/bsdf.h"
#include "raytrace/environment_light.h"
#include "raytrace/integrators/integrator.h"
#include "raytrace/lights.h"
#include "raytrace/sampling/sampling.h"

namespace duo::raytrace {
namespace {

using Type = SettingSpec::Type;
const SettingSpec kSpp{.key = "spp", .type = Type::Integer, .fallback = 16, .lo = 1, .hi = double(kMaxSamplesPerPixel),
                       .unit = "samples per pixel stratum", .doc = "paths per stratum (aa² strata per pixel)"};
const SettingSpec kMaxDepth{.key = "pathtrace.max_depth", .type = Type::Integer, .fallback = 16, .lo = 0, .hi = 1000,
                            .unit = "bounces", .doc = "the longest path; 1: direct light only"};
const SettingSpec kRrDepth{.key = "pathtrace.rr_depth", .type = Type::Integer, .fallback = 3, .lo = 0, .hi = 1000,
                           .unit = "bounces", .doc = "bounces before Russian roulette may end a path"};
const SettingSpec kClamp{.key = "pathtrace.clamp", .type = Type::Real, .fallback = 0.0, .lo = 0,
                         .unit = "W/(m²·sr)", .doc = "the largest contribution of one path after the first bounce; 0: off"};
const SettingSpec kEnvSampling{.key = "pathtrace.env_sampling", .type = Type::Flag, .fallback = true,
                               .doc = "sample the environment by its radiance (MIS with the BSDF), else the BSDF only"};

class PathIntegrator final : public Integrator {
 public:
  PathIntegrator(const IntegratorInputs& in, Settings& settings)
      : scene_(in.scene), bvh_(in.bvh), offset_(in.offset), lights_(in.scene),
        environment_(in.scene.environment, read_setting(settings, kEnvSampling).get<bool>()),
        layout_(channels::standard_layout(in.scene)) {
    spp_ = read_setting(settings, kSpp).get<int>();
    max_depth_ = read_setting(settings, kMaxDepth).get<int>();
    rr_depth_ = read_setting(settings, kRrDepth).get<int>();
    clamp_ = read_setting(settings, kClamp).get<float>();
    env_sampling_ = environment_.active();
  }

  std::vector<std::string> extra_channels() const override { return {"variance"}; }
  int samples_per_stratum() const override { return spp_; }

  void sample(const embree::Ray& camera_ray, const embree::Hit& camera_hit, Rng& rng, std::span<float> out,
              RayCount& rays) const override {
    embree::Ray ray = camera_ray;
    glm::vec3 radiance(0.0f), throughput(1.0f);
    bool full_weight = true;  // camera ray, or after a mirror: emission is not also NEE-sampled
    float bsdf_pdf = 0.0f;    // per steradian, of the bounce that made `ray`
    for (int vertex = 0;; ++vertex) {
      const embree::Hit hit = vertex == 0 ? camera_hit : bvh_.bvh.intersect(ray);
      if (!hit.found()) {
        const float w = full_weight || !env_sampling_ ? 1.0f : power_heuristic(bsdf_pdf, environment_.pdf(ray.direction));
        radiance += throughput * environment_radiance(scene_, ray.direction) * w;
        break;
      }
      SurfacePoint s = surface_point(bvh_, hit, ray.direction);
      const TriangleMesh& mesh = scene_.meshes[s.mesh];
      const SurfaceMaterial material = material_at(scene_, hit, ray.direction, s);
      const bool mirror = material.type == MaterialType::Mirror;
      const glm::vec3 albedo = mirror ? material.reflectance : material.albedo;  // phong: its diffuse part
      const Bsdf bsdf = Bsdf::of(material);
      if (vertex == 0) write_visible_point(out, layout_, hit.t, s, albedo_channel(material), mesh);
      if (mesh.area_light >= 0) {  // an emitter: NEE samples it too
        const AreaHit area = lights_.area_hit(std::size_t(mesh.area_light), ray, hit.t, s.ng, material.radiance);
        radiance += throughput * area.radiance * (full_weight ? 1.0f : power_heuristic(bsdf_pdf, area.pdf));
        break;  // emitters reflect nothing
      }
      if (vertex >= max_depth_ || !(mirror ? max_component(albedo) > 0.0f : bsdf.reflects())) break;

      glm::vec3 dir;
      if (mirror) {
        dir = mirror_direction(ray.direction, s.n);
        full_weight = true;
        throughput *= albedo;
      } else {
        const glm::vec3 wo = -ray.direction;
        radiance += throughput * next_event(s, bsdf, wo, rng, rays, vertex == 0 ? &out : nullptr);
        const BsdfSample b = bsdf.sample(s.n, wo, rng);
        if (!b.valid) break;
        dir = b.wi;
        bsdf_pdf = b.pdf;
        full_weight = b.delta;
        throughput *= b.weight;  // f·cos/pdf
      }
      if (!(glm::dot(dir, s.ng) > 0.0f)) break;  // below the true surface (shading normal): absorbed
      if (vertex + 1 >= rr_depth_) {
        const float q = std::min(1.0f, max_component(throughput));
        if (rng.uniform() >= q) break;
        throughput /= q;
      }
      ray = s.spawn(offset_, dir);
      ++rays.secondary;
    }
    if (clamp_ > 0.0f && max_component(radiance) > clamp_) radiance *= clamp_ / max_component(radiance);
    write3(out, layout_.beauty, radiance);
  }

  std::string to_string() const override {
    return "PathIntegrator[spp=" + std::to_string(spp_) + ", max_depth=" + std::to_string(max_depth_) +
           ", rr_depth=" + std::to_string(rr_depth_) + ", clamp=" + (clamp_ > 0.0f ? std::to_string(clamp_) : "off") +
           ", NEE + MIS (power heuristic), " + std::to_string(lights_.size()) + " lights" +
           (env_sampling_ ? " + environment " + environment_.to_string() : "") + ", " + offset_.to_string() + "]";
  }

 private:
  // Light reflected once at point s towards wo (the previous vertex), from every
  // scene light and the sampled environment, MIS-weighted
  // where a bounce could have found the same light. `out`: the camera hit's
  // pixel, for visibility.
  glm::vec3 next_event(const SurfacePoint& s, const Bsdf& bsdf, glm::vec3 wo, Rng& rng, RayCount& rays,
                       std::span<float>* out) const {
    glm::vec3 sum(0.0f);
    for (std::size_t i = 0; i < lights_.size(); ++i) {
      const LightArrival a = lights_.sample(i, s.p, rng.uniform2());
      const float cos_theta = glm::dot(s.n, a.wi);
      if (!a.valid || !(cos_theta > 0.0f)) continue;
      ++rays.shadow;
      if (bvh_.bvh.occluded(a.infinite ? s.spawn(offset_, a.wi) : s.spawn_to(offset_, a.target))) continue;
      if (out) (*out)[layout_.visibility[i]] = 1.0f;
      const bool hittable = scene_.lights[i].type == LightType::Area;
      const float w = hittable ? power_heuristic(a.pdf, bsdf.pdf(s.n, a.wi, wo)) : 1.0f;
      sum += bsdf.eval(s.n, a.wi, wo) * a.weight * (cos_theta * w);
    }
    if (env_sampling_) {
      const EnvironmentSample e = environment_.sample(rng.uniform2());
      const float cos_theta = glm::dot(s.n, e.wi);
      const glm::vec3 f = bsdf.eval(s.n, e.wi, wo);
      if (e.pdf > 0.0f && cos_theta > 0.0f && max_component(f) > 0.0f) {
        ++rays.shadow;
        if (!bvh_.bvh.occluded(s.spawn(offset_, e.wi)))
          sum += f * e.radiance * (cos_theta * power_heuristic(e.pdf, bsdf.pdf(s.n, e.wi, wo)) / e.pdf);
      }
    }
    return sum;
  }

  const Scene& scene_;
  const SceneBvh& bvh_;
  const OffsetRule& offset_;
  SceneLights lights_;
  EnvironmentLight environment_;  // its distribution is built once, here, per render
  channels::StandardLayout layout_;
  int spp_, max_depth_, rr_depth_;
  float clamp_;
  bool env_sampling_;
};

}  // namespace

std::vector<SettingSpec> path_settings() { return {kSpp, kMaxDepth, kRrDepth, kClamp, kEnvSampling}; }

std::unique_ptr<Integrator> make_path_integrator(const IntegratorInputs& in, Settings& settings) {
  return std::make_unique<PathIntegrator>(in, settings);
}

}  // namespace duo::raytrace
