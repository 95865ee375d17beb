// Root-mean-square error:  RMSE = sqrt(MSE) = sqrt( Σ (t − r)² / (N·C) ).
// On R, G, B it equals OpenImageIO's ImageBufAlgo::compare rms_error.
#include "common/metrics/rmse.h"

#include <cmath>

#include "common/metrics/beauty_metrics.h"
#include "common/metrics/pixel_reduce.h"

namespace duo {

double rmse(const Image& reference, const Image& test, const std::vector<std::string>& names, const PixelMask& mask) {
  return std::sqrt(masked_mean(reference, test, names, mask, [](double r, double t) { return (t - r) * (t - r); }));
}

MetricResult rmse_metric(const MetricInput& in) { return {rmse(in.reference, in.test, kRgb, in.mask), {}}; }

}  // namespace duo
