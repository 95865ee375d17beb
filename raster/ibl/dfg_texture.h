#pragma once
// The split-sum's environment-BRDF table (common/shading/dfg_table.h) as a GL
// texture: RGB32F, 32 × 32 over (n·wo, roughness), bilinear, clamped, for
// the DUO_UNIT_DFG lookups of the passes that shade metallic-roughness.
#include "raster/gl/object.h"

namespace duo::raster {

gl::Texture upload_dfg_table();

}  // namespace duo::raster
