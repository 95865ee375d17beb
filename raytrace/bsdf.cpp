#include "raytrace/bsdf.h"

#include <cmath>

#include "common/shading/shading.h"
#include "raytrace/sampling/sampling.h"

namespace duo::raytrace {

Bsdf::Bsdf(glm::vec3 albedo, glm::vec3 specular, float exponent, bool phong)
    : albedo_(albedo), specular_(specular), exponent_(exponent), phong_(phong), p_specular_(0.0f) {
  if (phong_) {
    const float d = std::max(0.0f, luminance(albedo_)), s = std::max(0.0f, luminance(specular_));
    p_specular_ = d + s > 0.0f ? s / (d + s) : 0.0f;
  }
}

bool Bsdf::reflects() const { return max_component(albedo_) > 0.0f || (phong_ && max_component(specular_) > 0.0f); }

glm::vec3 Bsdf::eval(glm::vec3 n, glm::vec3 wi, glm::vec3 wo) const {
  if (phong_) return shading::phong_brdf(albedo_, specular_, exponent_, n, wi, wo);
  return glm::dot(n, wi) > 0.0f ? albedo_ * (1.0f / kPi) : glm::vec3(0.0f);
}

float Bsdf::specular_pdf(glm::vec3 n, glm::vec3 wi, glm::vec3 wo) const {
  const glm::vec3 sum = wi + wo;
  const float len = glm::length(sum);
  if (!(len > 0.0f)) return 0.0f;
  const glm::vec3 h = sum / len;
  const float cos_h = glm::dot(n, h), wo_h = glm::dot(wo, h);
  if (!(cos_h > 0.0f) || !(wo_h > 0.0f)) return 0.0f;
  return (exponent_ + 1.0f) / (2.0f * kPi) * std::pow(cos_h, exponent_) / (4.0f * wo_h);
}

float Bsdf::pdf(glm::vec3 n, glm::vec3 wi, glm::vec3 wo) const {
  const float cos_i = glm::dot(n, wi);
  if (!phong_) return cosine_hemisphere_pdf(cos_i);
  if (!(cos_i > 0.0f)) return 0.0f;
  float p = (1.0f - p_specular_) * cosine_hemisphere_pdf(cos_i);
  if (p_specular_ > 0.0f) p += p_specular_ * specular_pdf(n, wi, wo);
  return p;
}

BsdfSample Bsdf::sample(glm::vec3 n, glm::vec3 wo, Rng& rng) const {
  BsdfSample s;
  const Frame frame(n);
  if (!phong_) {
    const glm::vec3 local = cosine_hemisphere(rng.uniform2());
    s.wi = glm::normalize(frame.to_world(local));
    s.pdf = cosine_hemisphere_pdf(local.z);
    s.weight = albedo_;  // f·cos/pdf = (ρ/π)·cos/(cos/π)
    s.valid = true;      // as ever: a grazing wi is left to the caller's geometric-normal test
    return s;
  }
  if (!reflects()) return s;
  const bool specular = rng.uniform() < p_specular_;
  const glm::vec2 u = rng.uniform2();
  if (specular) {
    const float cos_h = std::pow(u.x, 1.0f / (exponent_ + 1.0f));
    const float sin_h = std::sqrt(std::max(0.0f, 1.0f - cos_h * cos_h));
    const float phi = 2.0f * kPi * u.y;
    const glm::vec3 h = glm::normalize(frame.to_world({sin_h * std::cos(phi), sin_h * std::sin(phi), cos_h}));
    const float wo_h = glm::dot(wo, h);
    if (!(wo_h > 0.0f)) return s;
    s.wi = glm::normalize(2.0f * wo_h * h - wo);
  } else {
    s.wi = glm::normalize(frame.to_world(cosine_hemisphere(u)));
  }
  const float cos_i = glm::dot(n, s.wi);
  s.pdf = pdf(n, s.wi, wo);
  if (!(cos_i > 0.0f) || !(s.pdf > 0.0f)) return s;
  s.weight = eval(n, s.wi, wo) * (cos_i / s.pdf);
  s.valid = true;
  return s;
}

}  // namespace duo::raytrace
