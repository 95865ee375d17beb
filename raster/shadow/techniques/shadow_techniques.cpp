#include "raster/shadow/techniques/shadow_technique.h"

#include <stdexcept>

#include "raster/registry.h"

namespace duo::raster {

// The registration: one line per technique, each defined in <name>.cpp.
#define DUO_SHADOW_TECHNIQUES(X) \
  X(shadow_map)                  \
  X(cascades)                    \
  X(planar)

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

const ShadowTechniqueType& shadow_technique(std::string_view name) {
  const ShadowTechniqueType* t = find_shadow_technique(name);
  if (!t) throw std::logic_error("no shadow technique '" + std::string(name) + "' is registered");
  return *t;
}

}  // namespace duo::raster
