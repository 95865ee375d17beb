// Symmetric mean absolute percentage error, in [0, 1):
//   SMAPE = Σ |t − r| / (|t| + |r| + ε) / (N·3),  ε = 0.01
// Symmetric in t and r; ε (as tev uses) makes two black pixels count as equal.
#include <cmath>

#include "common/metrics/beauty_metrics.h"
#include "common/metrics/pixel_reduce.h"

namespace duo {

MetricResult smape(const MetricInput& in) {
  constexpr double kEpsilon = 0.01;
  return {masked_mean(in.reference, in.test, kRgb, in.mask,
                      [](double r, double t) { return std::abs(t - r) / (std::abs(t) + std::abs(r) + kEpsilon); }),
          {}};
}

}  // namespace duo
