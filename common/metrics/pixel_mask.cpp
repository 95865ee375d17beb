#include "common/metrics/pixel_mask.h"

#include <algorithm>

#include "common/image/channels.h"

namespace duo {

PixelMask same_object_mask(const Image& reference, const Image& test) {
  const int cr = reference.channel(channels::objectid), ct = test.channel(channels::objectid);
  PixelMask mask(std::size_t(reference.width()) * reference.height(), 0);
  for (int y = 0; y < reference.height(); ++y)
    for (int x = 0; x < reference.width(); ++x) {
      const float a = reference.at(x, y, cr), b = test.at(x, y, ct);
      mask[std::size_t(y) * reference.width() + x] = a == b && a != 0.0f;
    }
  return mask;
}

std::size_t mask_count(const PixelMask& mask) { return std::size_t(std::count(mask.begin(), mask.end(), 1)); }

}  // namespace duo
