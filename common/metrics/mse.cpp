// Mean squared error over R, G, B and the masked pixels:
//   MSE = Σ (t − r)² / (N·3)
#include "common/metrics/beauty_metrics.h"
#include "common/metrics/pixel_reduce.h"

namespace duo {

MetricResult mse(const MetricInput& in) {
  return {masked_mean(in.reference, in.test, kRgb, in.mask, [](double r, double t) { return (t - r) * (t - r); }), {}};
}

}  // namespace duo
