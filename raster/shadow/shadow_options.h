#pragma once
// How the rasterizer renders and tests shadow maps. Every field is read from
// duo::Settings under its key (shown in brackets); the defaults here are the
// defaults of those settings.
//
// The bias is slope-scaled depth bias on the caster side: during the shadow
// pass, glPolygonOffset(factor, units) moves each caster's depth away from the
// light by factor·DZ + r·units, where DZ = max(|∂z/∂x|, |∂z/∂y|) is the
// depth slope of the polygon in the map and r the smallest resolvable depth
// step (shadow maps are 24-bit fixed point, so r = 2⁻²⁴ of the light's depth
// range everywhere in the map). Receivers then compare unbiased depths
// (raster/shaders/shadow_hard.glsl).
#include <string>

#include "common/util/settings.h"

namespace duo::raster {

struct ShadowOptions {
  // [shadow.resolution] Texels per side of each shadow map, and of each face
  // of a point light's cube (which so needs 6× the memory: 8192 → 1.5 GiB).
  // A power of two from 128 to 8192.
  int resolution = 2048;

  // [shadow.polygon_offset_factor] Slope-scaled bias, in multiples of the
  // caster's depth slope DZ: it covers the depth a tilted surface gains across
  // a texel, which is what the receiver's own texel gets wrong. 2.0 is
  // Filament's polygonOffsetSlope. Any finite value (0 disables it).
  float polygon_offset_factor = 2.0f;

  // [shadow.polygon_offset_units] Constant bias, in depth-resolution steps r
  // (2⁻²⁴ of the light's depth range). It covers what the slope term cannot:
  // surfaces facing the light squarely (DZ ≈ 0) still differ by rounding
  // between the rasterised caster depth and the receiver's depth recomputed
  // from its G-buffer position. Measured here (llvmpipe, factor 2, 2048²):
  // 0 leaves acne on the ground under a point light's cube face, 0.5 is the
  // least that renders every test scene and the Cornell box clean, so 4.0
  // keeps an 8× margin at the cost of 4·2⁻²⁴ ≈ 2.4e-7 of the range (0.0002 mm
  // of the Cornell box's ~670 mm). Filament's 0.5 would sit at the edge here.
  // Any finite value.
  float polygon_offset_units = 4.0f;

  // Reads the settings above; throws InputError for a value out of range.
  static ShadowOptions read(Settings& settings);

  // "hard, resolution 2048, polygon offset factor 2 units 4", for reports.
  std::string to_string() const;
};

}  // namespace duo::raster
