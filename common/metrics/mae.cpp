// Mean absolute error over R, G, B and the masked pixels:
//   MAE = Σ |t − r| / (N·3)
// Its error map is the per-pixel mean of |t − r| over R, G, B. Equals
// OpenImageIO's ImageBufAlgo::compare meanerror on RGB inputs.
#include <cmath>

#include "common/metrics/beauty_metrics.h"
#include "common/metrics/pixel_reduce.h"

namespace duo {

MetricResult mae(const MetricInput& in) {
  MetricResult result;
  result.value = masked_mean(in.reference, in.test, kRgb, in.mask, [](double r, double t) { return std::abs(t - r); });
  const auto pairs = channel_pairs(in.reference, in.test, kRgb);
  const int w = in.reference.width(), h = in.reference.height();
  result.error_map.resize(std::size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double sum = 0.0;
      for (auto [cr, ct] : pairs) sum += std::abs(double(in.test.at(x, y, ct)) - double(in.reference.at(x, y, cr)));
      result.error_map[std::size_t(y) * w + x] = float(sum / 3.0);
    }
  return result;
}

}  // namespace duo
