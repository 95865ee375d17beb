#pragma once
// Ambient-occlusion and reflection errors, from the `ao` and `reflection.R/G/B`
// channels when both images have them.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/image/image.h"
#include "common/metrics/pixel_mask.h"

namespace duo {

inline const std::vector<std::pair<std::string, std::string>> kAoDefinitions = {
    {"ao.rmse", "RMSE of ao (1 = unoccluded) over the comparison mask"},
    {"ao.bias", "mean of test ao − reference ao: negative = over-occlusion"},
    {"ao.over_occlusion_rate", "fraction of pixels where the test is darker than the reference by more than 0.1"},
    {"ao.missing_occlusion_rate", "fraction of pixels where the test is brighter than the reference by more than 0.1"},
    {"ao.halo_band_pixels", "pixels of a surface with a much nearer one close by on screen: the reference depth "
                            "exceeds 1.1 × the nearest depth within 8 px (17 × 17 window), where screen-space AO "
                            "draws its halos"},
    {"ao.halo_rate", "fraction of the halo band where the test is darker than the reference by more than 0.1 (absent "
                     "without a depth channel or band)"},
    {"reflection.*", "RMSE and mean LDR-FLIP of reflection.R/G/B over reflective pixels (either image non-zero)"},
};

struct AoErrors {
  std::size_t pixels = 0, halo_band_pixels = 0;
  double rmse = 0.0, bias = 0.0, over_occlusion_rate = 0.0, missing_occlusion_rate = 0.0;
  std::optional<double> halo_rate;
};

struct ReflectionErrors {
  std::size_t pixels = 0;  // reflective pixels in the mask
  double rmse = 0.0, flip = 0.0;
};

// nullopt unless both images have the channels.
std::optional<AoErrors> analyse_ao(const Image& reference, const Image& test, const PixelMask& mask);
std::optional<ReflectionErrors> analyse_reflection(const Image& reference, const Image& test, const PixelMask& mask,
                                                   double pixels_per_degree);

}  // namespace duo
