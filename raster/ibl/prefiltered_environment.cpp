#include "raster/ibl/prefiltered_environment.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "common/shading/shading.h"

namespace duo::raster {
namespace {

// The texel centre directions and solid angles of a cube, face-major.
struct CubeTexels {
  std::vector<glm::vec3> direction;
  std::vector<float> solid_angle;
  std::vector<glm::vec3> radiance;
};

CubeTexels texels_of(const CubeImage& cube) {
  CubeTexels t;
  const int n = cube.size;
  for (int face = 0; face < 6; ++face)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        t.direction.push_back(cube_direction(face, (float(i) + 0.5f) / float(n), (float(j) + 0.5f) / float(n)));
        t.solid_angle.push_back(float(cube_texel_solid_angle(n, i, j)));
        t.radiance.push_back(cube.texel(face, i, j));
      }
  return t;
}

// Environment samples per texel side of the base cube.
constexpr int kSubsamples = 4;

// Half the size: each texel the solid-angle-weighted mean of its 2 × 2 children.
CubeImage downsample(const CubeImage& cube) {
  CubeImage out;
  out.size = cube.size / 2;
  for (int face = 0; face < 6; ++face) {
    std::vector<glm::vec3>& texels = out.faces[std::size_t(face)];
    texels.assign(std::size_t(out.size) * std::size_t(out.size), glm::vec3(0.0f));
    for (int j = 0; j < out.size; ++j)
      for (int i = 0; i < out.size; ++i) {
        glm::dvec3 sum(0.0);
        double weight = 0.0;
        for (int b = 0; b < 2; ++b)
          for (int a = 0; a < 2; ++a) {
            const double w = cube_texel_solid_angle(cube.size, 2 * i + a, 2 * j + b);
            sum += w * glm::dvec3(cube.texel(face, 2 * i + a, 2 * j + b));
            weight += w;
          }
        texels[std::size_t(j) * std::size_t(out.size) + std::size_t(i)] = glm::vec3(sum / weight);
      }
  }
  return out;
}

}  // namespace

CubeImage prefilter_level(const CubeImage& source, float roughness) {
  const CubeTexels from = texels_of(source);
  const float alpha = roughness * roughness;
  CubeImage out;
  out.size = source.size;
  const int n = source.size;
  for (auto& face : out.faces) face.assign(std::size_t(n) * std::size_t(n), glm::vec3(0.0f));
  tbb::parallel_for(0, 6 * n, [&](int row) {  // one texel row of one face per task
    const int face = row / n, j = row % n;
    for (int i = 0; i < n; ++i) {
      const glm::vec3 r = cube_direction(face, (float(i) + 0.5f) / float(n), (float(j) + 0.5f) / float(n));
      glm::dvec3 sum(0.0);
      double weight = 0.0;
      for (std::size_t k = 0; k < from.direction.size(); ++k) {
        const glm::vec3 l = from.direction[k];
        const float r_l = glm::dot(r, l);
        if (!(r_l > 0.0f)) continue;
        const float r_h = glm::dot(r, glm::normalize(r + l));
        const double w = double(shading::ggx_distribution(alpha, r_h)) * r_l * from.solid_angle[k];
        sum += w * glm::dvec3(from.radiance[k]);
        weight += w;
      }
      out.faces[std::size_t(face)][std::size_t(j) * std::size_t(n) + std::size_t(i)] =
          weight > 0.0 ? glm::vec3(sum / weight) : glm::vec3(0.0f);
    }
  });
  return out;
}

std::array<glm::vec3, 9> irradiance_sh9(const CubeImage& cube) {
  const CubeTexels t = texels_of(cube);
  std::array<glm::dvec3, 9> sum{};
  for (std::size_t k = 0; k < t.direction.size(); ++k) {
    const glm::vec3 d = t.direction[k];
    for (int c = 0; c < 9; ++c)
      sum[std::size_t(c)] += double(shading::sh9_basis(c, d)) * t.solid_angle[k] * glm::dvec3(t.radiance[k]);
  }
  // Â_l/π per band: the clamped cosine's convolution, over π for radiance.
  constexpr std::array<double, 9> band = {1.0, 2.0 / 3, 2.0 / 3, 2.0 / 3, 0.25, 0.25, 0.25, 0.25, 0.25};
  std::array<glm::vec3, 9> out{};
  for (std::size_t c = 0; c < 9; ++c) out[c] = glm::vec3(sum[c] * band[c]);
  return out;
}

PrefilteredEnvironment prefilter_environment(const Environment& environment, int size) {
  PrefilteredEnvironment p;
  const int levels = std::max(1, int(std::log2(double(size))) - 1);  // down to 4 × 4
  CubeImage source = environment_to_cube(environment, size, kSubsamples);
  p.sh = irradiance_sh9(source);
  p.levels.push_back(source);
  for (int m = 1; m < levels; ++m) {
    source = downsample(source);
    p.levels.push_back(prefilter_level(source, float(m) / float(levels - 1)));
  }
  return p;
}

}  // namespace duo::raster
