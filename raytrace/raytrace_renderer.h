#pragma once
// The ray-tracing backend: Embree 3 + oneTBB, the reference side of every comparison.
#include <string>

#include "common/render/render_result.h"
#include "common/scene/scene.h"
#include "common/util/setting_spec.h"
#include "common/util/settings.h"

namespace duo::raytrace {

struct RenderOptions {
  int threads = 0;  // worker threads; 0 = all cores. The image does not depend on it.
                    // More than the cores is honoured (a scoped tbb::global_control).
  // The integrator, by its name in integrators/registry.cpp: "raytrace" (Whitted:
  // direct lighting + mirrors), "ao" (ambient occlusion), "pathtrace" (path tracing).
  std::string integrator = "raytrace";
  bool progress = true;  // a progress line with ETA on stderr, if it is a terminal and the render takes > 1 s
};

// Renders `scene` with options.integrator and returns the beauty plus
// channels::standard(scene), then the integrator's own channels (each
// integrator's file documents them).
//
// Settings read here, declared by renderer_settings() (each integrator reads
// its own, see its file and integrators()): aa, seed, raytrace.offset,
// raytrace.robust, raytrace.camera_relative.
//
// What comes back (raytrace/raytrace_renderer.cpp): passes "bvh_build" then
// "trace" (wall-clock ms); device "Embree <version>, <n> threads"; and image
// metadata "raytrace.integrator" (its to_string()), "raytrace.primary_rays",
// "raytrace.shadow_rays", "raytrace.secondary_rays" (counts, for Mrays/s),
// "raytrace.samples_per_pixel", "raytrace.degenerate_triangles" (zero-area
// triangles left out of the BVH) and "raytrace.nonfinite_samples" (camera
// samples with a NaN or infinite value, left out of their pixel's mean).
// Throws InputError for an inconsistent scene (bad camera size, mesh indices,
// normal count, material index), an unknown integrator or a bad or unused
// setting, RuntimeFailure for an Embree error.
RenderResult render(const Scene& scene, Settings& settings, const RenderOptions& options = {});

// The settings render() reads for every integrator.
std::vector<SettingSpec> renderer_settings();
// For listings: renderer_settings(), then each integrator's (only `integrator`'s when one is named).
std::vector<SettingGroup> setting_groups(const std::string& integrator = "");

}  // namespace duo::raytrace
