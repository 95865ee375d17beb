#include "common/metrics/rmse.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace duo {
namespace {

double mean_squared_error(const Image& ref, const Image& test, const std::vector<std::string>& names,
                          const PixelMask& mask, bool clamp_unit) {
  std::vector<std::pair<int, int>> pairs;
  for (const std::string& n : names) pairs.emplace_back(ref.channel(n), test.channel(n));
  double sum = 0.0;
  std::size_t count = 0;
  for (int y = 0; y < ref.height(); ++y)
    for (int x = 0; x < ref.width(); ++x) {
      if (!mask.empty() && !mask[std::size_t(y) * ref.width() + x]) continue;
      for (auto [cr, ct] : pairs) {
        double a = ref.at(x, y, cr), b = test.at(x, y, ct);
        if (clamp_unit) a = std::clamp(a, 0.0, 1.0), b = std::clamp(b, 0.0, 1.0);
        sum += (b - a) * (b - a);
      }
      count += pairs.size();
    }
  return count ? sum / double(count) : 0.0;
}

}  // namespace

double rmse(const Image& reference, const Image& test, const std::vector<std::string>& names, const PixelMask& mask) {
  return std::sqrt(mean_squared_error(reference, test, names, mask, false));
}

double psnr(const Image& reference, const Image& test, const std::vector<std::string>& names, const PixelMask& mask) {
  const double e = std::sqrt(mean_squared_error(reference, test, names, mask, true));
  return e > 0.0 ? 20.0 * std::log10(1.0 / e) : std::numeric_limits<double>::infinity();
}

}  // namespace duo
