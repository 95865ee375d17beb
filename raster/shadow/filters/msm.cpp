// Moment shadow maps, Hamburger 4MSM (Peters & Klein, I3D 2015).
#include <sstream>

#include <glm/glm.hpp>

#include "raster/shadow/filters/shadow_filter.h"
#include "raster/shadow/vsm_options.h"
#include "raster_shaders.h"

namespace duo::raster {
namespace msm {  // msm.glsl's shared part, as the shaders compute it
using namespace glm;
#define DUO_SHARED inline
#include "raster/shadow/filters/msm.glsl"
#undef DUO_SHARED
}  // namespace msm

ShadowFilterType msm_filter() {
  return {.name = "msm",
          .summary = "moment shadow maps: four filtered depth moments, Hamburger 4MSM (Peters & Klein, I3D 2015)",
          .map = ShadowMapKind::Moments,
          .settings = {{{.key = "shadow.msm_moment_bias", .type = SettingSpec::Type::Real, .fallback = 3e-5, .lo = 0,
                         .hi = 1, .hi_open = true,
                         .doc = "α: the moments mixed with (½, ½, ½, ½) before the reconstruction (the paper's "
                                "value for its 16-bit maps)"},
                        "u_msm_moment_bias"}},
          .glsl = {glsl::msm},
          .describe = [](const FilterValues& v) {
            std::ostringstream s;
            s << "moment bias " << float(v.number("shadow.msm_moment_bias"));
            return s.str();
          },
          .moment_formats = {"rgba32f"},
          .moment_settings = {"shadow.vsm_bleed_reduction"},
          .far_moments = [](const VsmOptions&) { return msm::msm_moments(1.0f); }};
}

}  // namespace duo::raster
