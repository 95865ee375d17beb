#pragma once
// The backends a render names: the rasterizer, or one of the ray tracer's
// integrators (raytrace/integrators/registry.cpp); and the one dispatch
// between them, which the CLI and the suite share.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/render/render_result.h"
#include "common/scene/scene.h"
#include "common/util/setting_spec.h"
#include "common/util/settings.h"

namespace duo::suite {

// "raster", then the integrators in their table order.
std::vector<std::string> backend_names();
bool is_backend(const std::string& name);
// "raytrace, ao or pathtrace": the ray-traced backends, for messages.
std::string ray_traced_backends();

struct BackendOptions {
  int threads = 0;       // the ray tracer's worker threads, 0 = all cores (the raster's: LP_NUM_THREADS)
  bool progress = true;  // the ray tracer's progress line on a terminal
};

// The registered --set settings of `backend` ("": every backend, in
// backend_names() order), by backend and group; with `suite_fields`, a suite
// file's fields instead.
std::vector<std::pair<std::string, std::vector<SettingGroup>>> setting_groups_of(const std::string& backend,
                                                                                  bool suite_fields = false);
// The same as the rows of `duorender settings --json`: {backend, group, key,
// accepts, default, required, unit, doc}.
nlohmann::json settings_listing(const std::string& backend, bool suite_fields = false);

// Renders `scene` with `backend`, reading `settings`; throws InputError for an unknown backend.
RenderResult render_with(const std::string& backend, const Scene& scene, Settings& settings,
                         const BackendOptions& options = {});

}  // namespace duo::suite
