#include "common/report/colormap.h"

#include <algorithm>
#include <cmath>

namespace duo {
namespace {

// Magma sampled at ten equally spaced points, 0 to 1 (sRGB, 0-255): the map's
// published ten-colour form. The full table is a smooth curve through them.
constexpr std::array<std::array<float, 3>, 10> kStops = {{
    {0, 0, 4},       {24, 15, 62},    {69, 16, 119},   {114, 31, 129},  {159, 47, 127},
    {205, 64, 113},  {241, 96, 93},   {253, 149, 103}, {254, 201, 141}, {252, 253, 191},
}};

// Catmull-Rom through the stops (uniform knots; ends repeat the end point), so
// the table is C1-smooth and passes exactly through every stop.
std::array<Rgb8, 256> build_table() {
  std::array<Rgb8, 256> table{};
  const int last = int(kStops.size()) - 1;
  for (int i = 0; i < 256; ++i) {
    const float u = float(i) / 255.0f * float(last);
    const int k = std::min(int(u), last - 1);
    const float t = u - float(k);
    const auto& p0 = kStops[std::max(k - 1, 0)];
    const auto& p1 = kStops[k];
    const auto& p2 = kStops[k + 1];
    const auto& p3 = kStops[std::min(k + 2, last)];
    for (int c = 0; c < 3; ++c) {
      const float v = 0.5f * (2.0f * p1[c] + (p2[c] - p0[c]) * t +
                              (2.0f * p0[c] - 5.0f * p1[c] + 4.0f * p2[c] - p3[c]) * t * t +
                              (3.0f * p1[c] - p0[c] - 3.0f * p2[c] + p3[c]) * t * t * t);
      table[std::size_t(i)][std::size_t(c)] = std::uint8_t(std::lround(std::clamp(v, 0.0f, 255.0f)));
    }
  }
  return table;
}

}  // namespace

const std::array<Rgb8, 256>& magma_table() {
  static const std::array<Rgb8, 256> table = build_table();
  return table;
}

Rgb8 magma(float t) {
  const float c = std::isfinite(t) ? std::clamp(t, 0.0f, 1.0f) : 0.0f;
  return magma_table()[std::size_t(std::lround(c * 255.0f))];
}

Rgb8Image magma_image(const std::vector<float>& values, int width, int height, float max) {
  Rgb8Image image{width, height, std::vector<std::uint8_t>(values.size() * 3)};
  for (std::size_t i = 0; i < values.size(); ++i) {
    const Rgb8 c = magma(values[i] / max);
    for (int k = 0; k < 3; ++k) image.rgb[i * 3 + k] = c[k];
  }
  return image;
}

}  // namespace duo
