// Percentage-closer filtering with the hardware's bilinear comparison
// (Reeves, Salesin & Cook 1987).
#include "raster/shadow/filters/shadow_filter.h"
#include "raster/shaders/shadow_shared.h"
#include "raster_shaders.h"

namespace duo::raster {

ShadowFilterType pcf_filter() {
  return {.name = "pcf",
          .summary = "N×N hardware-compared bilinear taps one texel apart (Reeves, Salesin & Cook, SIGGRAPH 1987)",
          .settings = {{{.key = "shadow.pcf_size", .type = SettingSpec::Type::Integer, .fallback = 3, .lo = 1,
                         .hi = shadow_shared::DUO_PCF_MAX_SIZE, .odd = true, .unit = "taps per side",
                         .doc = "N taps per side, centred on the receiver; each blends 2×2 texels, so the "
                                "footprint is (N+1)² texels"},
                        "u_shadow_pcf_size"}},
          .glsl = {glsl::pcf},
          .describe = [](const FilterValues& v) {
            const std::string n = std::to_string(v.integer("shadow.pcf_size"));
            return n + "x" + n;
          }};
}

}  // namespace duo::raster
