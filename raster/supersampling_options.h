#pragma once
// Supersampling, read from duo::Settings under its key (in brackets); the
// default here is the setting's default.
//
// With aa = k > 1 the G-buffer and lighting passes render at (k·width) ×
// (k·height), so the samples of pixel (x, y) sit at the centres of a k × k
// ordered grid of strata, film position (x + (sx + ½)/k, y + (sy + ½)/k) with
// sx, sy in 0 … k−1 (film y grows downwards, as image rows do): the pattern the
// ray tracer traces with one camera sample per stratum
// (raytrace/raytrace_renderer.cpp). The resolve pass (raster/passes/resolve_pass.h)
// then box-filters each block to one pixel on the GPU, as the ray tracer does,
// so both backends agree at silhouettes. Shadow maps do not change with aa.
#include <string>

#include "common/util/settings.h"

namespace duo::raster {

struct SupersamplingOptions {
  // [aa] Strata per side of each pixel (k above): k² samples per pixel. An
  // integer from 1 to 64; 1 samples the pixel centre only and runs no resolve
  // pass, exactly as a render without supersampling.
  int aa = 1;

  // Reads the setting above; throws InputError for a value out of range or
  // not an integer.
  static SupersamplingOptions read(Settings& settings);

  // "4x4 stratum centres, box filter", or "1x1: pixel centre", for reports.
  std::string to_string() const;
};

}  // namespace duo::raster
