// FLIP's feature pipeline (Andersson et al., HPG 2020): edges (first
// derivative of a Gaussian) and points (second derivative) of the normalised
// achromatic channel; ΔEf is how much their strengths differ between the images.
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "common/metrics/flip_pipeline.h"

namespace duo::flip {
namespace {

constexpr double kFeatureWidth = 0.082;  // wf: degrees; the Gaussian's σ is wf/2
// The feature difference's exponent qf is 1/2: a square root below.

// A Gaussian and its first and second derivatives, sampled per pixel over ±3σ.
// The Gaussian sums to 1; each derivative's positive and negative taps sum to +1
// and −1, so a constant image has no feature and no response exceeds 1.
struct FeatureFilters {
  std::vector<float> g, dg, ddg;
};

FeatureFilters feature_filters(double ppd) {
  const double sigma = 0.5 * kFeatureWidth * ppd;  // pixels
  const int radius = int(std::ceil(3.0 * sigma));
  std::vector<double> g, dg, ddg;
  double gsum = 0, dpos = 0, dneg = 0, ddpos = 0, ddneg = 0;
  for (int i = -radius; i <= radius; ++i) {
    const double gi = std::exp(-double(i) * i / (2.0 * sigma * sigma));
    g.push_back(gi), gsum += gi;
    dg.push_back(-i * gi);
    ddg.push_back((double(i) * i / (sigma * sigma) - 1.0) * gi);
    (dg.back() > 0 ? dpos : dneg) += std::fabs(dg.back());
    (ddg.back() > 0 ? ddpos : ddneg) += std::fabs(ddg.back());
  }
  FeatureFilters f;
  for (std::size_t i = 0; i < g.size(); ++i) {
    f.g.push_back(float(g[i] / gsum));
    f.dg.push_back(float(dg[i] / (dg[i] > 0 ? dpos : dneg)));
    f.ddg.push_back(float(ddg[i] / (ddg[i] > 0 ? ddpos : ddneg)));
  }
  return f;
}

}  // namespace

void feature_difference(Workspace& ws, double ppd) {
  const Opponent &ref = ws.reference, &test = ws.test;
  const int w = ref.width, h = ref.height;
  const std::size_t n = std::size_t(w) * h;
  const FeatureFilters f = feature_filters(ppd);

  // 1. Achromatic channel normalised to [0, 1]: (Y + 16) / 116, then the
  //    horizontal pass of the separable filters.
  for (Plane& plane : ws.filtered) plane.resize(n);
  FeaturePlanes ir{ws.filtered[0], ws.filtered[1], ws.filtered[2]};
  FeaturePlanes it{ws.filtered[3], ws.filtered[4], ws.filtered[5]};
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    std::vector<float> pad(w + f.g.size() - 1), lum(w);
    for (int y = rows.begin(); y < rows.end(); ++y) {
      const std::size_t o = std::size_t(y) * w;
      for (auto [src, dst] : {std::pair{&ref, &ir}, std::pair{&test, &it}}) {
        for (int x = 0; x < w; ++x) lum[x] = src->y[o + x] / 116.0f + 16.0f / 116.0f;
        convolve_row(lum.data(), dst->dx.data() + o, w, f.dg, pad.data());
        convolve_row(lum.data(), dst->ddx.data() + o, w, f.ddg, pad.data());
        convolve_row(lum.data(), dst->g.data() + o, w, f.g, pad.data());
      }
    }
  });

  // 2. Vertical pass: the gradient (dx, dy) and the second derivatives (ddx, ddy).
  Plane& out = ws.feature;
  out.resize(n);
  vertical_pass(
      w, h,
      [&](int y, float* const* col) {
        int i = 0;
        for (const FeaturePlanes* src : {&ir, &it}) {
          convolve_column(src->dx.data(), w, h, y, f.g, col[i++]);   // dx
          convolve_column(src->g.data(), w, h, y, f.dg, col[i++]);   // dy
          convolve_column(src->ddx.data(), w, h, y, f.g, col[i++]);  // ddx
          convolve_column(src->g.data(), w, h, y, f.ddg, col[i++]);  // ddy
        }
      },
      [&](int y, int x, const float* const* col) {
        // 3. Edge and point strengths are the magnitudes of those vectors.
        auto magnitude = [&](int c) { return std::sqrt(col[c][x] * col[c][x] + col[c + 1][x] * col[c + 1][x]); };
        const float edge = std::fabs(magnitude(0) - magnitude(4));
        const float point = std::fabs(magnitude(2) - magnitude(6));
        // 4. ΔEf = (max(edge, point) / √2)^qf, qf = 1/2.
        out[std::size_t(y) * w + x] = std::sqrt(std::max(edge, point) / std::sqrt(2.0f));
      });
}

}  // namespace duo::flip
