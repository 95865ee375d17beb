// Relative mean squared error, in tev's form (tools differ: pbrt-v4 divides by
// (r + 0.01)², Falcor by a² + 1e-3):
//   relMSE = Σ (t − r)² / (r² + ε) / (N·3),  ε = 0.01
// ε keeps black reference pixels from dominating; unlike pbrt-v4's
// (t − r)²/(r + 0.01)² it needs no sign assumption on r.
#include "common/metrics/beauty_metrics.h"
#include "common/metrics/pixel_reduce.h"

namespace duo {

MetricResult relmse(const MetricInput& in) {
  constexpr double kEpsilon = 0.01;
  return {masked_mean(in.reference, in.test, kRgb, in.mask,
                      [](double r, double t) { return (t - r) * (t - r) / (r * r + kEpsilon); }),
          {}};
}

}  // namespace duo
