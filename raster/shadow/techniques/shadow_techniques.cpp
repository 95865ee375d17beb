#include "raster/shadow/techniques/shadow_technique.h"

#include <stdexcept>

#include "common/util/error.h"
#include "raster/registry.h"
#include "raster/shadow/filters/shadow_filter.h"
#include "raster/shadow/vsm_options.h"

namespace duo::raster {

// The registration: one line per technique, each defined in <name>.cpp.
#define DUO_SHADOW_TECHNIQUES(X) \
  X(shadow_map)                  \
  X(cascades)                    \
  X(planar)                      \
  X(lightmap)

#define DUO_DECLARE(name) ShadowTechniqueType name##_shadow_technique();
DUO_SHADOW_TECHNIQUES(DUO_DECLARE)
#undef DUO_DECLARE

const std::vector<ShadowTechniqueType>& shadow_techniques() {
#define DUO_ENTRY(name) name##_shadow_technique(),
  static const std::vector<ShadowTechniqueType> techniques = {DUO_SHADOW_TECHNIQUES(DUO_ENTRY)};
#undef DUO_ENTRY
  return techniques;
}

const ShadowTechniqueType* find_shadow_technique(std::string_view name) {
  return find_named(shadow_techniques(), name);
}

void refuse_map_settings(const Settings& settings, const std::string& technique, const std::string& why) {
  const auto refuse = [&](const std::string& key) {
    if (settings.contains(key))
      throw InputError("--set " + key + " contradicts --set shadow.technique=" + technique + ": " + why);
  };
  for (const ShadowTechniqueType& t : shadow_techniques())
    if (t.renders_maps)
      for (const SettingSpec& s : t.settings()) refuse(s.key);
  for (const ShadowFilterType& f : shadow_filters())
    for (const FilterSetting& s : f.settings) refuse(s.spec.key);
  for (const SettingSpec& s : moment_map_settings()) refuse(s.key);
}

const ShadowTechniqueType& shadow_technique(std::string_view name) {
  const ShadowTechniqueType* t = find_shadow_technique(name);
  if (!t) throw std::logic_error("no shadow technique '" + std::string(name) + "' is registered");
  return *t;
}

}  // namespace duo::raster
