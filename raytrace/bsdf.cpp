#include "raytrace/bsdf.h"

#include <cmath>

#include "common/shading/ggx_vndf.h"
#include "common/shading/shading.h"
#include "raytrace/sampling/sampling.h"

namespace duo::raytrace {

Bsdf::Bsdf(Kind kind, glm::vec3 albedo, glm::vec3 specular, float exponent)
    : kind_(kind), albedo_(albedo), specular_(specular), exponent_(exponent), p_specular_(0.0f) {
  if (kind_ == Kind::Phong) {
    const float d = std::max(0.0f, luminance(albedo_)), s = std::max(0.0f, luminance(specular_));
    p_specular_ = d + s > 0.0f ? s / (d + s) : 0.0f;
  }
}

Bsdf Bsdf::metallic_roughness(const SurfaceMaterial& m) {
  Bsdf b(Kind::MetallicRoughness, m.albedo, glm::vec3(0.0f), 0.0f);
  b.metallic_ = m.metallic;
  b.roughness_ = m.roughness;
  b.alpha_ = m.roughness * m.roughness;
  return b;
}

Bsdf Bsdf::of(const SurfaceMaterial& m) {
  if (m.type == MaterialType::Phong) return phong(m);
  if (m.type == MaterialType::MetallicRoughness) return metallic_roughness(m);
  return lambertian(m.albedo);
}

bool Bsdf::smooth() const { return shading::mirror_lobe(alpha_); }

bool Bsdf::reflects() const {
  // A metallic-roughness surface always reflects: its f0 is at least 0.04 (dielectric) or the base colour.
  if (kind_ == Kind::MetallicRoughness) return max_component(shading::metallic_f0(albedo_, metallic_)) > 0.0f;
  return max_component(albedo_) > 0.0f || (kind_ == Kind::Phong && max_component(specular_) > 0.0f);
}

glm::vec3 Bsdf::eval(glm::vec3 n, glm::vec3 wi, glm::vec3 wo) const {
  switch (kind_) {
    case Kind::Phong: return shading::phong_brdf(albedo_, specular_, exponent_, n, wi, wo);
    case Kind::MetallicRoughness: return shading::metallic_roughness_brdf(albedo_, metallic_, roughness_, n, wi, wo);
    case Kind::Lambertian: break;
  }
  return glm::dot(n, wi) > 0.0f ? albedo_ * (1.0f / kPi) : glm::vec3(0.0f);
}

float Bsdf::specular_probability(glm::vec3 n, glm::vec3 wo) const {
  if (kind_ != Kind::MetallicRoughness) return p_specular_;
  const glm::vec3 f0 = shading::metallic_f0(albedo_, metallic_);
  const float s = luminance(shading::schlick_fresnel(f0, glm::dot(n, wo)));
  const float d = luminance(shading::metallic_diffuse(albedo_, metallic_) * (glm::vec3(1.0f) - f0));
  return s + d > 0.0f ? s / (s + d) : 0.0f;
}

float Bsdf::specular_pdf(glm::vec3 n, glm::vec3 wi, glm::vec3 wo) const {
  const glm::vec3 sum = wi + wo;
  const float len = glm::length(sum);
  if (!(len > 0.0f)) return 0.0f;
  const glm::vec3 h = sum / len;
  const float cos_h = glm::dot(n, h), wo_h = glm::dot(wo, h);
  if (!(cos_h > 0.0f) || !(wo_h > 0.0f)) return 0.0f;
  if (kind_ == Kind::MetallicRoughness) {  // D_wo(h)/(4 wo·h) = G₁(wo)·D(h)/(4 n·wo)
    if (smooth()) return 0.0f;
    const float cos_o = glm::dot(n, wo);
    return shading::smith_g1(alpha_, cos_o) * shading::ggx_distribution(alpha_, cos_h) / (4.0f * cos_o);
  }
  return (exponent_ + 1.0f) / (2.0f * kPi) * std::pow(cos_h, exponent_) / (4.0f * wo_h);
}

float Bsdf::pdf(glm::vec3 n, glm::vec3 wi, glm::vec3 wo) const {
  const float cos_i = glm::dot(n, wi);
  if (kind_ == Kind::Lambertian) return cosine_hemisphere_pdf(cos_i);
  if (!(cos_i > 0.0f)) return 0.0f;
  const float p_specular = specular_probability(n, wo);
  float p = (1.0f - p_specular) * cosine_hemisphere_pdf(cos_i);
  if (p_specular > 0.0f) p += p_specular * specular_pdf(n, wi, wo);
  return p;
}

BsdfSample Bsdf::sample(glm::vec3 n, glm::vec3 wo, Rng& rng) const {
  BsdfSample s;
  const Frame frame(n);
  if (kind_ == Kind::Lambertian) {
    const glm::vec3 local = cosine_hemisphere(rng.uniform2());
    s.wi = glm::normalize(frame.to_world(local));
    s.pdf = cosine_hemisphere_pdf(local.z);
    s.weight = albedo_;  // f·cos/pdf = (ρ/π)·cos/(cos/π)
    s.valid = true;      // as ever: a grazing wi is left to the caller's geometric-normal test
    return s;
  }
  if (!reflects()) return s;
  const float p_specular = specular_probability(n, wo);
  const bool specular = rng.uniform() < p_specular;
  const glm::vec2 u = rng.uniform2();
  if (specular && kind_ == Kind::MetallicRoughness) {
    const float cos_o = glm::dot(n, wo);
    if (!(cos_o > 0.0f)) return s;
    if (smooth()) {  // the mirror lobe
      s.wi = glm::normalize(2.0f * cos_o * n - wo);
      s.weight = shading::schlick_fresnel(shading::metallic_f0(albedo_, metallic_), cos_o) / p_specular;
      s.delta = s.valid = true;
      return s;
    }
    const glm::vec3 local_wo(glm::dot(wo, frame.x), glm::dot(wo, frame.y), cos_o);
    const glm::vec3 h = glm::normalize(frame.to_world(shading::sample_ggx_vndf(local_wo, alpha_, u)));
    s.wi = glm::normalize(2.0f * glm::dot(wo, h) * h - wo);
  } else if (specular) {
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
