#pragma once
// C++ side of raster/shaders/reflection_shared.glsl.
namespace duo::raster::reflection_shared {
#include "raster/shaders/reflection_shared.glsl"
}  // namespace duo::raster::reflection_shared
