// The name → factory table of the ray tracer's integrators: one line each.
#include <utility>

#include "common/util/error.h"
#include "raytrace/integrators/integrator.h"

namespace duo::raytrace {
namespace {

const std::pair<const char*, IntegratorFactory> kIntegrators[] = {
    {"raytrace", make_whitted_integrator},  // integrators/whitted.cpp
    {"ao", make_ao_integrator},             // integrators/ao.cpp
    {"pathtrace", make_path_integrator},    // integrators/path.cpp
};

}  // namespace

std::vector<std::string> integrator_names() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : kIntegrators) names.push_back(name);
  return names;
}

std::unique_ptr<Integrator> make_integrator(const std::string& name, const IntegratorInputs& inputs,
                                            Settings& settings) {
  for (const auto& [entry, factory] : kIntegrators)
    if (name == entry) return factory(inputs, settings);
  std::string known;
  for (const std::string& n : integrator_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("raytrace: unknown integrator '" + name + "' (known: " + known + ")");
}

}  // namespace duo::raytrace
