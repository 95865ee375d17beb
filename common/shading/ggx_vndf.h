#pragma once
// Sampling GGX microfacet normals in proportion to their visible area (the
// distribution of visible normals, VNDF): Heitz, "Sampling the GGX
// Distribution of Visible Normals", JCGT 7(4), 2018. Isotropic α here.
//
// In the local frame of the surface (n = +z), for a view direction wo
// (wo.z > 0) the visible normals have the density per steradian of h
//   D_wo(h) = G₁(wo)·max(0, wo·h)·D(h)/wo.z,
//   G₁(wo) = 2·wo.z/(wo.z + √(α² + (1 − α²)·wo.z²))   (Smith, GGX),
// and a direction wi = reflect(−wo, h) has the density D_wo(h)/(4 wo·h)
// (the reflection's Jacobian, Walter et al. 2007, eq. 14). With the
// height-correlated G₂ the estimator of the specular lobe, f·cos θ_i/pdf,
// is F·G₂/G₁: the table of common/shading/dfg_table.h and the path
// tracer's BSDF both use that.
#include <glm/glm.hpp>

namespace duo::shading {

// Smith's masking term G₁ for GGX, cos θ = wo.z in (0, 1].
float smith_g1(float alpha, float cos_theta);
// Height-correlated masking-shadowing G₂(wi, wo) = 1/(1 + Λ(wi) + Λ(wo)).
float smith_g2(float alpha, float cos_i, float cos_o);
// A visible normal for the local view wo (wo.z > 0), from u in [0, 1)².
glm::vec3 sample_ggx_vndf(glm::vec3 wo, float alpha, glm::vec2 u);
// D_wo(h) above, per steradian of h.
float ggx_vndf_pdf(glm::vec3 wo, glm::vec3 h, float alpha);

}  // namespace duo::shading
