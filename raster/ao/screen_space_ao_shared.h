#pragma once
// C++ side of raster/shaders/screen_space_ao_shared.glsl.
namespace duo::raster::ao_shared {
#include "raster/shaders/screen_space_ao_shared.glsl"
}  // namespace duo::raster::ao_shared
