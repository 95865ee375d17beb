#pragma once
// Which pixels a metric looks at.
#include <cstdint>
#include <vector>

#include "common/image/image.h"

namespace duo {

// One flag per pixel, row-major like Image; empty means "every pixel".
using PixelMask = std::vector<std::uint8_t>;

// Pixels where both images see the same object (objectid equal and non-zero):
// there a difference is the technique's error, not a disagreement about what is
// visible. Both images must have the objectid channel and the same size.
PixelMask same_object_mask(const Image& reference, const Image& test);

std::size_t mask_count(const PixelMask& mask);

}  // namespace duo
