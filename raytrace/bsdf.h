#pragma once
// The path tracer's BSDFs with their importance sampling: Lambertian (diffuse
// materials, and the albedo an emitter may reflect with), the shared
// normalized Blinn-Phong (common/shading/shading.glsl's phong_brdf) and the
// shared glTF metallic-roughness BRDF (metallic_roughness_brdf).
//
// Each samples one of two lobes, chosen with probability P_s for the
// specular lobe, and gives wi the mixture pdf P_d·pdf_d(wi) + P_s·pdf_s(wi)
// whichever lobe drew it (one-sample MIS with the balance heuristic over the
// lobes); the weight is f·cos θ_i/pdf.
//   diffuse lobe: cosine-weighted wi, pdf_d(wi) = cos θ_i/π. A Lambertian's
//     weight is its albedo exactly (f·cos/pdf cancels).
//   Blinn-Phong, P_s ∝ luminance(specular) against luminance(albedo): the half
//     vector h about n with density (e + 1)/(2π)·(n·h)^e per steradian
//     (cos θ_h = u₁^(1/(e+1)), φ = 2πu₂; Blinn's lobe), and
//     wi = reflect(−wo, h) = 2(wo·h)h − wo, so
//     pdf_s(wi) = (e + 1)/(2π)·(n·h)^e/(4 wo·h) (the Jacobian of the
//     reflection, Walter et al. 2007, eq. 14).
//   metallic-roughness, P_s ∝ luminance(F(n·wo)) against
//     luminance(c_diff·(1 − f0)): h from GGX's visible normals
//     (common/shading/ggx_vndf.h), pdf_s(wi) = D_wo(h)/(4 wo·h). A smooth
//     surface (α < DUO_SMOOTH_ALPHA) has a mirror for its specular lobe: the
//     sample is the reflected direction, `delta`, weighted F(n·wo)/P_s, and
//     eval and pdf cover the diffuse lobe alone.
#include <glm/glm.hpp>

#include "common/scene/material.h"
#include "raytrace/sampling/rng.h"

namespace duo::raytrace {

struct BsdfSample {
  bool valid = false;     // false: the path ends (wi below the surface, or nothing reflects)
  bool delta = false;     // a mirror direction: no light sample can find it (the path counts emission in full)
  glm::vec3 wi{0.0f};     // unit, world space
  glm::vec3 weight{0.0f}; // f·cos θ_i/pdf
  float pdf = 0.0f;       // per steradian; 0 for a delta sample
};

class Bsdf {
 public:
  static Bsdf lambertian(glm::vec3 albedo) { return Bsdf(Kind::Lambertian, albedo, glm::vec3(0.0f), 0.0f); }
  // Material::albedo, specular, exponent of a phong material.
  static Bsdf phong(const SurfaceMaterial& m) { return Bsdf(Kind::Phong, m.albedo, m.specular, m.exponent); }
  // Material::albedo (the base colour), metallic, roughness of a metallic_roughness material.
  static Bsdf metallic_roughness(const SurfaceMaterial& m);
  // The BSDF of a diffuse, phong or metallic_roughness material (an emitter's:
  // Lambertian of its albedo); mirrors are the integrators' own.
  static Bsdf of(const SurfaceMaterial& m);

  // Whether anything is reflected (the path may end at once otherwise).
  bool reflects() const;
  // f(wi, wo) for unit shading normal n, wi towards the light, wo towards the viewer.
  glm::vec3 eval(glm::vec3 n, glm::vec3 wi, glm::vec3 wo) const;
  // The density with which sample() draws wi, per steradian.
  float pdf(glm::vec3 n, glm::vec3 wi, glm::vec3 wo) const;
  // A reflected direction. Draws rng.uniform2() (Lambertian), or rng.uniform()
  // to choose the lobe and then rng.uniform2().
  BsdfSample sample(glm::vec3 n, glm::vec3 wo, Rng& rng) const;

 private:
  enum class Kind { Lambertian, Phong, MetallicRoughness };
  Bsdf(Kind kind, glm::vec3 albedo, glm::vec3 specular, float exponent);
  float specular_probability(glm::vec3 n, glm::vec3 wo) const;
  float specular_pdf(glm::vec3 n, glm::vec3 wi, glm::vec3 wo) const;
  bool smooth() const;

  Kind kind_;
  glm::vec3 albedo_;    // Lambertian, phong: the albedo; metallic-roughness: the base colour
  glm::vec3 specular_;  // phong: the specular reflectance
  float exponent_;      // phong: the Blinn-Phong exponent
  float metallic_ = 0.0f, roughness_ = 1.0f, alpha_ = 1.0f;  // metallic-roughness
  float p_specular_;    // phong: the probability of sampling the specular lobe
};

}  // namespace duo::raytrace
