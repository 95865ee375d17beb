#pragma once
// C++ side of raster/shaders/shadow_shared.glsl.
namespace duo::raster::shadow_shared {
#include "raster/shaders/shadow_shared.glsl"
}  // namespace duo::raster::shadow_shared
