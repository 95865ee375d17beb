#pragma once
// Internals of FLIP (flip.h) shared by flip.cpp, flip_color.cpp and flip_feature.cpp.
// Images here are planar float arrays, row-major, row 0 at top.
#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "common/image/image.h"
#include "common/util/large_buffer.h"

namespace duo::flip {

using Plane = ScratchFloats;  // one float a pixel, huge pages, each written in full before it is read

// One image in YCxCz, the opponent space FLIP filters in (CIELAB's L*, a*, b* with
// the cube root left out, D65 white): y = 116·Y/Yn − 16, cx = 500·(X/Xn − Y/Yn),
// cz = 200·(Y/Yn − Z/Zn).
struct Opponent {
  int width = 0, height = 0;
  Plane y, cx, cz;
};

// Every plane one LDR-FLIP evaluation uses, sized on first use and reused by
// the next (HDR-FLIP's exposures), so no evaluation allocates or faults in
// image-sized memory after the first. The eight horizontally filtered planes
// serve the colour pipeline (Y, Cx and Cz twice, per image) and then the
// feature pipeline (dG_x ∗ Y, ddG_x ∗ Y and G_x ∗ Y, per image): a fresh page
// costs more than the arithmetic that fills it on these machines.
struct Workspace {
  Opponent reference, test;
  std::array<Plane, 8> filtered;
  Plane color, feature;  // ΔEc, ΔEf
};

// One image's filtered planes, as each pipeline names them.
struct ColorPlanes {
  Plane &y, &cx, &cz1, &cz2;
};
struct FeaturePlanes {
  Plane &dx, &ddx, &g;
};

// How an image's linear R, G, B become the RGB in [0, 1] LDR-FLIP compares:
// multiplied by `scale` (HDR-FLIP's 2^exposure), tone-mapped, clamped.
// Rational: (a·c² + b·c + c0) / (d·c² + e·c + f) per channel; Reinhard:
// c / (1 + luminance); none: the clamp alone (LDR-FLIP, what a PNG shows).
struct ToneStage {
  enum class Curve { none, reinhard, rational };
  Curve curve = Curve::none;
  float scale = 1.0f;
  float a = 0, b = 0, c0 = 0, d = 0, e = 0, f = 1;
};

// The image's R, G, B through `tone`, to YCxCz, into `out`: one pass over
// the image, no copy of it.
void opponent_from_image(const Image& image, const ToneStage& tone, Opponent& out);

// The colour pipeline: ΔEc in [0, 1] per pixel into ws.color, from the
// CSF-filtered images' Hunt-adjusted HyAB distance, compressed and remapped
// (HPG 2020). Reads ws.reference and ws.test.
void color_difference(Workspace& ws, double pixels_per_degree);

// The feature pipeline: ΔEf in [0, 1] per pixel into ws.feature, from the
// difference in edge and point strength of the luminance (HPG 2020).
void feature_difference(Workspace& ws, double pixels_per_degree);

// A row of `width` floats convolved with `taps` (odd count, centred), edges
// clamped. `padded` is scratch of width + taps.size() − 1 floats. The taps are
// summed in order for every pixel, so results do not depend on threading.
inline void convolve_row(const float* row, float* out, int width, std::span<const float> taps, float* padded) {
  const int r = int(taps.size() / 2);
  for (int i = 0; i < width + 2 * r; ++i) padded[i] = row[std::clamp(i - r, 0, width - 1)];
  std::fill(out, out + width, 0.0f);
  for (std::size_t k = 0; k < taps.size(); ++k) {
    const float t = taps[k];
    const float* src = padded + k;
    for (int x = 0; x < width; ++x) out[x] += t * src[x];
  }
}

// Row y of the plane (width × height) convolved down its columns with `taps`,
// edges clamped.
inline void convolve_column(const float* plane, int width, int height, int y, std::span<const float> taps,
                            float* out) {
  const int r = int(taps.size() / 2);
  std::fill(out, out + width, 0.0f);
  for (std::size_t k = 0; k < taps.size(); ++k) {
    const float t = taps[k];
    const float* src = plane + std::size_t(std::clamp(y + int(k) - r, 0, height - 1)) * width;
    for (int x = 0; x < width; ++x) out[x] += t * src[x];
  }
}

// The vertical pass over two images' four planes each, rows in parallel: for
// each row y, `fill(y, col)` writes eight rows of `width` floats (col[0..7],
// scratch of the calling thread), then `pixel(y, x, col)` runs for every x.
template <class Fill, class Pixel>
void vertical_pass(int width, int height, Fill fill, Pixel pixel) {
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    std::vector<float> buf(8 * std::size_t(width));
    float* col[8];
    for (int i = 0; i < 8; ++i) col[i] = buf.data() + std::size_t(i) * width;
    for (int y = rows.begin(); y < rows.end(); ++y) {
      fill(y, col);
      for (int x = 0; x < width; ++x) pixel(y, x, col);
    }
  });
}

}  // namespace duo::flip
