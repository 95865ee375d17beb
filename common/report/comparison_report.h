#pragma once
// The comparison as JSON (compare.json) and as a short readable summary.
#include <string>

#include <nlohmann/json.hpp>

#include "common/image/image.h"
#include "common/metrics/comparison.h"

namespace duo {

// {"beauty": {<metric>: value, ...}, "objectid_agreement", "shadow": {<light>:
// {"acne_rate", "leak_rate", "visibility_rmse", "boundary_mean_px",
// "boundary_hausdorff_px", "facing_pixels", "by_ndotl": [...],
// "by_boundary_distance": [...]}}, "ao": {...}, "reflection": {...}, "mask":
// {"spec", "pixels_compared", "pixels_excluded", "nonfinite_pixels"},
// "definitions": {...}, "width", "height", and each image's render metadata
// under "reference" and "test"}. Values that do not exist (PSNR of identical
// images, a boundary distance with one boundary missing) are null.
nlohmann::json comparison_json(const Comparison& c, const Image& reference, const Image& test);

std::string comparison_summary(const Comparison& c, const Image& reference, const Image& test);

}  // namespace duo
