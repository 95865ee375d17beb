#include "raytrace/sampling/distribution.h"

#include <algorithm>
#include <cmath>

namespace duo::raytrace {

Distribution1D::Distribution1D(const std::vector<float>& f) : f_(f), cdf_(f.size() + 1, 0.0) {
  for (float& v : f_)
    if (!(v > 0.0f) || !std::isfinite(v)) v = 0.0f;
  const double n = double(f_.size());
  for (std::size_t i = 0; i < f_.size(); ++i) cdf_[i + 1] = cdf_[i] + double(f_[i]) / n;
  integral_ = cdf_.back();
  if (integral_ > 0.0)
    for (double& c : cdf_) c /= integral_;
  cdf_.back() = 1.0;
}

float Distribution1D::sample(float u, float& pdf, int& bin) const {
  // The bin k with cdf[k] <= u < cdf[k+1]: never one of zero width.
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), double(u));
  const int k = std::clamp(int(it - cdf_.begin()) - 1, 0, size() - 1);
  const double width = cdf_[std::size_t(k) + 1] - cdf_[std::size_t(k)];
  const double offset = width > 0.0 ? (double(u) - cdf_[std::size_t(k)]) / width : 0.5;
  bin = k;
  pdf = this->pdf(k);
  return std::min(float((double(k) + std::clamp(offset, 0.0, 1.0)) / double(size())), 0x1.fffffep-1f);
}

Distribution2D::Distribution2D(const std::vector<float>& f, int width, int height) : width_(width), height_(height) {
  std::vector<float> row_integrals(std::size_t(height), 0.0f);
  rows_.reserve(std::size_t(height));
  for (int y = 0; y < height; ++y) {
    rows_.emplace_back(std::vector<float>(f.begin() + std::ptrdiff_t(y) * width, f.begin() + std::ptrdiff_t(y + 1) * width));
    row_integrals[std::size_t(y)] = float(rows_.back().integral());
  }
  marginal_ = Distribution1D(row_integrals);
}

glm::vec2 Distribution2D::sample(glm::vec2 u, float& pdf) const {
  float pdf_y, pdf_x;
  int row, column;
  const float y = marginal_.sample(u.y, pdf_y, row);
  const float x = rows_[std::size_t(row)].sample(u.x, pdf_x, column);
  pdf = pdf_x * pdf_y;
  return {x, y};
}

float Distribution2D::pdf(glm::vec2 xy) const {
  if (empty()) return 0.0f;
  const int x = std::clamp(int(xy.x * float(width_)), 0, width_ - 1);
  const int y = std::clamp(int(xy.y * float(height_)), 0, height_ - 1);
  return rows_[std::size_t(y)].pdf(x) * marginal_.pdf(y);
}

}  // namespace duo::raytrace
