#pragma once
// Renders a bundled scene with both backends, each image carrying its scene
// description (as `duorender render` writes it), for the comparison tests.
#include <filesystem>
#include <string>

#include "common/render/render_result.h"
#include "common/render/scene_description.h"
#include "common/scene/scene_loader.h"
#include "common/util/settings.h"
#include "raster/raster_renderer.h"
#include "raytrace/raytrace_renderer.h"
#include "tests/raster/test_scenes.h"

namespace duo::test {

inline Scene bundled_scene(const std::string& name) {
  return load_scene(std::filesystem::path(DUO_SCENES_DIR) / (name + ".json"));
}

// `settings` as KEY=VALUE pairs given to --set, e.g. {{"raytrace.light_samples", 64}}.
inline RenderResult render_raytrace(const Scene& scene,
                                    const std::vector<std::pair<std::string, nlohmann::json>>& settings = {}) {
  Settings s;
  for (const auto& [key, value] : settings) s.set(key, value);
  RenderResult r = raytrace::render(scene, s);
  describe_scene(scene, r.image);
  return r;
}

// render_raster: tests/raster/test_scenes.h (linked into the comparison tests).

}  // namespace duo::test
