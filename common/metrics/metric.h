#pragma once
// Image-error metrics of the beauty (R, G, B, linear radiance). Each metric is
// one file that opens with its formula, and one line in the table of
// metric_table.cpp; `duorender compare` reports every entry of the table.
#include <functional>
#include <string>
#include <vector>

#include "common/image/image.h"
#include "common/metrics/pixel_mask.h"

namespace duo {

struct MetricInput {
  const Image& reference;           // has R, G, B; finite everywhere (compare zeroes non-finite pixels and masks them out)
  const Image& test;                // the same size
  const PixelMask& mask;            // pixels the value averages over; empty = every pixel
  double pixels_per_degree = 67.02; // FLIP's viewing condition: 0.7 m from a 0.7 m wide 3840-pixel screen
};

struct MetricResult {
  double value = 0.0;              // the metric over the mask
  std::vector<float> error_map;    // per pixel, row-major like Image; empty when the metric has none
};

struct MetricDefinition {
  std::string name;     // its key under "beauty" in compare.json
  std::string formula;  // one line for reports
  std::function<MetricResult(const MetricInput&)> compute;
};

// Every beauty metric, in report order.
const std::vector<MetricDefinition>& beauty_metrics();

}  // namespace duo
