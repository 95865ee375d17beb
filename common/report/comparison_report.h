#pragma once
// The comparison as JSON (compare.json) and as a short readable summary.
#include <string>

#include <nlohmann/json.hpp>

#include "common/image/image.h"
#include "common/metrics/comparison.h"

namespace duo {

// {"beauty": {"rmse", "psnr"}, "objectid_agreement", "shadow": {<light>:
// {"visibility_disagreement", "pixels"}}, "width", "height", plus each image's
// render metadata (backend, device, times) under "reference" and "test"}.
// PSNR of identical images (+inf) is written as null.
nlohmann::json comparison_json(const Comparison& c, const Image& reference, const Image& test);

std::string comparison_summary(const Comparison& c, const Image& reference, const Image& test);

}  // namespace duo
