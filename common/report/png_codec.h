#pragma once
// 8-bit RGB images as PNG bytes in memory (OpenImageIO through an IOProxy, no
// temporary files), for embedding in the HTML report and for checking it.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/image/rgb8_image.h"

namespace duo {

// Throws RuntimeFailure when OpenImageIO cannot encode.
std::vector<std::uint8_t> encode_png(const Rgb8Image& image);

// Any image OpenImageIO reads from PNG bytes, reduced to its first 3 channels
// (grey is replicated). Throws InputError when the bytes are not a readable PNG.
Rgb8Image decode_png(std::span<const std::uint8_t> bytes);

// "data:image/png;base64,..." for an <img src>.
std::string png_data_uri(const Rgb8Image& image);

}  // namespace duo
