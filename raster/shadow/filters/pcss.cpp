// Percentage-closer soft shadows (Fernando, SIGGRAPH 2005 sketch).
#include "raster/shadow/filters/disk_taps.h"
#include <sstream>

#include "raster_shaders.h"

namespace duo::raster {

ShadowFilterType pcss_filter() {
  return {.name = "pcss",
          .summary = "a blocker search, then disk PCF over the penumbra the light's size gives (Fernando 2005)",
          .settings = {poisson_samples_setting(),
                       {{.key = "shadow.pcss_max_radius", .type = SettingSpec::Type::Real, .fallback = 32.0, .lo = 0,
                         .hi = 128, .lo_open = true, .unit = "texels",
                         .doc = "the largest blocker-search and penumbra radius"},
                        "u_shadow_pcss_max_radius"}},
          .glsl = {glsl::shadow_disk, glsl::pcss},
          .describe = [](const FilterValues& v) {
            std::ostringstream s;
            s << v.integer("shadow.poisson_samples") << " taps max radius " << float(v.number("shadow.pcss_max_radius"))
              << " texels";
            return s.str();
          }};
}

}  // namespace duo::raster
