#pragma once
// The magma colour map (van der Walt and Smith, matplotlib 1.5, 2015): black
// through purple and orange to pale yellow, perceptually uniform with monotone
// lightness. FLIP (Andersson et al. 2020) shows its error maps in magma, so the
// report's heat maps read the same way as FLIP's own.
#include <array>
#include <cstdint>
#include <vector>

#include "common/image/rgb8_image.h"

namespace duo {

using Rgb8 = std::array<std::uint8_t, 3>;

// 256 sRGB colours from magma(0) = near black to magma(1) = pale yellow.
const std::array<Rgb8, 256>& magma_table();

// The colour for t in [0, 1] (clamped; NaN maps to 0), nearest table entry.
Rgb8 magma(float t);

// A per-pixel map (width·height values, row 0 at the top) coloured by magma(v / max).
Rgb8Image magma_image(const std::vector<float>& values, int width, int height, float max);

}  // namespace duo
