#pragma once
// Every beauty metric on a deterministic 1920×1080 render-like pair (smooth
// shading and an edge, against the same with noise and a shifted edge, so FLIP's
// feature filters have work), in milliseconds.
#include <string>
#include <vector>

#include "bench/run_stats.h"

namespace duo::bench {

struct MetricThroughput {
  std::string metric;
  RunStats ms;
  double megapixels_per_s = 0.0;  // at the median
};

std::vector<MetricThroughput> metric_throughput(int runs);

}  // namespace duo::bench
