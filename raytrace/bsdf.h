#pragma once
// The path tracer's non-delta BSDFs: Lambertian (diffuse materials, and the
// albedo an emitter may reflect with) and the shared normalized Blinn-Phong
// (common/shading/shading.glsl's phong_brdf), with their importance sampling.
//
// Sampling the Blinn-Phong BRDF: choose one lobe with probabilities in
// proportion to luminance(albedo) and luminance(specular), then
//   diffuse:  cosine-weighted wi, pdf_d(wi) = cos θ_i/π;
//   specular: the half vector h about n with density (e + 1)/(2π)·(n·h)^e per
//             steradian (cos θ_h = u₁^(1/(e+1)), φ = 2πu₂; Blinn's lobe), and
//             wi = reflect(−wo, h) = 2(wo·h)h − wo, so
//             pdf_s(wi) = (e + 1)/(2π)·(n·h)^e / (4 wo·h) (the Jacobian of the
//             reflection, Walter et al. 2007, eq. 14).
// The pdf of wi (for MIS and the weight) is the mixture
// P_d·pdf_d(wi) + P_s·pdf_s(wi) whichever lobe drew it (one-sample MIS with the
// balance heuristic over the lobes), and the weight f·cos θ_i/pdf.
// A Lambertian's weight is its albedo exactly (f·cos/pdf cancels).
#include <glm/glm.hpp>

#include "common/scene/material.h"
#include "raytrace/sampling/rng.h"

namespace duo::raytrace {

struct BsdfSample {
  bool valid = false;     // false: the path ends (wi below the surface, or nothing reflects)
  glm::vec3 wi{0.0f};     // unit, world space
  glm::vec3 weight{0.0f}; // f·cos θ_i/pdf
  float pdf = 0.0f;       // per steradian
};

class Bsdf {
 public:
  static Bsdf lambertian(glm::vec3 albedo) { return Bsdf(albedo, glm::vec3(0.0f), 0.0f, false); }
  // Material::albedo, specular, exponent of a phong material.
  static Bsdf phong(const Material& m) { return Bsdf(m.albedo, m.specular, m.exponent, true); }

  // Whether anything is reflected (the path may end at once otherwise).
  bool reflects() const;
  // f(wi, wo) for unit shading normal n, wi towards the light, wo towards the viewer.
  glm::vec3 eval(glm::vec3 n, glm::vec3 wi, glm::vec3 wo) const;
  // The density with which sample() draws wi, per steradian.
  float pdf(glm::vec3 n, glm::vec3 wi, glm::vec3 wo) const;
  // A reflected direction. Draws rng.uniform2() (Lambertian), or rng.uniform()
  // to choose the lobe and then rng.uniform2() (phong).
  BsdfSample sample(glm::vec3 n, glm::vec3 wo, Rng& rng) const;

 private:
  Bsdf(glm::vec3 albedo, glm::vec3 specular, float exponent, bool phong);
  float specular_pdf(glm::vec3 n, glm::vec3 wi, glm::vec3 wo) const;

  glm::vec3 albedo_, specular_;
  float exponent_;
  bool phong_;
  float p_specular_;  // probability of sampling the specular lobe
};

}  // namespace duo::raytrace
