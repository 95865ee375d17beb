#include "raster/ao/ao_technique.h"

#include "raster/registry.h"

namespace duo::raster {

// The registration: one line per technique, each defined in its own file
// (baked_ao_technique.cpp, screen_space_ao_technique.cpp).
#define DUO_AO_TECHNIQUES(X) \
  X(baked)                   \
  X(ssao)                    \
  X(gtao)

#define DUO_DECLARE(name) AoTechniqueType name##_ao_technique();
DUO_AO_TECHNIQUES(DUO_DECLARE)
#undef DUO_DECLARE

const std::vector<AoTechniqueType>& ao_techniques() {
#define DUO_ENTRY(name) name##_ao_technique(),
  static const std::vector<AoTechniqueType> techniques = {DUO_AO_TECHNIQUES(DUO_ENTRY)};
#undef DUO_ENTRY
  return techniques;
}

const AoTechniqueType* find_ao_technique(std::string_view name) {
  return find_named(ao_techniques(), name);
}

}  // namespace duo::raster
