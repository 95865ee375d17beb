#pragma once
// Exact Euclidean distance transform (Felzenszwalb & Huttenlocher, "Distance
// Transforms of Sampled Functions", Theory of Computing 8, 2012): for every
// pixel, the distance in pixels to the nearest pixel of a set. Two passes of the
// 1-D lower-envelope-of-parabolas algorithm, columns then rows: O(w·h).
#include <cstdint>
#include <vector>

namespace duo {

// `in_set` has w·h flags, row-major. Returns the distance to the nearest flagged
// pixel; +inf everywhere when no pixel is flagged.
std::vector<float> distance_transform(const std::vector<std::uint8_t>& in_set, int w, int h);

}  // namespace duo
