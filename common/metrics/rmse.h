#pragma once
// Root-mean-square error and PSNR over a set of channels.
//   RMSE = sqrt( Σ_p Σ_c (test − ref)² / (N·C) )        on linear values
//   PSNR = 20·log10(1 / RMSE'),  RMSE' on values clamped to [0, 1] (peak 1),
// as OpenImageIO's ImageBufAlgo::compare defines it; +inf for identical images.
#include <string>
#include <vector>

#include "common/image/image.h"
#include "common/metrics/pixel_mask.h"

namespace duo {

// Channels are looked up by name in both images (InputError when absent).
double rmse(const Image& reference, const Image& test, const std::vector<std::string>& channel_names,
            const PixelMask& mask = {});
double psnr(const Image& reference, const Image& test, const std::vector<std::string>& channel_names,
            const PixelMask& mask = {});

}  // namespace duo
