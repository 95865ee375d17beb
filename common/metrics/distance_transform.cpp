#include "common/metrics/distance_transform.h"

#include <cmath>
#include <limits>

namespace duo {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Squared distance transform of the sampled function f (n samples, +inf = not in
// the set): d(q) = min_p ((q − p)² + f(p)), via the lower envelope of the
// parabolas rooted at each finite sample.
void transform_1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v, std::vector<double>& z) {
  const int n = int(f.size());
  int k = -1;  // index of the rightmost parabola in the envelope
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    double s = -kInf;
    while (k >= 0) {
      // Where the parabola from q crosses the one from v[k].
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -kInf : s;
    z[k + 1] = kInf;
  }
  for (int q = 0, j = 0; q < n; ++q) {
    if (k < 0) {
      d[q] = kInf;
      continue;
    }
    while (z[j + 1] < q) ++j;
    d[q] = (q - v[j]) * double(q - v[j]) + f[v[j]];
  }
}

}  // namespace

std::vector<float> distance_transform(const std::vector<std::uint8_t>& in_set, int w, int h) {
  std::vector<double> grid(in_set.size());
  for (std::size_t i = 0; i < in_set.size(); ++i) grid[i] = in_set[i] ? 0.0 : kInf;
  const int n = std::max(w, h);
  std::vector<double> f, d;
  std::vector<int> v(n);
  std::vector<double> z(n + 1);
  f.resize(h), d.resize(h);
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y < h; ++y) f[y] = grid[std::size_t(y) * w + x];
    transform_1d(f, d, v, z);
    for (int y = 0; y < h; ++y) grid[std::size_t(y) * w + x] = d[y];
  }
  f.resize(w), d.resize(w);
  std::vector<float> out(in_set.size());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) f[x] = grid[std::size_t(y) * w + x];
    transform_1d(f, d, v, z);
    for (int x = 0; x < w; ++x) out[std::size_t(y) * w + x] = float(std::sqrt(d[x]));
  }
  return out;
}

}  // namespace duo
