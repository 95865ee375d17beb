#pragma once
// Reading and writing images with OpenImageIO.
#include <filesystem>

#include "common/image/image.h"

namespace duo {

// Reads every channel of an image file (EXR keeps layer.channel names). Images
// stored sRGB-encoded (PNG, JPEG: OpenImageIO's oiio:ColorSpace "sRGB") have R, G,
// B decoded to linear light, so every Image holds linear values. Throws
// InputError naming the file when it is missing or unreadable.
Image read_image(const std::filesystem::path& path);

// Writes by extension: .exr keeps every channel as 32-bit float, each named as
// a layer other tools show (depth.Z, objectid.V, visibility.<light>.V; read_image
// maps them back); .png writes the
// beauty (R, G, B) tone-mapped by tonemap_srgb. The file is written under a
// temporary name in the same directory and renamed, so a failed or interrupted
// write leaves nothing half-written. NaN and ±inf are written as 0, their
// count stored as metadata "nonfinite_values" and reported on stderr.
// Throws RuntimeFailure on failure.
void write_image(const Image& image, const std::filesystem::path& path);

// The EXR compression: ZIP (deflate over 16-scanline blocks), lossless, as
// the metrics read the floats back exactly. A 1024² 12-channel raster frame
// (oiiotool -o, 2 threads): ZIP 11.9 MB in 0.23 s; none 50.4 MB in 0.05 s;
// RLE 37.2 MB in 0.09 s; PIZ 10.9 MB in 0.35 s. ZIP buys a quarter of the
// size, which the suite multiplies by every job it keeps, for 0.2 s a file.
inline constexpr const char* kExrCompression = "zip";

// The values of `image` that are NaN or ±inf.
std::size_t count_nonfinite(const Image& image);

// PNG operator: clamp linear radiance to [0, 1], then the sRGB transfer function
// (IEC 61966-2-1), quantised to 8 bits with rounding. No exposure, no curve: a
// radiance of 1 is white.
float tonemap_srgb(float linear);

// The inverse of the sRGB transfer function, for values in [0, 1].
float srgb_to_linear(float encoded);

}  // namespace duo
