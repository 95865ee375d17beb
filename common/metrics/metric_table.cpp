// The beauty metrics `duorender compare` reports, in report order: one line each.
#include "common/metrics/beauty_metrics.h"
#include "common/metrics/flip.h"

namespace duo {

const std::vector<MetricDefinition>& beauty_metrics() {
  static const std::vector<MetricDefinition> table = {
      {"mae", "mean |t − r| over R, G, B", mae},
      {"mse", "mean (t − r)² over R, G, B", mse},
      {"rmse", "sqrt(MSE)", rmse_metric},
      {"max_error", "max |t − r| over R, G, B", max_error},
      {"psnr", "20·log10(max(1, peak) / RMSE), dB (OpenImageIO's definition)", psnr},
      {"relmse", "mean (t − r)² / (r² + 0.01)", relmse},
      {"smape", "mean |t − r| / (|t| + |r| + 0.01)", smape},
      {"ssim", "SSIM of clamped luminance, 11×11 Gaussian σ 1.5 (Wang et al. 2004)", ssim},
      {"flip", "mean LDR-FLIP of the clamped image (Andersson et al. 2020)", ldr_flip},
      {"hdrflip", "mean HDR-FLIP over the reference's exposure range (Andersson et al. 2021)", hdr_flip},
  };
  return table;
}

}  // namespace duo
