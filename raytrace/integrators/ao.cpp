// Ambient occlusion ("ao"): the reference for the rasterizer's SSAO/GTAO and
// baked AO. At the visible point of each camera sample, `spp` cosine-weighted
// rays (Malley's method, jittered strata) test whether the hemisphere about the
// shading normal is free of geometry within ao.radius; ao = unoccluded fraction,
// which estimates (1/π)∫ V(ω) cos θ dω (Zhukov et al. 1998; Landis 2002).
//
// Channels: standard (visibility.* stays 0: no light is traced), then ao (1 =
// unoccluded, background 1: nothing occludes the sky). Beauty = (ao, ao, ao).
// AO rays count as shadow rays. An emitter (an area light's mesh) occludes like any other mesh.
//
// Parameters:
//   ao.radius  float, world units, default ∞: occluders farther than this are ignored
//   spp        int, default 16: AO rays per camera sample (one camera sample per aa stratum)
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/util/error.h"
#include "raytrace/integrators/ao.h"
#include "raytrace/integrators/integrator.h"
#include "raytrace/ray_offset.h"
#include "raytrace/sampling/sampling.h"

namespace duo::raytrace {
namespace {

// The shared estimator: unoccluded fraction of `samples` cosine rays about `normal`, each ray spawn(dir).
template <class SpawnRay>
double occlusion_estimate(const SceneBvh& bvh, glm::vec3 normal, int samples, Rng& rng, SpawnRay spawn,
                          RayCount* rays) {
  const Frame frame(normal);
  const int strata = stratified2_grid(samples);
  int free = 0;
  // Sixteen rays a packet: they share an origin, so they share the top of the hierarchy.
  embree::Ray packet[16];
  bool blocked[16];
  for (int k0 = 0; k0 < samples; k0 += 16) {
    const int count = std::min(16, samples - k0);
    for (int i = 0; i < count; ++i)
      packet[i] = spawn(glm::normalize(frame.to_world(cosine_hemisphere(stratified2_in(k0 + i, strata, rng.uniform2())))));
    bvh.bvh.occluded(packet, count, blocked);
    for (int i = 0; i < count; ++i) free += !blocked[i];
  }
  if (rays) rays->shadow += std::uint64_t(samples);
  return double(free) / double(samples);
}

using Type = SettingSpec::Type;
const SettingSpec kSpp{.key = "spp", .type = Type::Integer, .fallback = 16, .lo = 1, .hi = double(kMaxSamplesPerPixel),
                       .unit = "samples per pixel stratum", .doc = "cosine-distributed occlusion rays per stratum"};
const SettingSpec kRadius{.key = "ao.radius", .type = Type::Real,
                          .fallback = std::numeric_limits<double>::infinity(), .lo = 0, .lo_open = true,
                          .unit = "world units", .doc = "occluders farther than this do not occlude; ∞: any"};

class AoIntegrator final : public Integrator {
 public:
  AoIntegrator(const IntegratorInputs& in, Settings& settings)
      : scene_(in.scene), bvh_(in.bvh), offset_(in.offset), layout_(channels::standard_layout(in.scene)),
        ao_channel_(int(channels::standard(in.scene).size())) {
    radius_ = read_setting(settings, kRadius).get<float>();
    spp_ = read_setting(settings, kSpp).get<int>();
  }

  std::vector<std::string> extra_channels() const override { return {"ao"}; }

  void sample(const embree::Ray& ray, const embree::Hit& hit, Rng& rng, std::span<float> out,
              RayCount& rays) const override {
    float ao = 1.0f;
    if (hit.found()) {
      SurfacePoint s = surface_point(bvh_, hit, ray.direction);
      const TriangleMesh& mesh = scene_.meshes[s.mesh];
      write_visible_point(out, layout_, hit.t, s, albedo_channel(material_at(scene_, hit, ray.direction, s)), mesh);
      // s.spawn(offset_, d, radius_) with its two possible origins (the side of
      // the geometric normal the ray leaves through) computed once, not per ray.
      const glm::vec3 front = offset_.origin(s.p, s.ng, s.lift), back = offset_.origin(s.p, -s.ng, s.lift);
      ao = float(occlusion_estimate(
          bvh_, s.n, spp_, rng,
          [&](glm::vec3 d) { return embree::Ray{glm::dot(s.ng, d) >= 0.0f ? front : back, d, 0.0f, radius_}; },
          &rays));
    }
    out[ao_channel_] = ao;
    write3(out, layout_.beauty, glm::vec3(ao));
  }

  std::string to_string() const override {
    return "AoIntegrator[radius=" + std::to_string(radius_) + ", spp=" + std::to_string(spp_) + ", cosine-weighted, " +
           offset_.to_string() + "]";
  }

 private:
  const Scene& scene_;
  const SceneBvh& bvh_;
  const OffsetRule& offset_;
  channels::StandardLayout layout_;
  int ao_channel_;
  float radius_;
  int spp_;
};

}  // namespace

double ambient_occlusion(const SceneBvh& bvh, glm::vec3 point, glm::vec3 normal, float radius, int samples,
                         std::uint32_t seed) {
  if (samples < 1) return 1.0;
  Rng rng(0, 0, 0, seed);
  const glm::vec3 n = glm::normalize(normal);
  const glm::vec3 origin = wachter_binder_offset(point, n);
  return occlusion_estimate(bvh, n, samples, rng, [&](glm::vec3 d) { return embree::Ray{origin, d, 0.0f, radius}; },
                            nullptr);
}

std::vector<SettingSpec> ao_settings() { return {kSpp, kRadius}; }

std::unique_ptr<Integrator> make_ao_integrator(const IntegratorInputs& in, Settings& settings) {
  return std::make_unique<AoIntegrator>(in, settings);
}

}  // namespace duo::raytrace
