#pragma once
// 8-bit RGB images as PNG bytes in memory (OpenImageIO through an IOProxy, no
// temporary files), for embedding in the HTML report and for checking it.
#include <cstdint>
#include <span>
#include <string>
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

// Throws RuntimeFailure when OpenImageIO cannot encode.
std::vector<std::uint8_t> encode_png(const Rgb8Image& image);

// Any image OpenImageIO reads from PNG bytes, reduced to its first 3 channels
// (grey is replicated). Throws InputError when the bytes are not a readable PNG.
Rgb8Image decode_png(std::span<const std::uint8_t> bytes);

// "data:image/png;base64,..." for an <img src>.
std::string png_data_uri(const Rgb8Image& image);

}  // namespace duo
