#include "common/metrics/ao_artefacts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/metrics/flip.h"
#include "common/metrics/pixel_reduce.h"
#include "common/metrics/rmse.h"

namespace duo {

namespace {

// Pixels (row-major flags) where a much nearer surface lies within `radius`
// pixels: depth > 1.1 × the smallest positive depth in the (2·radius+1)²
// window (a separable minimum). Background (depth ≤ 0) is neither.
std::vector<std::uint8_t> halo_band(const Image& image, int radius) {
  const int w = image.width(), h = image.height(), cd = image.channel("depth");
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> depth(std::size_t(w) * h), rows(depth.size(), inf), window(depth.size(), inf);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float d = image.at(x, y, cd);
      depth[std::size_t(y) * w + x] = d > 0.0f ? d : inf;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = std::max(0, x - radius); k <= std::min(w - 1, x + radius); ++k)
        rows[std::size_t(y) * w + x] = std::min(rows[std::size_t(y) * w + x], depth[std::size_t(y) * w + k]);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = std::max(0, y - radius); k <= std::min(h - 1, y + radius); ++k)
        window[std::size_t(y) * w + x] = std::min(window[std::size_t(y) * w + x], rows[std::size_t(k) * w + x]);
  std::vector<std::uint8_t> band(depth.size(), 0);
  for (std::size_t i = 0; i < depth.size(); ++i) band[i] = depth[i] < inf && depth[i] > 1.1f * window[i];
  return band;
}

}  // namespace

std::optional<AoErrors> analyse_ao(const Image& reference, const Image& test, const PixelMask& mask) {
  if (!reference.has_channel("ao") || !test.has_channel("ao")) return std::nullopt;
  constexpr float kVisibleDarkening = 0.1f;  // ao units
  constexpr int kHaloRadiusPx = 8;           // screen-space AO's reach at the scenes' resolutions
  const int cr = reference.channel("ao"), ct = test.channel("ao");
  const std::vector<std::uint8_t> band =
      reference.has_channel("depth") ? halo_band(reference, kHaloRadiusPx) : std::vector<std::uint8_t>();
  AoErrors e;
  double sum = 0.0, squared = 0.0;
  std::size_t over = 0, missing = 0, halo = 0;
  for (int y = 0; y < reference.height(); ++y)
    for (int x = 0; x < reference.width(); ++x) {
      const std::size_t i = std::size_t(y) * reference.width() + x;
      if (!mask[i]) continue;
      const double d = double(test.at(x, y, ct)) - double(reference.at(x, y, cr));
      sum += d, squared += d * d, ++e.pixels;
      over += d < -kVisibleDarkening;
      missing += d > kVisibleDarkening;
      if (!band.empty() && band[i]) ++e.halo_band_pixels, halo += d < -kVisibleDarkening;
    }
  if (e.pixels) {
    e.rmse = std::sqrt(squared / double(e.pixels));
    e.bias = sum / double(e.pixels);
    e.over_occlusion_rate = double(over) / double(e.pixels);
    e.missing_occlusion_rate = double(missing) / double(e.pixels);
  }
  if (e.halo_band_pixels) e.halo_rate = double(halo) / double(e.halo_band_pixels);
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
