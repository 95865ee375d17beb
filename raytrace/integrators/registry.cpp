// The name → factory table of the ray tracer's integrators: one entry each.
#include <utility>

#include "common/util/error.h"
#include "raytrace/integrators/integrator.h"

namespace duo::raytrace {
const std::vector<IntegratorEntry>& integrators() {
  static const std::vector<IntegratorEntry> table = {
      {"raytrace", "Whitted ray tracing: direct light with shadow rays, mirror reflections", make_whitted_integrator,
       whitted_settings},  // integrators/whitted.cpp
      {"ao", "ambient occlusion: the unoccluded fraction of the cosine-weighted hemisphere", make_ao_integrator,
       ao_settings},  // integrators/ao.cpp
      {"pathtrace", "unidirectional path tracing with light sampling and MIS", make_path_integrator,
       path_settings},  // integrators/path.cpp
  };
  return table;
}

std::vector<std::string> integrator_names() {
  std::vector<std::string> names;
  for (const IntegratorEntry& e : integrators()) names.push_back(e.name);
  return names;
}

std::unique_ptr<Integrator> make_integrator(const std::string& name, const IntegratorInputs& inputs,
                                            Settings& settings) {
  for (const IntegratorEntry& e : integrators())
    if (name == e.name) return e.make(inputs, settings);
  std::string known;
  for (const std::string& n : integrator_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("raytrace: unknown integrator '" + name + "' (known: " + known + ")");
}

}  // namespace duo::raytrace
