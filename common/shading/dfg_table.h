#pragma once
// The environment-BRDF table of the split-sum approximation (Karis, "Real
// Shading in Unreal Engine 4", SIGGRAPH 2013 course notes), for the glTF
// metallic-roughness BRDF of common/shading/shading.glsl. At μ = n·wo and
// perceptual roughness r (α = r²), over the hemisphere of wi:
//   A(μ, r) = ∫ D·V·(1 − (1 − wo·h)⁵)·cos θ_i dωi,
//   B(μ, r) = ∫ D·V·(1 − wo·h)⁵·cos θ_i dωi,
// so that the specular lobe reflects f0·A + B of a uniform environment, and
//   C(μ)    = ∫ (1 − (1 − wo·h)⁵)/π·cos θ_i dωi,
// so that the diffuse part reflects c_diff·(1 − f0)·C (h = normalize(wi + wo)
// does not depend on α). metallic_roughness_ambient combines them.
//
// A and B are estimated with visible-normal samples (common/shading/ggx_vndf.h,
// estimator F·G₂/G₁), C with cosine-weighted ones, kSamplesPerSide² jittered
// strata per texel from a fixed seed, so the table is the same in every run. At
// r = 0 the lobe is a mirror and A, B are the Schlick weights 1 − (1 − μ)⁵, (1 − μ)⁵.
// Texel (i, j) holds μ = (i + 0.5)/N, r = (j + 0.5)/N: the centres of an
// N × N texture, so OpenGL's bilinear filter with clamp-to-edge and lookup()
// read the same values.
#include <vector>

#include <glm/glm.hpp>

namespace duo::shading {

class DfgTable {
 public:
  static constexpr int kSize = 32;            // texels along μ and along r
  static constexpr int kSamplesPerSide = 128;  // kSamplesPerSide² samples per texel

  // The table. Its texels are integrate()'s at the texel centres, computed
  // at build time (17 M BRDF samples, ~1 s of CPU: common/shading/make_dfg_table.cpp).
  static const DfgTable& get();
  // (A, B, C) at texel (i, j), i along μ, j along r.
  glm::vec3 texel(int i, int j) const { return texels_[std::size_t(j) * kSize + std::size_t(i)]; }
  // Bilinear between texel centres, clamped to the edge ones.
  glm::vec3 lookup(float n_dot_v, float roughness) const;
  // Row-major, μ fastest: what the rasterizer uploads.
  const std::vector<glm::vec3>& texels() const { return texels_; }

  // (A, B, C) at one (μ, r) by the table's own estimator (common/shading/dfg_integral.cpp).
  static glm::vec3 integrate(float n_dot_v, float roughness);

 private:
  DfgTable();
  std::vector<glm::vec3> texels_;
};

}  // namespace duo::shading
