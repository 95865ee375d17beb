// The environment's mean radiance for both terms: L_spec = L_diff = L̄, the
// ambient every other material gets. Exact for a constant environment; for
// any other it is the split-sum with a fully blurred environment, the
// baseline the prefiltered one improves on. Smooth surfaces still reflect the
// environment along the reflected ray.
#include "raster/frame_passes.h"
#include "raster/ibl/ibl_options.h"
#include "raster/ibl/ibl_technique.h"
#include "raster/shaders/raster_shared.h"

namespace duo::raster {

IblTechniqueType mean_ibl() {
  return {.name = "mean",
          .summary = "the environment's mean radiance for diffuse and specular light",
          .settings = [] { return std::vector<SettingSpec>{}; },
          .read = [](Settings&, IblOptions&) {},
          .describe = [](const IblOptions&) { return std::string("mean"); },
          .prepare = [](Frame& f) { f.extras.ibl = IblLighting{.mode = shared::DUO_IBL_MEAN}; }};
}

}  // namespace duo::raster
