// Largest absolute error over R, G, B and the masked pixels:
//   max_error = max |t − r|
// Equals OpenImageIO's ImageBufAlgo::compare maxerror on RGB inputs.
#include <cmath>

#include "common/metrics/beauty_metrics.h"
#include "common/metrics/pixel_reduce.h"

namespace duo {

MetricResult max_error(const MetricInput& in) {
  return {masked_max(in.reference, in.test, kRgb, in.mask, [](double r, double t) { return std::abs(t - r); }), {}};
}

}  // namespace duo
