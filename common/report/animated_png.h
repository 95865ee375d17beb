#pragma once
// Animated PNG (APNG; the PNG specification, third edition, W3C 2025, §11.3.6:
// acTL, fcTL, fdAT), the report's preview of a frame sequence. Every browser
// plays it in an <img>, and a viewer without APNG shows frame 0, so a page
// needs no video encoder and stays self-contained.
#include <cstdint>
#include <vector>

#include "common/image/rgb8_image.h"

namespace duo {

// The rate a preview plays at when its frames say none (frames/s).
inline constexpr double kPreviewFallbackFps = 8.0;

// The frames, all of one size, each shown for 1 / fps seconds, looping
// forever. Each frame is PNG-encoded whole (encode_png); frame 0 is the
// file's default image. Throws InputError for no frames, frames of different
// sizes or fps outside (0, 1000].
std::vector<std::uint8_t> encode_animated_png(const std::vector<Rgb8Image>& frames, double fps);

}  // namespace duo
