#include "common/shading/ggx_vndf.h"

#include <algorithm>
#include <cmath>

#include "common/shading/shading.h"

namespace duo::shading {

float smith_g1(float alpha, float cos_theta) {
  if (!(cos_theta > 0.0f)) return 0.0f;
  const float a2 = alpha * alpha;
  return 2.0f * cos_theta / (cos_theta + std::sqrt(a2 + (1.0f - a2) * cos_theta * cos_theta));
}

float smith_g2(float alpha, float cos_i, float cos_o) {
  if (!(cos_i > 0.0f) || !(cos_o > 0.0f)) return 0.0f;
  return smith_visibility(alpha, cos_i, cos_o) * 4.0f * cos_i * cos_o;
}

glm::vec3 sample_ggx_vndf(glm::vec3 wo, float alpha, glm::vec2 u) {
  // Stretch the view into the hemisphere configuration (α = 1) …
  const glm::vec3 v = glm::normalize(glm::vec3(alpha * wo.x, alpha * wo.y, wo.z));
  // … build an orthonormal basis about it …
  const float len2 = v.x * v.x + v.y * v.y;
  const glm::vec3 t1 = len2 > 0.0f ? glm::vec3(-v.y, v.x, 0.0f) / std::sqrt(len2) : glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 t2 = glm::cross(v, t1);
  // … sample the projected area: a disk, its lower half warped onto the visible half …
  const float r = std::sqrt(u.x);
  const float phi = 2.0f * DUO_PI * u.y;
  const float p1 = r * std::cos(phi);
  const float s = 0.5f * (1.0f + v.z);
  const float p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * r * std::sin(phi);
  // … lift it to the hemisphere and unstretch.
  const glm::vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * v;
  return glm::normalize(glm::vec3(alpha * nh.x, alpha * nh.y, std::max(0.0f, nh.z)));
}

float ggx_vndf_pdf(glm::vec3 wo, glm::vec3 h, float alpha) {
  const float wo_h = glm::dot(wo, h);
  if (!(wo.z > 0.0f) || !(wo_h > 0.0f)) return 0.0f;
  return smith_g1(alpha, wo.z) * wo_h * ggx_distribution(alpha, h.z) / wo.z;
}

}  // namespace duo::shading
