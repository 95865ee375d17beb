#pragma once
// Piecewise-constant distributions on [0,1) and [0,1)² (Pharr, Jakob &
// Humphreys, PBR 4th ed., §A.5 "Sampling 1D/2D functions"): sample in
// proportion to a tabulated non-negative function by inverting its CDF, with
// the continuous offset inside the chosen bin, so the result is a density on
// the unit interval (square), not a discrete choice. Built in O(bins).
#include <vector>

#include <glm/glm.hpp>

namespace duo::raytrace {

class Distribution1D {
 public:
  Distribution1D() = default;
  // f: n >= 1 values >= 0 (negative or NaN entries count as 0).
  explicit Distribution1D(const std::vector<float>& f);

  int size() const { return int(f_.size()); }
  // ∫₀¹ of the step function: the mean of f. 0: nothing to sample.
  double integral() const { return integral_; }
  // x in [0, 1) with density f(x)/integral(); `bin` receives the bin of x.
  float sample(float u, float& pdf, int& bin) const;
  // The density at bin `bin` (0 where f is 0).
  float pdf(int bin) const { return integral_ > 0.0 ? float(f_[std::size_t(bin)] / integral_) : 0.0f; }

 private:
  std::vector<float> f_;
  std::vector<double> cdf_;  // size n + 1, cdf_[0] = 0, cdf_[n] = 1
  double integral_ = 0.0;
};

// f(x, y) over a width × height grid, row-major (y = row), as the marginal
// distribution of rows and one conditional distribution per row.
class Distribution2D {
 public:
  Distribution2D() = default;
  Distribution2D(const std::vector<float>& f, int width, int height);

  bool empty() const { return !(marginal_.integral() > 0.0); }
  // (x, y) in [0,1)² with density pdf = f(bin)/mean(f).
  glm::vec2 sample(glm::vec2 u, float& pdf) const;
  // The density at (x, y) in [0,1]² (clamped to the grid).
  float pdf(glm::vec2 xy) const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<Distribution1D> rows_;  // conditional p(x | y), per row
  Distribution1D marginal_;           // p(y), from the rows' integrals
};

}  // namespace duo::raytrace
