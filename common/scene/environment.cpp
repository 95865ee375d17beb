#include "common/scene/environment.h"

#include <algorithm>
#include <cmath>

#include "common/shading/shading.h"

namespace duo {
namespace {

constexpr int kSkyBands = 512;     // bands about the sun's axis for the sky's mean (graded: see below)
constexpr int kSkyAzimuths = 1024; // azimuth steps per band

glm::vec3 bilinear(const Image& map, glm::vec2 uv) {
  const int w = map.width(), h = map.height();
  const float x = uv.x * float(w) - 0.5f, y = uv.y * float(h) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const float tx = x - fx, ty = y - fy;
  auto wrap = [w](int i) { return ((i % w) + w) % w; };
  auto clampy = [h](int j) { return std::clamp(j, 0, h - 1); };
  const int x0 = wrap(int(fx)), x1 = wrap(int(fx) + 1), y0 = clampy(int(fy)), y1 = clampy(int(fy) + 1);
  const glm::vec3 top = glm::mix(equirect_texel(map, x0, y0), equirect_texel(map, x1, y0), tx);
  const glm::vec3 bottom = glm::mix(equirect_texel(map, x0, y1), equirect_texel(map, x1, y1), tx);
  return glm::mix(top, bottom, ty);
}

}  // namespace

Image equirect_map(const Image& pixels) {
  const bool rgb = pixels.has_channel("R") && pixels.has_channel("G") && pixels.has_channel("B");
  const int c[3] = {rgb ? pixels.channel("R") : 0, rgb ? pixels.channel("G") : 0, rgb ? pixels.channel("B") : 0};
  Image map(pixels.width(), pixels.height(), {"R", "G", "B"});
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x)
      for (int k = 0; k < 3; ++k) map.at(x, y, k) = pixels.at(x, y, c[k]);
  return map;
}

glm::vec2 direction_to_uv(glm::vec3 direction, float rotation_deg) {
  return shading::equirect_direction_to_uv(direction, glm::radians(rotation_deg));
}

glm::vec3 uv_to_direction(glm::vec2 uv, float rotation_deg) {
  return shading::equirect_uv_to_direction(uv, glm::radians(rotation_deg));
}

glm::vec3 environment_radiance(const Environment& environment, glm::vec3 direction) {
  switch (environment.type) {
    case EnvironmentType::Equirect:
      if (!environment.equirect || environment.equirect->width() == 0) return glm::vec3(0.0f);
      return environment.scale * bilinear(*environment.equirect, direction_to_uv(direction, environment.rotation_deg));
    case EnvironmentType::Sky:
      return shading::sky_radiance(environment.sun_direction, direction);
    case EnvironmentType::Constant:
      break;
  }
  return environment.radiance;
}

glm::vec3 environment_mean_radiance(const Environment& environment) {
  switch (environment.type) {
    case EnvironmentType::Equirect: {
      if (!environment.equirect || environment.equirect->width() == 0) return glm::vec3(0.0f);
      const Image& map = *environment.equirect;
      // Row j spans θ in [jπ/H, (j+1)π/H]: solid angle 2π(cos θ0 − cos θ1), shared by W texels.
      glm::dvec3 sum(0.0);
      for (int y = 0; y < map.height(); ++y) {
        const double t0 = M_PI * y / map.height(), t1 = M_PI * (y + 1) / map.height();
        glm::dvec3 row(0.0);
        for (int x = 0; x < map.width(); ++x) row += glm::dvec3(equirect_texel(map, x, y));
        sum += row * ((std::cos(t0) - std::cos(t1)) / (2.0 * map.width()));  // 2π(…)/W / 4π
      }
      return environment.scale * glm::vec3(sum);
    }
    case EnvironmentType::Sky: {
      // Quadrature about the sun's axis, cos γ = 1 − 2t² with t uniform in
      // [0, 1] (dω = 4t dt dφ): bands crowd towards the sun, whose lobe
      // exp(2000(cos γ − 1)) is 5e-4 wide in cos γ, narrower than a band of
      // a uniform-in-cos θ grid (2/512), which missed 2.6 % of a zenith sun's sky.
      const glm::vec3 s = glm::normalize(environment.sun_direction);
      const glm::vec3 a = std::abs(s.x) > 0.5f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
      const glm::vec3 t1 = glm::normalize(glm::cross(s, a)), t2 = glm::cross(s, t1);
      glm::dvec3 sum(0.0);
      for (int i = 0; i < kSkyBands; ++i) {
        const double t = (i + 0.5) / kSkyBands;
        const float z = float(1.0 - 2.0 * t * t);
        const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        glm::dvec3 band(0.0);
        for (int j = 0; j < kSkyAzimuths; ++j) {
          const float phi = 2.0f * float(M_PI) * (float(j) + 0.5f) / kSkyAzimuths;
          band += glm::dvec3(shading::sky_radiance(s, z * s + r * std::cos(phi) * t1 + r * std::sin(phi) * t2));
        }
        sum += band * (2.0 * t);  // (1/4π)·4t·(1/N)·(2π/M) = 2t/(NM)
      }
      return glm::vec3(sum / double(kSkyBands * kSkyAzimuths));
    }
    case EnvironmentType::Constant:
      break;
  }
  return environment.radiance;
}

}  // namespace duo
