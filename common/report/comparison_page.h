#pragma once
// The report page of one comparison: the two renders, the FLIP and absolute
// error maps, a shadow artefact overlay per light, and the tables of compare.json.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/image/image.h"
#include "common/metrics/comparison.h"
#include "common/report/html_report.h"

namespace duo {

// `json` is comparison_json(c, reference, test); the page keeps pointers to the
// images, so they must outlive it.
ReportPage comparison_page(const Comparison& c, const nlohmann::json& json, const Image& reference, const Image& test);

// The FLIP map of a comparison in the magma colour map, as PNG bytes (--heatmap).
std::vector<std::uint8_t> flip_heatmap_png(const Comparison& c);

}  // namespace duo
