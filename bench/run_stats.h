#pragma once
// Every bench figure is the median of repeated runs, with their min and max
// (common/util/spread.h, the suite's summary too).
#include <vector>

#include "common/util/spread.h"

namespace duo::bench {

// Repeats of a measurement that lasts a few ms (primary rays of one frame), so
// its median is not one noisy sample.
inline constexpr int kShortRuns = 15;

using RunStats = Spread;

inline RunStats run_stats(std::vector<double> runs) { return spread_of(std::move(runs)); }

}  // namespace duo::bench
