#pragma once
// The ray-tracing backend: Embree 3 + oneTBB, the reference side of every comparison.
#include "common/render/render_result.h"
#include "common/scene/scene.h"
#include "common/util/settings.h"

namespace duo::raytrace {

struct RenderOptions {
  int threads = 0;  // worker threads; 0 = all cores. The image does not depend on it.
};

// Renders `scene` and returns the beauty plus channels::standard(scene). Reads
// its own settings from `settings` with defaults beside the reads.
RenderResult render(const Scene& scene, Settings& settings, const RenderOptions& options = {});

}  // namespace duo::raytrace
