#pragma once
// 8-bit display pixels: what a PNG holds and a report shows.
#include <cstdint>
#include <vector>

#include "common/image/image.h"

namespace duo {

// Display-ready pixels: 3 bytes (R, G, B, sRGB-encoded) per pixel, row 0 at the top.
struct Rgb8Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3

  std::uint8_t* pixel(int x, int y) { return &rgb[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgb[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3];
  }
};

// The beauty (R, G, B) through tonemap_srgb, as write_image writes a .png.
// Throws InputError when a beauty channel is absent.
Rgb8Image tonemapped_beauty(const Image& image);

}  // namespace duo
