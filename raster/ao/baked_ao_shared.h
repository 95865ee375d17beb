#pragma once
// C++ side of raster/shaders/ao_bake_shared.glsl (its constants only).
namespace duo::raster::ao_bake {
#include "raster/shaders/ao_bake_shared.glsl"
}  // namespace duo::raster::ao_bake
