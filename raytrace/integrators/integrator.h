#pragma once
// The interface every ray-tracing integrator implements, and the name → factory
// table (integrators/registry.cpp) the renderer picks from.
//
// The renderer (raytrace_renderer.cpp) owns the pixel loop: for every pixel it
// takes aa×aa subpixel strata at their centres (aa = 1: the pixel centre exactly),
// samples_per_stratum() camera samples in each, seeds an Rng from (pixel, sample
// index, seed) for each, lets the integrator fill a scratch pixel, drops samples
// with a non-finite value, and box-filters (averages) the rest into the image.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/render/channels.h"
#include "common/scene/scene.h"
#include "common/util/setting_spec.h"
#include "common/util/settings.h"
#include "raytrace/embree/device.h"
#include "raytrace/embree/scene_build.h"
#include "raytrace/sampling/rng.h"
#include "raytrace/surface.h"

namespace duo::raytrace {

// The most camera samples one pixel may take, aa² · spp (setting spp, CLI --spp): a
// million is days of path tracing per megapixel, and keeps every per-tile count
// (1024 pixels × this) well inside 64 bits and the pixel's sample count inside an int.
inline constexpr int kMaxSamplesPerPixel = 1 << 20;

struct RayCount {
  std::uint64_t primary = 0;    // camera rays
  std::uint64_t shadow = 0;     // any-hit rays to lights (and AO rays)
  std::uint64_t secondary = 0;  // closest-hit rays after the camera's (mirror, path bounces)
};

// What an integrator is built from. It reads its own settings with the default
// beside each read.
struct IntegratorInputs {
  const Scene& scene;
  const SceneBvh& bvh;
  const OffsetRule& offset;  // how secondary rays leave surfaces (raytrace.offset)
};

class Integrator {
 public:
  virtual ~Integrator() = default;

  // Channels written after channels::standard(scene), in this order.
  virtual std::vector<std::string> extra_channels() const { return {}; }
  // Camera samples in each subpixel stratum (spp for the path tracer).
  virtual int samples_per_stratum() const { return 1; }

  // One camera sample: writes every channel of the image's layout into `out`
  // (zeroed beforehand) for the camera ray `ray` (unit direction), whose closest
  // hit `hit` the renderer has already traced (camera rays go to Embree as one
  // coherent stream per tile; hit is what bvh.intersect(ray) returns). The
  // camera ray is counted by the renderer. Thread-safe; its only randomness is `rng`.
  virtual void sample(const embree::Ray& ray, const embree::Hit& hit, Rng& rng, std::span<float> out,
                      RayCount& rays) const = 0;

  virtual std::string to_string() const = 0;
};

// out[index[k]] = value[k] for the three channels of a colour or vector (e.g. layout.beauty).
inline void write3(std::span<float> out, std::span<const int, 3> index, glm::vec3 value) {
  for (int k = 0; k < 3; ++k) out[index[k]] = value[k];
}

// A material's albedo channel (common/render/channels.h): mirror: reflectance; emitter: 0.
inline glm::vec3 albedo_channel(const SurfaceMaterial& m) {
  return m.type == MaterialType::Mirror ? m.reflectance : m.type == MaterialType::Emissive ? glm::vec3(0.0f) : m.albedo;
}

// The visible point's coverage (1: the renderer's mean over samples makes it
// the covered fraction), depth, normal, albedo and objectid channels.
inline void write_visible_point(std::span<float> out, const channels::StandardLayout& layout, float depth,
                                const SurfacePoint& s, glm::vec3 albedo, const TriangleMesh& mesh) {
  out[layout.alpha] = 1.0f;
  out[layout.depth] = depth;
  write3(out, layout.normal, s.n);
  write3(out, layout.albedo, albedo);
  out[layout.objectid] = float(mesh.object_id);
}

using IntegratorFactory = std::unique_ptr<Integrator> (*)(const IntegratorInputs&, Settings&);

// One registered integrator: a backend name, what it computes, its settings
// (declared in its file, read by its constructor) and its factory.
struct IntegratorEntry {
  const char* name;
  const char* summary;
  IntegratorFactory make;
  std::vector<SettingSpec> (*settings)();
};
const std::vector<IntegratorEntry>& integrators();  // in table order

// The registered names ("raytrace", "ao", "pathtrace"), in table order.
std::vector<std::string> integrator_names();
// Builds integrator `name`; throws InputError for an unknown name.
std::unique_ptr<Integrator> make_integrator(const std::string& name, const IntegratorInputs& inputs,
                                            Settings& settings);

// Factories and settings, one pair per integrator file.
std::unique_ptr<Integrator> make_whitted_integrator(const IntegratorInputs&, Settings&);
std::unique_ptr<Integrator> make_ao_integrator(const IntegratorInputs&, Settings&);
std::unique_ptr<Integrator> make_path_integrator(const IntegratorInputs&, Settings&);
std::vector<SettingSpec> whitted_settings();
std::vector<SettingSpec> ao_settings();
std::vector<SettingSpec> path_settings();

}  // namespace duo::raytrace
