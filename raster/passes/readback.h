#pragma once
// Readback: copies the G-buffer and lighting targets into a duo::Image with
// channels::standard(scene). GL's row 0 is the bottom of the picture and the
// Image's the top, so rows are flipped. The raster channels come straight
// from the G-buffer: depth is its stored camera distance, normal its
// camera-facing shading normal, albedo its albedo channel, objectid its id.
#include "common/image/image.h"
#include "common/scene/scene.h"
#include "raster/passes/gbuffer_pass.h"
#include "raster/passes/lighting_pass.h"

namespace duo::raster {

Image read_back(const Scene& scene, const GBuffer& gbuffer, const Lighting& lighting);

}  // namespace duo::raster
