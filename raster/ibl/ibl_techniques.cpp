#include "raster/ibl/ibl_technique.h"

#include "raster/registry.h"

namespace duo::raster {

// The registration: one line per technique, each defined in <name>_ibl.cpp.
#define DUO_IBL_TECHNIQUES(X) \
  X(split_sum)                \
  X(mean)

#define DUO_DECLARE(name) IblTechniqueType name##_ibl();
DUO_IBL_TECHNIQUES(DUO_DECLARE)
#undef DUO_DECLARE

const std::vector<IblTechniqueType>& ibl_techniques() {
#define DUO_ENTRY(name) name##_ibl(),
  static const std::vector<IblTechniqueType> techniques = {DUO_IBL_TECHNIQUES(DUO_ENTRY)};
#undef DUO_ENTRY
  return techniques;
}

const IblTechniqueType* find_ibl_technique(std::string_view name) { return find_named(ibl_techniques(), name); }

}  // namespace duo::raster
