#pragma once
// Root-mean-square error over any named channels (beauty, visibility, ao):
//   RMSE = sqrt( Σ_p Σ_c (t − r)² / (N·C) )
#include <string>
#include <vector>

#include "common/image/image.h"
#include "common/metrics/pixel_mask.h"

namespace duo {

// Channels are looked up by name in both images (InputError when absent).
double rmse(const Image& reference, const Image& test, const std::vector<std::string>& channel_names,
            const PixelMask& mask = {});

}  // namespace duo
