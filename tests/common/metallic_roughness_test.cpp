// The glTF metallic-roughness BRDF of common/shading/shading.glsl, GGX's
// visible-normal sampler (common/shading/ggx_vndf.h) and the split-sum's
// environment-BRDF table (common/shading/dfg_table.h), each against an
// identity or a quadrature known before the code: the normalization of D,
// the "weak white furnace" of masking, reciprocity, and the directional
// albedo by brute-force integration of the shared BRDF.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/shading/dfg_table.h"
#include "common/shading/ggx_vndf.h"
#include "common/shading/shading.h"

namespace duo::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

glm::vec3 spherical(double theta, double phi) {
  return {float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)), float(std::cos(theta))};
}

// The midpoint rule for ∫ f(ω) dω over nt × np (θ, φ) cells of the hemisphere about +z, in double.
template <class F>
double hemisphere_integral(int nt, int np, F f) {
  double sum = 0;
  for (int i = 0; i < nt; ++i) {
    const double theta = (i + 0.5) * (kPi / 2) / nt;
    for (int j = 0; j < np; ++j) sum += f(spherical(theta, (j + 0.5) * 2 * kPi / np)) * std::sin(theta);
  }
  return sum * (kPi / 2 / nt) * (2 * kPi / np);
}

glm::vec3 view(double cos_o) { return {float(std::sqrt(std::max(0.0, 1 - cos_o * cos_o))), 0.0f, float(cos_o)}; }

// ∫ f(wi, wo) cos θ_i dωi of the shared BRDF (red channel), base colour b, metallic m.
double directional_albedo(float b, float metallic, float roughness, double cos_o, int nt = 512) {
  const glm::vec3 n(0, 0, 1), wo = view(cos_o);
  return hemisphere_integral(nt, 2 * nt, [&](glm::vec3 wi) {
    return double(shading::metallic_roughness_brdf(glm::vec3(b), metallic, roughness, n, wi, wo).x) * wi.z;
  });
}

TEST(Ggx, DistributionProjectsToUnitArea) {
  // ∫ D(h)·(n·h) dω_h = 1: the microfacets' projected area is the surface's
  // (Walter et al. 2007, eq. 4). Bound 1e-3: the midpoint rule at α = 0.09 on
  // 1024 × 16 cells (D is isotropic: φ adds nothing), measured ~1e-5.
  for (const float alpha : {0.09f, 0.25f, 0.5f, 1.0f}) {
    const double sum = hemisphere_integral(4096, 4, [&](glm::vec3 h) {
      return double(shading::ggx_distribution(alpha, h.z)) * h.z;
    });
    EXPECT_NEAR(sum, 1.0, 1e-3) << "alpha " << alpha;
  }
}

TEST(Ggx, VisibleNormalsPdfIntegratesToOne) {
  // ∫ D_wo(h) dω_h = ∫ G₁(wo)·max(0, wo·h)·D(h)/wo.z dω_h = 1: the "weak white
  // furnace" (Heitz 2014, §3): the visible projected area of the microfacets is
  // the surface's, seen from any wo. Checks G₁ against D. Bound 2e-3 (midpoint
  // rule, 1024 × 2048 cells, measured ≲ 2e-4).
  for (const float alpha : {0.09f, 0.36f, 1.0f})
    for (const double cos_o : {1.0, 0.6, 0.2}) {
      const glm::vec3 wo = view(cos_o);
      const double sum = hemisphere_integral(1024, 2048, [&](glm::vec3 h) {
        return double(shading::ggx_vndf_pdf(wo, h, alpha));
      });
      EXPECT_NEAR(sum, 1.0, 2e-3) << "alpha " << alpha << " cos_o " << cos_o;
    }
}

TEST(Ggx, VisibleNormalSamplesFollowTheirPdf) {
  // 200 000 samples of sample_ggx_vndf binned in 16 × 16 (cos θ_h, φ_h) cells;
  // each cell's count against n·∫_cell pdf (a fine midpoint rule), by
  // Pearson's χ² over the cells with ≥ 20 expected. The samples are a rank-1
  // lattice, so a correct sampler stays far below the χ² of random samples
  // (≈ the cell count; measured 4.8 over 168 cells); the bound, 2 × cells,
  // fails a wrong stretch or warp, which moves whole bands of cells by many σ
  // (sampling D·cos θ_h in place of the visible normals: χ² = 7.4·10⁴).
  const float alpha = 0.3f;
  const glm::vec3 wo = view(0.5);
  constexpr int bins = 16, samples = 200000;
  std::vector<double> counts(bins * bins, 0.0), expected(bins * bins, 0.0);
  auto bin_of = [](glm::vec3 h) {
    const int i = std::min(bins - 1, int(h.z * bins));
    double phi = std::atan2(double(h.y), double(h.x));
    if (phi < 0) phi += 2 * kPi;
    const int j = std::min(bins - 1, int(phi / (2 * kPi) * bins));
    return i * bins + j;
  };
  for (int k = 0; k < samples; ++k) {
    const glm::vec2 u(float((k + 0.5) / samples), float(std::fmod(k * 0.6180339887498949, 1.0)));  // a (0, 2)-ish lattice
    counts[std::size_t(bin_of(shading::sample_ggx_vndf(wo, alpha, u)))] += 1;
  }
  // ∫ pdf dω over a cell in (cos θ, φ): dω = d(cos θ) dφ.
  constexpr int sub = 32;
  for (int i = 0; i < bins * sub; ++i)
    for (int j = 0; j < bins * sub; ++j) {
      const double c = (i + 0.5) / (bins * sub), phi = (j + 0.5) * 2 * kPi / (bins * sub);
      const glm::vec3 h = spherical(std::acos(c), phi);
      expected[std::size_t(bin_of(h))] += double(shading::ggx_vndf_pdf(wo, h, alpha)) * (1.0 / (bins * sub)) *
                                          (2 * kPi / (bins * sub)) * samples;
    }
  double chi2 = 0;
  int cells = 0;
  for (std::size_t c = 0; c < counts.size(); ++c) {
    if (expected[c] < 20) continue;
    chi2 += (counts[c] - expected[c]) * (counts[c] - expected[c]) / expected[c];
    ++cells;
  }
  RecordProperty("vndf_chi2", std::to_string(chi2) + " over " + std::to_string(cells) + " cells");
  ASSERT_GT(cells, 100);
  EXPECT_LT(chi2, 2.0 * cells);
}

TEST(MetallicRoughness, IsReciprocal) {
  // f(wi, wo) = f(wo, wi): F depends on wo·h = wi·h, V is symmetric in its
  // cosines. Bound: float rounding, 1e-5 relative.
  const glm::vec3 n(0, 0, 1), base(0.9f, 0.5f, 0.2f);
  for (int k = 0; k < 200; ++k) {
    const glm::vec3 a = spherical(std::fmod(k * 0.754877666, 1.0) * 1.5, k * 2.399963);
    const glm::vec3 b = spherical(std::fmod(k * 0.569840291, 1.0) * 1.5, k * 1.1);
    for (const float metallic : {0.0f, 0.4f, 1.0f})
      for (const float roughness : {0.2f, 0.7f}) {
        const glm::vec3 ab = shading::metallic_roughness_brdf(base, metallic, roughness, n, a, b);
        const glm::vec3 ba = shading::metallic_roughness_brdf(base, metallic, roughness, n, b, a);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(ab[c], ba[c], 1e-5f * std::max(1.0f, ab[c])) << k;
      }
  }
}

TEST(MetallicRoughness, WhiteMetalFurnaceLosesOnlyWhatSingleScatteringMisses) {
  // A white metal (F = 1) reflects ∫ D·G₂/(4 cos θ_o) dωi ≤ 1 of a uniform
  // environment: what it loses is light that would scatter again between
  // microfacets, which one-bounce microfacet models leave out (Kulla & Conty,
  // "Revisiting Physically Based Shading at Imageworks", SIGGRAPH 2017).
  // Smooth surfaces lose nothing; rough ones at grazing view lose most.
  // Bounds: ≤ 1 + 1e-3 (quadrature), ≥ 0.99 at α = 0.01, and the loss grows
  // with roughness.
  for (const double cos_o : {1.0, 0.5, 0.2}) {
    double previous = 1.0 + 1e-3;
    for (const float roughness : {0.1f, 0.4f, 0.7f, 1.0f}) {
      const double e = directional_albedo(1.0f, 1.0f, roughness, cos_o, roughness < 0.3f ? 2048 : 512);
      RecordProperty("white_metal_" + std::to_string(cos_o) + "_" + std::to_string(roughness), std::to_string(e));
      EXPECT_LE(e, previous) << "cos_o " << cos_o << " roughness " << roughness;
      if (roughness == 0.1f) {
        EXPECT_GT(e, 0.99) << cos_o;
      }
      previous = e;
    }
    EXPECT_LT(previous, cos_o < 0.3 ? 0.7 : 0.95) << "rough metal loses energy at cos_o " << cos_o;
  }
}

TEST(MetallicRoughness, RoughestWhiteMetalAtNormalViewReflectsOneMinusLnTwo) {
  // α = 1: D = 1/π and V = 0.5/(n·wi + n·wo), so at n·wo = 1
  //   E = ∫ (1/2π)·cos θ/(cos θ + 1) dω = ∫₀¹ x/(1 + x) dx = 1 − ln 2.
  // Both the quadrature of the BRDF and the table's estimator must find it.
  const double want = 1.0 - std::log(2.0);
  EXPECT_NEAR(directional_albedo(1.0f, 1.0f, 1.0f, 1.0), want, 1e-4);
  const glm::vec3 dfg = shading::DfgTable::integrate(1.0f, 1.0f);
  EXPECT_NEAR(dfg.x + dfg.y, want, 1e-3);
}

TEST(MetallicRoughness, WhiteDielectricAtNormalViewReflectsAtMostWhatArrives) {
  // base 1, metallic 0: (1 − F)·1/π + F·D·V, F ≥ 0.04. At normal view it
  // reflects ≤ 1, and ≥ 0.9 (the diffuse part alone gives ~0.94). The
  // specification's mix is not energy conserving at oblique views (its (1 − F)
  // weighs the diffuse part by F at wo·h, not by what the lobe took):
  // measured 1.025 at cos θ_o = 0.5 and 1.28 at 0.1 (roughness 0.3), which the
  // path tracer and the rasterizer share.
  for (const float roughness : {0.3f, 1.0f}) {
    const double e = directional_albedo(1.0f, 0.0f, roughness, 1.0);
    EXPECT_LE(e, 1.0 + 1e-3) << roughness;
    EXPECT_GT(e, 0.9) << roughness;
  }
}

TEST(SplitSumTerms, MultiscatteringMakesAWhiteMetalReflectEverything) {
  // With f0 = 1: F_avg = 1, FssEss = E_ss, so the two terms sum to
  // E_ss + E_ss·E_ms/(1 − E_ms) = E_ss + E_ms = 1 under a white environment:
  // the compensation's defining identity (Fdez-Agüera 2019, eq. 15), at any
  // table entry. Bound: float rounding.
  const shading::DfgTable& table = shading::DfgTable::get();
  for (const int i : {0, 10, 31})
    for (const int j : {4, 16, 31}) {
      const glm::vec3 dfg = table.texel(i, j), white(1.0f);
      const glm::vec3 single = shading::metallic_roughness_ambient(white, 1.0f, dfg, white, white);
      const glm::vec3 multiple = shading::multiscatter_ambient(white, 1.0f, dfg, white);
      EXPECT_LT(single.x, 1.0f - 1e-4f) << i << " " << j << ": single scattering alone loses some";
      EXPECT_NEAR(single.x + multiple.x, 1.0f, 1e-5f) << i << " " << j;
    }
}

TEST(SplitSumTerms, SpecularOcclusionAndDominantDirectionHaveTheirLimits) {
  // Lagarde & de Rousiers' fits at their ends: an open surface (ao = 1) keeps
  // all its specular light and a closed one (ao = 0) none; the dominant
  // direction is the mirror direction on a smooth surface and the normal on
  // the roughest (α = 1).
  for (const float n_v : {0.1f, 0.5f, 1.0f})
    for (const float alpha : {0.0f, 0.3f, 1.0f}) {
      EXPECT_EQ(shading::specular_occlusion(n_v, 1.0f, alpha), 1.0f);
      EXPECT_EQ(shading::specular_occlusion(n_v, 0.0f, alpha), 0.0f);
      const float half = shading::specular_occlusion(n_v, 0.5f, alpha);
      EXPECT_GT(half, 0.0f);
      EXPECT_LT(half, 1.0f);
    }
  const glm::vec3 n(0, 0, 1), r = glm::normalize(glm::vec3(1, 0, 1));
  const glm::vec3 smooth = shading::specular_dominant_direction(n, r, 0.0f);
  const glm::vec3 rough = shading::specular_dominant_direction(n, r, 1.0f);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(smooth[c], r[c], 1e-6f);
    EXPECT_NEAR(rough[c], n[c], 1e-6f);
  }
}

TEST(DfgTable, MatchesNumericalIntegrationOfTheBrdf) {
  // The table's A and B (visible-normal estimator) against brute-force
  // quadrature of the shared BRDF at texel centres: a white metal reflects
  // A + B, a black one (f0 = 0) B; C against a white dielectric's diffuse part.
  // Bound 1e-3, the issue's; texels with roughness ≥ 0.25 (finer lobes need a
  // finer quadrature than the test affords).
  const shading::DfgTable& table = shading::DfgTable::get();
  double worst = 0;
  constexpr int size = shading::DfgTable::kSize;
  for (const int i : {1, 8, 16, 24, 31})
    for (const int j : {8, 16, 24, 31}) {
      const float mu = (float(i) + 0.5f) / size, roughness = (float(j) + 0.5f) / size;
      const glm::vec3 dfg = table.texel(i, j);
      const double white = directional_albedo(1.0f, 1.0f, roughness, mu, 768);
      const double black = directional_albedo(0.0f, 1.0f, roughness, mu, 768);
      EXPECT_NEAR(dfg.x + dfg.y, white, 1e-3) << "mu " << mu << " roughness " << roughness;
      EXPECT_NEAR(dfg.y, black, 1e-3) << "mu " << mu << " roughness " << roughness;
      worst = std::max({worst, std::abs(dfg.x + dfg.y - white), std::abs(dfg.y - black)});
    }
  RecordProperty("dfg_worst_error", std::to_string(worst));
  // C: a dielectric whose specular part is black-bodied out (f0 → 0 is not
  // expressible, so integrate (1 − (1 − wo·h)⁵)/π·cos directly).
  for (const int i : {1, 16, 31}) {
    const double mu = (i + 0.5) / size;
    const glm::vec3 wo = view(mu);
    const double c = hemisphere_integral(512, 1024, [&](glm::vec3 wi) {
      const double m = 1.0 - std::clamp(double(glm::dot(wo, glm::normalize(wi + wo))), 0.0, 1.0);
      return (1.0 - m * m * m * m * m) / kPi * wi.z;
    });
    EXPECT_NEAR(table.texel(i, 0).z, c, 1e-3) << "mu " << mu;
  }
}

TEST(DfgTable, TheBuiltTableIsTheEstimatorsExactly) {
  // The texels are written at build time as hex floats; they must be what
  // integrate() gives now, bit for bit (a stale table would not be).
  const shading::DfgTable& table = shading::DfgTable::get();
  constexpr int size = shading::DfgTable::kSize;
  for (const int i : {0, 7, 31})
    for (const int j : {0, 12, 31}) {
      const glm::vec3 now = shading::DfgTable::integrate((float(i) + 0.5f) / size, (float(j) + 0.5f) / size);
      for (int c = 0; c < 3; ++c) EXPECT_EQ(table.texel(i, j)[c], now[c]) << i << " " << j << " " << c;
    }
}

TEST(DfgTable, MirrorRowIsSchlicksFresnel) {
  // Roughness 0's row: A + B = 1 (a white mirror reflects all) and B = (1 − μ)⁵ exactly.
  const shading::DfgTable& table = shading::DfgTable::get();
  for (int i = 0; i < shading::DfgTable::kSize; ++i) {
    const float mu = (float(i) + 0.5f) / shading::DfgTable::kSize;
    EXPECT_NEAR(table.texel(i, 0).x + table.texel(i, 0).y, 1.0f, 1e-6f);
    EXPECT_NEAR(table.texel(i, 0).y, std::pow(1.0f - mu, 5.0f), 1e-6f);
  }
}

TEST(DfgTable, LookupIsBilinearBetweenTexelCentres) {
  // lookup() reads what OpenGL's bilinear filter reads from the uploaded texture:
  // at a centre the texel, halfway between two centres their mean, past the edge the edge.
  const shading::DfgTable& table = shading::DfgTable::get();
  const float step = 1.0f / shading::DfgTable::kSize;
  const glm::vec3 a = table.texel(3, 5), b = table.texel(4, 5);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(table.lookup(3.5f * step, 5.5f * step)[c], a[c], 1e-6f);
    EXPECT_NEAR(table.lookup(4.0f * step, 5.5f * step)[c], 0.5f * (a[c] + b[c]), 1e-6f);
    EXPECT_NEAR(table.lookup(0.0f, 1.0f)[c], table.texel(0, shading::DfgTable::kSize - 1)[c], 1e-6f);
  }
}

}  // namespace
}  // namespace duo::test
