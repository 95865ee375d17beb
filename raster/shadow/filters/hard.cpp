// Hard shadows: one comparison of the nearest texel (Williams 1978).
#include "raster/shadow/filters/shadow_filter.h"
#include "raster_shaders.h"

namespace duo::raster {

ShadowFilterType hard_filter() {
  return {.name = "hard",
          .summary = "the nearest texel, one depth comparison (Williams, SIGGRAPH 1978): visibility 0 or 1",
          .glsl = {glsl::hard}};
}

}  // namespace duo::raster
