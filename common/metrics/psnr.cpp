// Peak signal-to-noise ratio in dB, as OpenImageIO 2.4's ImageBufAlgo::compare
// computes it (measured against the library in tests/common/metrics_test.cpp):
//   PSNR = 20·log10(peak / RMSE),  peak = max(1, largest R, G or B value of either image)
// so for images in [0, 1] the peak is 1; RMSE is unclamped. +inf when identical.
#include <cmath>
#include <limits>

#include "common/metrics/beauty_metrics.h"
#include "common/metrics/pixel_reduce.h"
#include "common/metrics/rmse.h"

namespace duo {

MetricResult psnr(const MetricInput& in) {
  const double e = rmse(in.reference, in.test, kRgb, in.mask);
  if (!(e > 0.0)) return {std::numeric_limits<double>::infinity(), {}};
  const double peak = std::max(1.0, masked_max(in.reference, in.test, kRgb, in.mask,
                                               [](double r, double t) { return std::max(r, t); }));
  return {20.0 * std::log10(peak / e), {}};
}

}  // namespace duo
