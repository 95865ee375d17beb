#pragma once
// The comparison of a test image (e.g. the rasterizer's) against a reference (the
// ray tracer's): what `duorender compare` reports. Definitions:
//   beauty.rmse, beauty.psnr   rmse.h over R, G, B, every pixel.
//   objectid_agreement         fraction of all pixels whose objectid is equal
//                              (background counts: 0 = 0).
//   shadow.<light>.visibility_disagreement
//                              over pixels that see the same object in both images
//                              (pixel_mask.h), the fraction where one image is lit
//                              (visibility >= 0.5) and the other is not.
#include <string>
#include <vector>

#include "common/image/image.h"

namespace duo {

struct ShadowComparison {
  std::string light;
  double visibility_disagreement = 0.0;  // fraction in [0, 1]
  std::size_t pixels = 0;                // pixels compared (same object in both)
};

struct Comparison {
  int width = 0, height = 0;
  double beauty_rmse = 0.0;         // linear radiance
  double beauty_psnr = 0.0;         // dB; +inf when identical
  double objectid_agreement = 0.0;  // fraction in [0, 1]
  std::vector<ShadowComparison> shadows;  // lights with a visibility channel in both images
};

// Throws InputError when sizes differ or a required channel is absent.
Comparison compare_images(const Image& reference, const Image& test);

}  // namespace duo
