#pragma once
// The ray-tracing backend: Embree 3 + oneTBB, the reference side of every comparison.
#include "common/render/render_result.h"
#include "common/scene/scene.h"
#include "common/util/settings.h"

namespace duo::raytrace {

struct RenderOptions {
  int threads = 0;  // worker threads; 0 = all cores. The image does not depend on it.
                    // More than the cores is honoured (a scoped tbb::global_control).
};

// Renders `scene` and returns the beauty plus channels::standard(scene). Reads
// its own settings from `settings` with defaults beside the reads.
//
// What comes back (raytrace/raytrace_renderer.cpp): passes "bvh_build" then
// "trace" (wall-clock ms); device "Embree <version>, <n> threads"; and image
// metadata "raytrace.integrator" (its to_string()), "raytrace.primary_rays" and
// "raytrace.shadow_rays" (counts, for Mrays/s). The integrator's model and the
// meaning of each channel: raytrace/integrators/direct.cpp. Settings read: none yet.
// Throws InputError for an inconsistent scene (bad camera size, mesh indices,
// normal count, material index), RuntimeFailure for an Embree error.
RenderResult render(const Scene& scene, Settings& settings, const RenderOptions& options = {});

}  // namespace duo::raytrace
