#include "raytrace/environment_light.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "common/scene/environment.h"
#include "common/shading/shading.h"
#include "raytrace/sampling/sampling.h"

namespace duo::raytrace {
namespace {

// The equirect map's weights (header): luminance blurred by [1 6 1]/8 in u
// (wrapping), then in v (clamped), then × sin θ of the row.
std::vector<float> equirect_weights(const Image& map) {
  const int w = map.width(), h = map.height();
  std::vector<float> lum(std::size_t(w) * std::size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) lum[std::size_t(y) * w + x] = std::max(0.0f, luminance(equirect_texel(map, x, y)));
  std::vector<float> blurred(lum.size()), weights(lum.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* row = &lum[std::size_t(y) * w];
      blurred[std::size_t(y) * w + x] = (row[(x + w - 1) % w] + 6.0f * row[x] + row[(x + 1) % w]) * 0.125f;
    }
  for (int y = 0; y < h; ++y) {
    const float sin_theta = std::sin(kPi * (float(y) + 0.5f) / float(h));
    const int up = std::max(y - 1, 0), down = std::min(y + 1, h - 1);
    for (int x = 0; x < w; ++x) {
      const float v = (blurred[std::size_t(up) * w + x] + 6.0f * blurred[std::size_t(y) * w + x] +
                       blurred[std::size_t(down) * w + x]) * 0.125f;
      weights[std::size_t(y) * w + x] = v * sin_theta;
    }
  }
  return weights;
}

// The sky's weights (header): per cell the mean of luminance × sin θ over n × n
// points at the centres of its sub-cells, then the floor. The sky is
// shading::sky_radiance itself (environment_radiance's sky: no rotation, no
// scale), called directly so it inlines.
std::vector<float> sky_weights(const Environment& environment) {
  constexpr int w = kSkyWidth, h = kSkyHeight, n = kSkySupersample;
  // An equirect grid is separable: u sets the azimuth, v the angle from +y, so
  // the point (u, v) is (sin θ(v)·a(u), cos θ(v), sin θ(v)·b(u)). Both factors
  // come from environment.h's uv_to_direction, which alone holds the convention.
  std::vector<glm::vec2> azimuth(std::size_t(w) * n);  // (a, b): unit, horizontal
  for (std::size_t k = 0; k < azimuth.size(); ++k) {
    const glm::vec3 d = uv_to_direction({(float(k) + 0.5f) / float(azimuth.size()), 0.5f});
    azimuth[k] = glm::normalize(glm::vec2(d.x, d.z));
  }
  std::vector<glm::vec2> polar(std::size_t(h) * n);  // (sin θ, cos θ)
  for (std::size_t k = 0; k < polar.size(); ++k) {
    const glm::vec3 d = uv_to_direction({0.5f, (float(k) + 0.5f) / float(polar.size())});
    polar[k] = {std::hypot(d.x, d.z), d.y};
  }
  std::vector<float> weights(std::size_t(w) * h), sum(w);
  double lum_total = 0.0, sin_total = 0.0;  // Σ luminance·sin θ and Σ sin θ over every point
  for (int j = 0; j < h; ++j) {
    std::fill(sum.begin(), sum.end(), 0.0f);
    for (int a = 0; a < n; ++a) {
      const glm::vec2 p = polar[std::size_t(j) * n + std::size_t(a)];
      for (int i = 0; i < w; ++i) {
        float cell = 0.0f;
        for (int b = 0; b < n; ++b) {
          const glm::vec2 az = azimuth[std::size_t(i) * n + std::size_t(b)];
          const glm::vec3 d(p.x * az.x, p.y, p.x * az.y);
          cell += std::max(0.0f, luminance(shading::sky_radiance(environment.sun_direction, d)));
        }
        sum[std::size_t(i)] += cell * p.x;
      }
      sin_total += double(p.x) * w * n;
    }
    for (int i = 0; i < w; ++i) {
      weights[std::size_t(j) * w + std::size_t(i)] = sum[std::size_t(i)] / float(n * n);
      lum_total += double(sum[std::size_t(i)]);
    }
  }
  const float mean_luminance = float(lum_total / sin_total);  // over the sphere, by solid angle
  for (int j = 0; j < h; ++j) {
    const float floor = kSkyFloor * mean_luminance * std::sin(kPi * (float(j) + 0.5f) / float(h));
    for (int i = 0; i < w; ++i) {
      float& weight = weights[std::size_t(j) * w + std::size_t(i)];
      weight = std::max(weight, floor);
    }
  }
  return weights;
}

}  // namespace

EnvironmentLight::EnvironmentLight(const Environment& environment, bool enabled) : environment_(environment) {
  if (!enabled) return;
  if (environment.type == EnvironmentType::Sky) {
    width_ = kSkyWidth, height_ = kSkyHeight;
    distribution_ = Distribution2D(sky_weights(environment), width_, height_);
    return;
  }
  if (environment.type != EnvironmentType::Equirect || !environment.equirect || !(environment.scale > 0.0f)) return;
  const Image& map = *environment.equirect;
  if (map.width() <= 0 || map.height() <= 0) return;
  width_ = map.width(), height_ = map.height();
  rotation_deg_ = environment.rotation_deg;
  distribution_ = Distribution2D(equirect_weights(map), width_, height_);
}

EnvironmentSample EnvironmentLight::sample(glm::vec2 u) const {
  EnvironmentSample s;
  if (!active()) return s;
  float p_uv = 0.0f;
  const glm::vec2 uv = distribution_.sample(u, p_uv);
  const float sin_theta = std::sin(kPi * uv.y);
  if (!(p_uv > 0.0f) || !(sin_theta > 0.0f)) return s;
  s.wi = glm::normalize(uv_to_direction(uv, rotation_deg_));
  s.pdf = p_uv / (2.0f * kPi * kPi * sin_theta);
  s.radiance = environment_radiance(environment_, s.wi);
  return s;
}

float EnvironmentLight::pdf(glm::vec3 wi) const {
  if (!active()) return 0.0f;
  const float horizontal = std::hypot(wi.x, wi.z);  // sin θ · |wi|: exact near the poles
  if (!(horizontal > 0.0f)) return 0.0f;            // a pole: the density is unbounded there (never drawn)
  // v = θ/π as direction_to_uv, from atan2 rather than acos(y), which near the
  // poles (where the zenith sun lies) has lost the precision to find the row
  // sample() drew; the rotation about +y leaves θ alone.
  glm::vec2 uv = direction_to_uv(wi, rotation_deg_);
  uv.y = std::atan2(horizontal, wi.y) / kPi;
  return distribution_.pdf(uv) / (2.0f * kPi * kPi * (horizontal / glm::length(wi)));
}

std::string EnvironmentLight::to_string() const {
  if (!active()) return "off";
  const std::string grid = std::to_string(width_) + "x" + std::to_string(height_);
  if (environment_.type == EnvironmentType::Sky) {
    std::ostringstream floor;
    floor << kSkyFloor;
    return "sky " + grid + " cells (mean luminance x sin theta over " + std::to_string(kSkySupersample) + "x" +
           std::to_string(kSkySupersample) + " points, floor " + floor.str() + " x mean)";
  }
  return "equirect " + grid + " (luminance x sin theta, [1 6 1]/8 blurred)";
}

}  // namespace duo::raytrace
