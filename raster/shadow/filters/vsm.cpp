// Variance shadow maps (Donnelly & Lauritzen, I3D 2006).
#include "raster/shadow/filters/shadow_filter.h"
#include "raster/shadow/moments.h"
#include "raster/shadow/vsm_options.h"
#include "raster_shaders.h"

namespace duo::raster {

ShadowFilterType vsm_filter() {
  return {.name = "vsm",
          .summary = "variance shadow maps: filtered (d, d²) and Chebyshev's bound (Donnelly & Lauritzen, I3D 2006)",
          .map = ShadowMapKind::Moments,
          .glsl = {glsl::vsm},
          .moment_formats = {"rg32f"},
          .moment_settings = {"shadow.vsm_min_variance", "shadow.vsm_bleed_reduction"},
          .far_moments = [](const VsmOptions&) { return glm::vec4(moments::vsm_moments(1.0f, 0.0f, 0.0f), 0.0f, 0.0f); }};
}

}  // namespace duo::raster
