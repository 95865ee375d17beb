#pragma once
// The rasterizer backend: headless OpenGL 4.5 core through EGL, deferred shading.
#include "common/render/render_result.h"
#include "common/scene/scene.h"
#include "common/util/settings.h"

namespace duo::raster {

// Renders `scene` and returns the beauty plus channels::standard(scene). Reads
// its own settings from `settings` (e.g. shadow.resolution) with defaults beside
// the reads. Throws RuntimeFailure listing what was tried when no GL 4.5 context
// can be made, InputError for a bad setting.
RenderResult render(const Scene& scene, Settings& settings);

}  // namespace duo::raster
