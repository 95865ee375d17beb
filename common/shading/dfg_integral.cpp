#include "common/shading/dfg_table.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "common/shading/ggx_vndf.h"
#include "common/shading/shading.h"

namespace duo::shading {

glm::vec3 DfgTable::integrate(float n_dot_v, float roughness) {
  const float mu = std::clamp(n_dot_v, 1e-4f, 1.0f);
  const glm::vec3 wo(std::sqrt(1.0f - mu * mu), 0.0f, mu);
  const float alpha = roughness * roughness;
  double a = 0.0, b = 0.0, c = 0.0;
  constexpr int n = kSamplesPerSide;
  // Jittered strata: the midpoint of each is biased, the GGX tail (u.x → 1)
  // being heavy. mt19937's output is the same on every platform (its
  // distributions are not), so the table is too.
  std::mt19937 bits(std::uint32_t(n_dot_v * 65536.0f) * 131u + std::uint32_t(roughness * 65536.0f));
  auto jitter = [&bits] { return float(bits() >> 8) * 0x1p-24f; };
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const glm::vec2 u((float(x) + jitter()) / n, (float(y) + jitter()) / n);
      if (!mirror_lobe(alpha)) {
        const glm::vec3 h = sample_ggx_vndf(wo, alpha, u);
        const float wo_h = glm::dot(wo, h);
        const glm::vec3 wi = 2.0f * wo_h * h - wo;
        if (wi.z > 0.0f && wo_h > 0.0f) {
          const float weight = smith_g2(alpha, wi.z, wo.z) / smith_g1(alpha, wo.z);  // f·cos/pdf without F
          const glm::vec2 f = schlick_weights(wo_h);
          a += weight * f.x;
          b += weight * f.y;
        }
      }
      // Cosine-weighted wi: (1 − (1 − wo·h)⁵)/π·cos/pdf = 1 − (1 − wo·h)⁵.
      const float r = std::sqrt(u.x), phi = 2.0f * DUO_PI * u.y;
      const glm::vec3 wi(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - u.x)));
      c += schlick_weights(glm::dot(wo, glm::normalize(wi + wo))).x;
    }
  }
  const double count = double(n) * n;
  if (mirror_lobe(alpha)) return {schlick_weights(mu), float(c / count)};  // the mirror: F(μ) exactly
  return {float(a / count), float(b / count), float(c / count)};
}

}  // namespace duo::shading
