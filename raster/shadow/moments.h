#pragma once
// C++ side of raster/shaders/moments_shared.glsl: the moments a map stores
// and the visibility a lookup derives from them, exactly as the shaders
// compute them.
#include <glm/glm.hpp>

namespace duo::raster::moments {
using namespace glm;
#define DUO_SHARED inline
#include "raster/shaders/moments_shared.glsl"
#undef DUO_SHARED
}  // namespace duo::raster::moments
