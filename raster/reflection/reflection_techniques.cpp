#include "raster/reflection/reflection_technique.h"

#include "raster/registry.h"

namespace duo::raster {

// The registration: one line per technique, each defined in <name>_reflection.cpp.
#define DUO_REFLECTION_TECHNIQUES(X) \
  X(environment)                     \
  X(cube_static)                     \
  X(cube_dynamic)                    \
  X(planar)

#define DUO_DECLARE(name) ReflectionTechniqueType name##_reflection();
DUO_REFLECTION_TECHNIQUES(DUO_DECLARE)
#undef DUO_DECLARE

const std::vector<ReflectionTechniqueType>& reflection_techniques() {
#define DUO_ENTRY(name) name##_reflection(),
  static const std::vector<ReflectionTechniqueType> techniques = {DUO_REFLECTION_TECHNIQUES(DUO_ENTRY)};
#undef DUO_ENTRY
  return techniques;
}

const ReflectionTechniqueType* find_reflection_technique(std::string_view name) {
  return find_named(reflection_techniques(), name);
}

}  // namespace duo::raster
