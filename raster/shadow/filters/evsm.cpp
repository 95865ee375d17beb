// Exponential variance shadow maps (Lauritzen & McCool, GI 2008).
#include "raster/shadow/filters/shadow_filter.h"
#include "raster/shadow/moments.h"
#include "raster/shadow/vsm_options.h"
#include "raster_shaders.h"

namespace duo::raster {

ShadowFilterType evsm_filter() {
  return {.name = "evsm",
          .summary = "exponential variance shadow maps: two warped depths' VSM bounds (Lauritzen & McCool, GI 2008)",
          .map = ShadowMapKind::Moments,
          .glsl = {glsl::evsm},
          .moment_formats = {"rgba32f", "rgba16f"},
          .moment_settings = {"shadow.vsm_min_variance", "shadow.vsm_bleed_reduction", "shadow.evsm_exponents"},
          .far_moments = [](const VsmOptions& o) { return moments::evsm_moments(1.0f, o.exponents); }};
}

}  // namespace duo::raster
