#pragma once
// Every bench figure is the median of repeated runs, with their min and max:
// these machines are noisy, so one run says little.
#include <algorithm>
#include <vector>

namespace duo::bench {

struct RunStats {
  double median = 0.0, min = 0.0, max = 0.0;
};

inline RunStats run_stats(std::vector<double> runs) {
  if (runs.empty()) return {};
  std::sort(runs.begin(), runs.end());
  return {runs[runs.size() / 2], runs.front(), runs.back()};
}

}  // namespace duo::bench
