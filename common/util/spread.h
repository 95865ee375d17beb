#pragma once
// Repeated measurements summarised as every timing in the project reports
// them (bench figures, suite costs): the median, with the min and max. These
// machines are noisy, so one run says little. The median of an even count is
// the mean of the middle two.
#include <algorithm>
#include <vector>

namespace duo {

struct Spread {
  double median = 0.0, min = 0.0, max = 0.0;
};

inline Spread spread_of(std::vector<double> runs) {
  if (runs.empty()) return {};
  std::sort(runs.begin(), runs.end());
  const std::size_t n = runs.size();
  return {n % 2 ? runs[n / 2] : 0.5 * (runs[n / 2 - 1] + runs[n / 2]), runs.front(), runs.back()};
}

}  // namespace duo
