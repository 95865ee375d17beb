#pragma once
// The environment prepared for the split-sum approximation (Karis, "Real
// Shading in Unreal Engine 4", SIGGRAPH 2013 course notes):
//
// - a cube map whose mip level m holds the environment prefiltered with the
//   GGX lobe of perceptual roughness r_m = m/(levels − 1), under Karis's
//   assumption n = v = R (the lobe about the reflected direction R):
//     L_m(R) = Σ_k L(l_k)·(R·l_k) / Σ_k (R·l_k),
//   l_k = reflect(−R, h_k), h_k drawn ∝ D(α_m, ·)·cos about R (a Hammersley
//   set), each read from the environment's mip chain (solid-angle means of
//   2 × 2 texels) at the level whose texels match the sample's solid angle
//   1/(N·pdf), pdf = D/4: filtered importance sampling (Křivánek & Colbert,
//   "Real-time Shading with Filtered Importance Sampling", EGSR 2008);
//   level 0 is the environment itself (a mirror);
// - the irradiance as nine spherical-harmonic coefficients (Ramamoorthi &
//   Hanrahan, "An Efficient Representation for Irradiance Environment Maps",
//   SIGGRAPH 2001): L_lm = Σ L·Y_lm·dω over the base cube's texels, scaled by
//   Â_l/π (Â₀ = π, Â₁ = 2π/3, Â₂ = π/4), so that shading.glsl's sh9_radiance
//   gives the diffuse radiance E(n)/π.
#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/scene.h"
#include "raster/reflection/env_cube.h"

namespace duo::raster {

struct PrefilteredEnvironment {
  std::vector<CubeImage> levels;   // level m: size >> m texels per face, roughness m/(levels − 1)
  std::array<glm::vec3, 9> sh{};   // diffuse radiance coefficients, W/(m²·sr), shading.glsl's order
};

// `size` texels per face at level 0 (a power of two ≥ 8); levels down to 4 × 4.
PrefilteredEnvironment prefilter_environment(const Environment& environment, int size);

// The nine coefficients of the diffuse radiance of `cube` (see above).
std::array<glm::vec3, 9> irradiance_sh9(const CubeImage& cube);

}  // namespace duo::raster
