#include "common/image/rgb8_image.h"

#include <cmath>

#include "common/image/image_io.h"

namespace duo {

Rgb8Image tonemapped_beauty(const Image& image) {
  const int channel[3] = {image.channel("R"), image.channel("G"), image.channel("B")};
  Rgb8Image out{image.width(), image.height(), {}};
  out.rgb.resize(std::size_t(out.width) * std::size_t(out.height) * 3);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 3; ++c)
        out.pixel(x, y)[c] = std::uint8_t(std::lround(255.0f * tonemap_srgb(image.at(x, y, channel[c]))));
  return out;
}

}  // namespace duo
