#include "suite/backend.h"

#include "common/util/error.h"
#include "raster/raster_renderer.h"
#include "raster/raster_settings.h"
#include "suite/suite_file.h"
#include "raytrace/integrators/integrator.h"
#include "raytrace/raytrace_renderer.h"

namespace duo::suite {

std::vector<std::string> backend_names() {
  std::vector<std::string> names = {"raster"};
  for (const std::string& n : raytrace::integrator_names()) names.push_back(n);
  return names;
}

bool is_backend(const std::string& name) {
  for (const std::string& n : backend_names())
    if (n == name) return true;
  return false;
}

std::string ray_traced_backends() {
  const std::vector<std::string> names = raytrace::integrator_names();
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return s;
}

std::vector<std::pair<std::string, std::vector<SettingGroup>>> setting_groups_of(const std::string& backend,
                                                                                  bool suite_fields) {
  std::vector<std::pair<std::string, std::vector<SettingGroup>>> backends;
  if (suite_fields) {
    backends.emplace_back("suite file", suite::suite_fields());
    return backends;
  }
  if (backend.empty() || backend == "raster") backends.emplace_back("raster", raster::setting_groups());
  for (const std::string& name : raytrace::integrator_names())
    if (backend.empty() || backend == name) backends.emplace_back(name, raytrace::setting_groups(name));
  return backends;
}

nlohmann::json settings_listing(const std::string& backend, bool suite_fields) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [name, groups] : setting_groups_of(backend, suite_fields))
    for (const SettingGroup& g : groups)
      for (const SettingSpec& s : g.settings)
        out.push_back({{"backend", name}, {"group", g.title}, {"key", s.key}, {"accepts", accepted_values(s)},
                       {"default", s.fallback}, {"required", s.required}, {"unit", s.unit}, {"doc", s.doc}});
  return out;
}

RenderResult render_with(const std::string& backend, const Scene& scene, Settings& settings,
                         const BackendOptions& options) {
  if (backend == "raster") return raster::render(scene, settings);
  if (!is_backend(backend)) throw InputError("unknown backend '" + backend + "' (raster or " + ray_traced_backends() + ")");
  return raytrace::render(scene, settings,
                          {.threads = options.threads, .integrator = backend, .progress = options.progress});
}

}  // namespace duo::suite
