#pragma once
// Every bench figure is the median of repeated runs, with their min and max:
// these machines are noisy, so one run says little.
#include <algorithm>
#include <vector>

namespace duo::bench {

// Repeats of a measurement that lasts a few ms (primary rays of one frame), so
// its median is not one noisy sample.
inline constexpr int kShortRuns = 15;

struct RunStats {
  double median = 0.0, min = 0.0, max = 0.0;
};

inline RunStats run_stats(std::vector<double> runs) {
  if (runs.empty()) return {};
  std::sort(runs.begin(), runs.end());
  return {runs[runs.size() / 2], runs.front(), runs.back()};
}

}  // namespace duo::bench
