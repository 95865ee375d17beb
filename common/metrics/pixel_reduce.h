#pragma once
// Reductions over the masked pixels and named channels of two images: the
// building block of every per-pixel metric. Pixels are visited in a fixed order,
// so results do not depend on anything but the inputs.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "common/image/image.h"
#include "common/metrics/pixel_mask.h"

namespace duo {

inline const std::vector<std::string> kRgb = {"R", "G", "B"};

// (reference index, test index) of each named channel; InputError when one is absent.
inline std::vector<std::pair<int, int>> channel_pairs(const Image& reference, const Image& test,
                                                      const std::vector<std::string>& channels) {
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(channels.size());
  for (const std::string& n : channels) pairs.emplace_back(reference.channel(n), test.channel(n));
  return pairs;
}

// Mean of f(reference value, test value) over every masked pixel and channel; 0 when nothing is masked in.
template <class F>
double masked_mean(const Image& reference, const Image& test, const std::vector<std::string>& channels,
                   const PixelMask& mask, F f) {
  const auto pairs = channel_pairs(reference, test, channels);
  double sum = 0.0;
  std::size_t count = 0;
  for (int y = 0; y < reference.height(); ++y)
    for (int x = 0; x < reference.width(); ++x) {
      if (!mask.empty() && !mask[std::size_t(y) * reference.width() + x]) continue;
      for (auto [cr, ct] : pairs) sum += f(double(reference.at(x, y, cr)), double(test.at(x, y, ct)));
      count += pairs.size();
    }
  return count ? sum / double(count) : 0.0;
}

// Largest f(reference value, test value) over every masked pixel and channel; 0 when nothing is masked in.
template <class F>
double masked_max(const Image& reference, const Image& test, const std::vector<std::string>& channels,
                  const PixelMask& mask, F f) {
  const auto pairs = channel_pairs(reference, test, channels);
  double best = 0.0;
  bool any = false;
  for (int y = 0; y < reference.height(); ++y)
    for (int x = 0; x < reference.width(); ++x) {
      if (!mask.empty() && !mask[std::size_t(y) * reference.width() + x]) continue;
      for (auto [cr, ct] : pairs) {
        const double v = f(double(reference.at(x, y, cr)), double(test.at(x, y, ct)));
        best = any ? std::max(best, v) : v;
        any = true;
      }
    }
  return best;
}

// Mean of a per-pixel map over the mask; 0 when nothing is masked in.
inline double masked_map_mean(const std::vector<float>& map, const PixelMask& mask) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < map.size(); ++i)
    if (mask.empty() || mask[i]) sum += map[i], ++count;
  return count ? sum / double(count) : 0.0;
}

}  // namespace duo
