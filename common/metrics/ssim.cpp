// Structural similarity (Wang, Bovik, Sheikh & Simoncelli, IEEE TIP 2004) on
// luminance Y = 0.2126 R + 0.7152 G + 0.0722 B of values clamped to [0, 1]
// (dynamic range L = 1):
//   SSIM(p) = (2 μr μt + C1)(2 σrt + C2) / ((μr² + μt² + C1)(σr² + σt² + C2)),
//   C1 = (0.01 L)², C2 = (0.03 L)²,
// with μ, σ², σrt the local means, variances and covariance under an 11×11
// Gaussian window, σ = 1.5 (separable; borders reflected, edge pixel included).
// The value is the mean of SSIM(p) over masked pixels at least 5 pixels from the
// border, where the window fits the image (scikit-image's structural_similarity
// with gaussian_weights=True, use_sample_covariance=False crops the same way);
// over every masked pixel when none of them is that far in.
#include <algorithm>
#include <array>
#include <cmath>

#include <tbb/parallel_for.h>

#include "common/metrics/beauty_metrics.h"
#include "common/metrics/pixel_reduce.h"

namespace duo {
namespace {

constexpr int kRadius = 5;          // 11 taps
constexpr double kSigma = 1.5;      // pixels
constexpr double kC1 = 0.01 * 0.01; // (0.01 L)², L = 1
constexpr double kC2 = 0.03 * 0.03; // (0.03 L)²

std::array<double, 2 * kRadius + 1> gaussian_taps() {
  std::array<double, 2 * kRadius + 1> taps;
  double sum = 0.0;
  for (int i = -kRadius; i <= kRadius; ++i) sum += taps[i + kRadius] = std::exp(-0.5 * i * i / (kSigma * kSigma));
  for (double& t : taps) t /= sum;
  return taps;
}

// Index into [0, n) reflected about the edges, the edge pixel repeated (d c b a | a b c d | d c b a).
int reflect(int i, int n) {
  while (i < 0 || i >= n) i = i < 0 ? -i - 1 : 2 * n - i - 1;
  return i;
}

std::vector<double> luminance(const Image& image) {
  const int r = image.channel("R"), g = image.channel("G"), b = image.channel("B");
  std::vector<double> y(std::size_t(image.width()) * image.height());
  for (int j = 0; j < image.height(); ++j)
    for (int i = 0; i < image.width(); ++i) {
      auto c = [&](int ch) { return std::clamp(double(image.at(i, j, ch)), 0.0, 1.0); };
      y[std::size_t(j) * image.width() + i] = 0.2126 * c(r) + 0.7152 * c(g) + 0.0722 * c(b);
    }
  return y;
}

// The Gaussian-weighted local mean of `v` (w × h), separably; rows in parallel
// (each output is one fixed-order sum, so the result does not depend on threads).
std::vector<double> blur(const std::vector<double>& v, int w, int h) {
  static const auto taps = gaussian_taps();
  std::vector<double> rows(v.size()), out(v.size());
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      double s = 0.0;
      for (int k = -kRadius; k <= kRadius; ++k) s += taps[k + kRadius] * v[std::size_t(y) * w + reflect(x + k, w)];
      rows[std::size_t(y) * w + x] = s;
    }
  });
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      double s = 0.0;
      for (int k = -kRadius; k <= kRadius; ++k) s += taps[k + kRadius] * rows[std::size_t(reflect(y + k, h)) * w + x];
      out[std::size_t(y) * w + x] = s;
    }
  });
  return out;
}

}  // namespace

MetricResult ssim(const MetricInput& in) {
  const int w = in.reference.width(), h = in.reference.height();
  const std::vector<double> r = luminance(in.reference), t = luminance(in.test);
  std::vector<double> rr(r.size()), tt(r.size()), rt(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) rr[i] = r[i] * r[i], tt[i] = t[i] * t[i], rt[i] = r[i] * t[i];
  const std::vector<double> mr = blur(r, w, h), mt = blur(t, w, h), mrr = blur(rr, w, h), mtt = blur(tt, w, h),
                            mrt = blur(rt, w, h);
  // Interior pixels first (where the window fits); all masked pixels when none is.
  for (const bool interior_only : {true, false}) {
    double sum = 0.0;
    std::size_t count = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * w + x;
        if (!in.mask.empty() && !in.mask[i]) continue;
        if (interior_only && (x < kRadius || y < kRadius || x >= w - kRadius || y >= h - kRadius)) continue;
        const double vr = mrr[i] - mr[i] * mr[i], vt = mtt[i] - mt[i] * mt[i], cov = mrt[i] - mr[i] * mt[i];
        sum += (2 * mr[i] * mt[i] + kC1) * (2 * cov + kC2) / ((mr[i] * mr[i] + mt[i] * mt[i] + kC1) * (vr + vt + kC2));
        ++count;
      }
    if (count) return {sum / double(count), {}};
  }
  return {1.0, {}};  // nothing masked in: compare never asks (it rejects an empty mask)
}

}  // namespace duo
