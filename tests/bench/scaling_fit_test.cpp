// The scaling curves' fits (bench/scaling.h): the exponents and the linear R²
// the expected shapes are judged by.
#include <cmath>

#include <gtest/gtest.h>

#include "bench/scaling.h"

namespace duo::bench {
namespace {

TEST(ScalingFit, PowerLawsGiveTheirExponent) {
  const std::vector<double> x = {1e4, 1e5, 1e6, 1e7};
  std::vector<double> square, root;
  for (double v : x) square.push_back(3e-9 * v * v), root.push_back(2.0 * std::sqrt(v));
  EXPECT_NEAR(fit(x, square).exponent, 2.0, 1e-9);
  EXPECT_NEAR(fit(x, square).last_exponent, 2.0, 1e-9);
  EXPECT_NEAR(fit(x, root).exponent, 0.5, 1e-9);
}

// A fixed cost plus a linear one: log-log bends (exponent below 1 overall,
// nearer 1 at the top), while ms = a + b·x fits exactly (R² = 1). Worked out
// for these points: 0.45 overall, 0.69 between 8 and 16; and 0.057 for the
// logarithmic cost, against the 0.35 that run_scaling judges "log" by.
TEST(ScalingFit, FixedPlusLinearCostIsLinearButBendsOnLogAxes) {
  const std::vector<double> x = {1, 2, 4, 8, 16};
  std::vector<double> ms;
  for (double n : x) ms.push_back(50.0 + 10.0 * n);
  const Fit f = fit(x, ms);
  EXPECT_NEAR(f.r2_linear, 1.0, 1e-12);
  EXPECT_LT(f.exponent, 0.8);
  EXPECT_GT(f.last_exponent, 0.6);
  // A logarithmic cost is far from a power of 1.
  std::vector<double> tri = {1e4, 1e5, 1e6, 1e7}, log_cost;
  for (double n : tri) log_cost.push_back(5.0 + std::log(n));
  EXPECT_LT(fit(tri, log_cost).exponent, 0.35);
}

}  // namespace
}  // namespace duo::bench
