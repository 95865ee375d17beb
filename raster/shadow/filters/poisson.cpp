// Poisson-disk PCF with a per-pixel rotation (Isidoro, GDC 2006).
#include "raster/shadow/filters/disk_taps.h"
#include <sstream>

#include "raster_shaders.h"

namespace duo::raster {

ShadowFilterType poisson_filter() {
  return {.name = "poisson",
          .summary = "Poisson-disk PCF of a fixed radius, rotated per pixel (Isidoro, GDC 2006)",
          .settings = {poisson_samples_setting(),
                       {{.key = "shadow.filter_radius", .type = SettingSpec::Type::Real, .fallback = 1.5, .lo = 0,
                         .hi = 64, .lo_open = true, .unit = "texels", .doc = "radius of the disk"},
                        "u_shadow_filter_radius"}},
          .glsl = {glsl::shadow_disk, glsl::poisson},
          .describe = [](const FilterValues& v) {
            std::ostringstream s;
            s << v.integer("shadow.poisson_samples") << " taps radius " << float(v.number("shadow.filter_radius"))
              << " texels";
            return s.str();
          }};
}

}  // namespace duo::raster
