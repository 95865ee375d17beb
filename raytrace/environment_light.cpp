#include "raytrace/environment_light.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/scene/environment.h"
#include "raytrace/sampling/sampling.h"

namespace duo::raytrace {

EnvironmentLight::EnvironmentLight(const Environment& environment) : environment_(environment) {
  if (environment.type != EnvironmentType::Equirect || !environment.equirect || !(environment.scale > 0.0f)) return;
  const Image& map = *environment.equirect;
  const int w = map.width(), h = map.height();
  if (w <= 0 || h <= 0) return;
  std::vector<float> lum(std::size_t(w) * std::size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) lum[std::size_t(y) * w + x] = std::max(0.0f, luminance(equirect_texel(map, x, y)));
  // [1 6 1]/8 in u (wrapping), then in v (clamped), then × sin θ of the row.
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
  distribution_ = Distribution2D(weights, w, h);
}

EnvironmentSample EnvironmentLight::sample(glm::vec2 u) const {
  EnvironmentSample s;
  float p_uv = 0.0f;
  const glm::vec2 uv = distribution_.sample(u, p_uv);
  const float sin_theta = std::sin(kPi * uv.y);
  if (!(p_uv > 0.0f) || !(sin_theta > 0.0f)) return s;
  s.wi = glm::normalize(uv_to_direction(uv, environment_.rotation_deg));
  s.pdf = p_uv / (2.0f * kPi * kPi * sin_theta);
  s.radiance = environment_radiance(environment_, s.wi);
  return s;
}

float EnvironmentLight::pdf(glm::vec3 wi) const {
  if (!active()) return 0.0f;
  const glm::vec2 uv = direction_to_uv(wi, environment_.rotation_deg);
  const float sin_theta = std::sin(kPi * uv.y);
  if (!(sin_theta > 0.0f)) return 0.0f;
  return distribution_.pdf(uv) / (2.0f * kPi * kPi * sin_theta);
}

}  // namespace duo::raytrace
