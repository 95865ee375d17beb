#include "raster/ibl/prefiltered_environment.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "common/shading/shading.h"

namespace duo::raster {
namespace {

// Environment samples per texel side of the base cube.
constexpr int kSubsamples = 4;
// GGX samples per prefiltered texel (filtered importance sampling reads the
// source at the level whose texels match each sample's solid angle).
constexpr int kPrefilterSamples = 128;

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

// The bilinear lookup of one level along unit d, within the face d selects
// (clamped at its edges: the coarse levels are smooth where faces meet).
glm::vec3 bilinear(const CubeImage& c, glm::vec3 d) {
  float s = 0.0f, t = 0.0f;
  const int face = cube_face(d, s, t);
  const float x = std::clamp(s * float(c.size) - 0.5f, 0.0f, float(c.size - 1));
  const float y = std::clamp(t * float(c.size) - 0.5f, 0.0f, float(c.size - 1));
  const int x0 = std::min(int(x), c.size - 1), y0 = std::min(int(y), c.size - 1);
  const int x1 = std::min(x0 + 1, c.size - 1), y1 = std::min(y0 + 1, c.size - 1);
  const float fx = x - float(x0), fy = y - float(y0);
  const glm::vec3 bottom = glm::mix(c.texel(face, x0, y0), c.texel(face, x1, y0), fx);
  const glm::vec3 top = glm::mix(c.texel(face, x0, y1), c.texel(face, x1, y1), fx);
  return glm::mix(bottom, top, fy);
}

// The chain's radiance along d at a fractional level (trilinear).
glm::vec3 trilinear(const std::vector<CubeImage>& chain, glm::vec3 d, float lod) {
  const float clamped = std::clamp(lod, 0.0f, float(chain.size() - 1));
  const int k = std::min(int(clamped), int(chain.size()) - 1);
  const int next = std::min(k + 1, int(chain.size()) - 1);
  return glm::mix(bilinear(chain[std::size_t(k)], d), bilinear(chain[std::size_t(next)], d), clamped - float(k));
}

// The i-th of n points of the Hammersley set (van der Corput in base 2).
glm::vec2 hammersley(std::uint32_t i, std::uint32_t n) {
  std::uint32_t bits = i;
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return {(float(i) + 0.5f) / float(n), float(bits) * 0x1p-32f};
}

// One level of `size` texels per face by the sum of prefiltered_environment.h,
// from the environment's mip chain (chain[0] the base cube, each next half its size).
CubeImage prefilter_level(const std::vector<CubeImage>& chain, int size, float roughness) {
  const float alpha = roughness * roughness;
  const double texel_solid_angle = 4.0 * 3.14159265358979 / (6.0 * double(chain.front().size) * chain.front().size);
  CubeImage out;
  out.size = size;
  for (auto& face : out.faces) face.assign(std::size_t(size) * std::size_t(size), glm::vec3(0.0f));
  tbb::parallel_for(0, 6 * size, [&](int row) {  // one texel row of one face per task
    const int face = row / size, j = row % size;
    for (int i = 0; i < size; ++i) {
      const glm::vec3 r = cube_direction(face, (float(i) + 0.5f) / float(size), (float(j) + 0.5f) / float(size));
      // An orthonormal frame about r (Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 2017).
      const float sign = std::copysign(1.0f, r.z), a = -1.0f / (sign + r.z), b = r.x * r.y * a;
      const glm::vec3 tx(1.0f + sign * r.x * r.x * a, sign * b, -sign * r.x), ty(b, sign + r.y * r.y * a, -r.y);
      glm::dvec3 sum(0.0);
      double weight = 0.0;
      for (int k = 0; k < kPrefilterSamples; ++k) {
        const glm::vec2 u = hammersley(std::uint32_t(k), std::uint32_t(kPrefilterSamples));
        const float cos_h = std::sqrt((1.0f - u.x) / (1.0f + (alpha * alpha - 1.0f) * u.x));  // h ∝ D(h)·(n·h)
        const float sin_h = std::sqrt(std::max(0.0f, 1.0f - cos_h * cos_h)), phi = 2.0f * shading::DUO_PI * u.y;
        const glm::vec3 h = sin_h * std::cos(phi) * tx + sin_h * std::sin(phi) * ty + cos_h * r;
        const glm::vec3 l = 2.0f * glm::dot(r, h) * h - r;
        const float r_l = glm::dot(r, l);
        if (!(r_l > 0.0f)) continue;
        // l's density with n = v = r is D/4: the level whose texels match a sample's share of the lobe.
        const double pdf = std::max(double(shading::ggx_distribution(alpha, cos_h)) / 4.0, 1e-12);
        const float lod = float(0.5 * std::log2(1.0 / (double(kPrefilterSamples) * pdf * texel_solid_angle)) + 1.0);
        sum += double(r_l) * glm::dvec3(trilinear(chain, glm::normalize(l), lod));
        weight += r_l;
      }
      out.faces[std::size_t(face)][std::size_t(j) * std::size_t(size) + std::size_t(i)] =
          weight > 0.0 ? glm::vec3(sum / weight) : glm::vec3(0.0f);
    }
  });
  return out;
}

}  // namespace

std::array<glm::vec3, 9> irradiance_sh9(const CubeImage& cube) {
  std::array<glm::dvec3, 9> sum{};
  const int n = cube.size;
  for (int face = 0; face < 6; ++face)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const glm::vec3 d = cube_direction(face, (float(i) + 0.5f) / float(n), (float(j) + 0.5f) / float(n));
        const auto solid_angle = float(cube_texel_solid_angle(n, i, j));
        const glm::dvec3 radiance(cube.texel(face, i, j));
        for (int c = 0; c < 9; ++c) sum[std::size_t(c)] += double(shading::sh9_basis(c, d)) * solid_angle * radiance;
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
  std::vector<CubeImage> chain = {environment_to_cube(environment, size, kSubsamples)};
  while (chain.back().size > 1) chain.push_back(downsample(chain.back()));
  p.sh = irradiance_sh9(chain.front());
  p.levels.push_back(chain.front());
  for (int m = 1; m < levels; ++m) p.levels.push_back(prefilter_level(chain, size >> m, float(m) / float(levels - 1)));
  return p;
}

}  // namespace duo::raster
