#include "raster/ao/baked_ao_directions.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace duo::raster {
namespace {

glm::vec3 from_z_phi(double z, double phi) {
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return glm::normalize(glm::vec3(float(r * std::cos(phi)), float(r * std::sin(phi)), float(z)));
}

}  // namespace

std::vector<glm::vec3> bake_directions(AoDirectionSet set, int count) {
  std::vector<glm::vec3> out;
  out.reserve(std::size_t(std::max(count, 0)));
  const double two_pi = 2.0 * std::numbers::pi;
  if (set == AoDirectionSet::Fibonacci) {
    const double golden_angle = two_pi * (2.0 - std::numbers::phi);  // 2π/Φ²
    for (int k = 0; k < count; ++k) out.push_back(from_z_phi(1.0 - (2.0 * k + 1.0) / count, golden_angle * k));
    return out;
  }
  // Equal-area strata: z is uniform on the sphere (Archimedes), so a z band
  // of height h has area 2πh; n_i cells in it of height 2n_i/N have 4π/N each.
  std::mt19937 rng(0x5eedu);  // fixed: the same directions every bake
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  const int bands = std::max(1, int(std::lround(std::sqrt(count / 2.0))));
  double z_top = 1.0;
  for (int i = 0; i < bands; ++i) {
    const int cells = count / bands + (i < count % bands ? 1 : 0);
    const double height = 2.0 * cells / count;
    for (int j = 0; j < cells; ++j)
      out.push_back(from_z_phi(z_top - height * jitter(rng), two_pi * (j + jitter(rng)) / cells));
    z_top -= height;
  }
  return out;
}

}  // namespace duo::raster
