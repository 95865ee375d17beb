#pragma once
// C++ side of raster/shaders/raster_shared.glsl.
namespace duo::raster::shared {
#include "raster/shaders/raster_shared.glsl"
}  // namespace duo::raster::shared
