#include "common/metrics/ao_artefacts.h"

#include <cmath>

#include "common/metrics/flip.h"
#include "common/metrics/pixel_reduce.h"
#include "common/metrics/rmse.h"

namespace duo {

std::optional<AoErrors> analyse_ao(const Image& reference, const Image& test, const PixelMask& mask) {
  if (!reference.has_channel("ao") || !test.has_channel("ao")) return std::nullopt;
  constexpr float kHaloThreshold = 0.1f;  // ao units: a visible darkening
  const int cr = reference.channel("ao"), ct = test.channel("ao");
  AoErrors e;
  double sum = 0.0, squared = 0.0;
  std::size_t halo = 0, missing = 0;
  for (int y = 0; y < reference.height(); ++y)
    for (int x = 0; x < reference.width(); ++x) {
      if (!mask[std::size_t(y) * reference.width() + x]) continue;
      const double d = double(test.at(x, y, ct)) - double(reference.at(x, y, cr));
      sum += d, squared += d * d, ++e.pixels;
      halo += d < -kHaloThreshold;
      missing += d > kHaloThreshold;
    }
  if (e.pixels) {
    e.rmse = std::sqrt(squared / double(e.pixels));
    e.bias = sum / double(e.pixels);
    e.halo_rate = double(halo) / double(e.pixels);
    e.missing_occlusion_rate = double(missing) / double(e.pixels);
  }
  return e;
}

std::optional<ReflectionErrors> analyse_reflection(const Image& reference, const Image& test, const PixelMask& mask,
                                                   double pixels_per_degree) {
  const std::vector<std::string> names = {"reflection.R", "reflection.G", "reflection.B"};
  for (const std::string& n : names)
    if (!reference.has_channel(n) || !test.has_channel(n)) return std::nullopt;
  // The reflection channels as the beauty of two images, for the beauty metrics.
  Image r(reference.width(), reference.height(), kRgb), t = r;
  PixelMask reflective(mask.size(), 0);
  const auto pairs = channel_pairs(reference, test, names);
  for (int y = 0; y < reference.height(); ++y)
    for (int x = 0; x < reference.width(); ++x) {
      bool nonzero = false;
      for (int c = 0; c < 3; ++c) {
        r.at(x, y, c) = reference.at(x, y, pairs[c].first);
        t.at(x, y, c) = test.at(x, y, pairs[c].second);
        nonzero = nonzero || r.at(x, y, c) != 0.0f || t.at(x, y, c) != 0.0f;
      }
      const std::size_t i = std::size_t(y) * reference.width() + x;
      reflective[i] = mask[i] && nonzero;
    }
  ReflectionErrors e;
  e.pixels = mask_count(reflective);
  if (!e.pixels) return e;
  e.rmse = rmse(r, t, kRgb, reflective);
  e.flip = ldr_flip({r, t, reflective, pixels_per_degree}).value;
  return e;
}

}  // namespace duo
