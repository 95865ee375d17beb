// The shared shading formulas (common/shading/shading.glsl) against hand-derived values.
#include <gtest/gtest.h>

#include "common/shading/shading.h"

#include "common/scene/area_light.h"
#include "common/scene/shapes.h"

namespace duo::shading {
namespace {

TEST(Shading, DirectionalLightGivesIrradianceTimesCosineOverPi) {
  Light sun{.name = "sun", .type = LightType::Directional, .direction = glm::normalize(glm::vec3(0, -1, -1)),
            .irradiance = glm::vec3(2.0f)};
  LightSample s = sample_light(light_params(sun), glm::vec3(5, 0, 7));
  EXPECT_NEAR(glm::distance(s.wi, glm::normalize(glm::vec3(0, 1, 1))), 0.0f, 1e-6f);
  glm::vec3 L = lambert_direct(glm::vec3(0.5f), glm::vec3(0, 1, 0), s, 1.0f);
  // (ρ/π)·E·cos 45° = 0.5/π · 2 · 0.7071
  EXPECT_NEAR(L.x, 0.5f / DUO_PI * 2.0f * std::sqrt(0.5f), 1e-6f);
  EXPECT_EQ(lambert_direct(glm::vec3(0.5f), glm::vec3(0, 1, 0), s, 0.0f), glm::vec3(0.0f));
  // Lit from behind: nothing.
  EXPECT_EQ(lambert_direct(glm::vec3(0.5f), glm::vec3(0, -1, 0), s, 1.0f), glm::vec3(0.0f));
}

TEST(Shading, PointLightFallsOffWithTheSquareOfDistance) {
  Light bulb{.name = "bulb", .type = LightType::Point, .position = glm::vec3(0, 4, 0), .intensity = glm::vec3(32.0f)};
  LightSample s = sample_light(light_params(bulb), glm::vec3(0));
  EXPECT_FLOAT_EQ(s.distance, 4.0f);
  EXPECT_FLOAT_EQ(s.irradiance.x, 2.0f);  // I / d² = 32 / 16
}

TEST(Shading, SpotConeIsFullInsideZeroOutsideSmoothBetween) {
  Light spot{.name = "spot", .type = LightType::Spot, .position = glm::vec3(0, 1, 0), .direction = glm::vec3(0, -1, 0),
             .intensity = glm::vec3(1.0f), .inner_deg = 20.0f, .outer_deg = 40.0f};
  LightParams p = light_params(spot);
  auto at_angle = [&](float deg) {
    glm::vec3 q(std::tan(glm::radians(deg)), 0, 0);  // 1 unit below the light
    return sample_light(p, q).irradiance.x * glm::dot(q - spot.position, q - spot.position);
  };
  EXPECT_NEAR(at_angle(0), 1.0f, 1e-5f);
  EXPECT_NEAR(at_angle(19.9f), 1.0f, 1e-5f);
  EXPECT_NEAR(at_angle(40.1f), 0.0f, 1e-6f);
  const float mid = at_angle(30.0f);
  EXPECT_GT(mid, 0.0f);
  EXPECT_LT(mid, 1.0f);
  // smoothstep in cos θ between cos 40° and cos 20°.
  const float t = (std::cos(glm::radians(30.0f)) - std::cos(glm::radians(40.0f))) /
                  (std::cos(glm::radians(20.0f)) - std::cos(glm::radians(40.0f)));
  EXPECT_NEAR(mid, t * t * (3 - 2 * t), 1e-4f);
}

TEST(Shading, AmbientIsTheFurnaceIdentity) {
  EXPECT_EQ(lambert_ambient(glm::vec3(0.25f, 0.5f, 1.0f), glm::vec3(2.0f)), glm::vec3(0.5f, 1.0f, 2.0f));
  EXPECT_EQ(mirror_ambient(glm::vec3(0.9f), glm::vec3(1.0f)), glm::vec3(0.9f));
}

TEST(Shading, PhongBrdfIsTheNormalizedBlinnPhongFormula) {
  const glm::vec3 n(0, 0, 1);
  const glm::vec3 albedo(0.5f, 0.25f, 0.0f), specular(0.25f, 0.5f, 0.75f);
  // wi = wo = n: h = n, so f = albedo/π + specular·(e + 8)/(8π).
  const glm::vec3 f = phong_brdf(albedo, specular, 16.0f, n, n, n);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(f[c], albedo[c] / DUO_PI + specular[c] * 24.0f / (8.0f * DUO_PI), 1e-6f);
  // wi at 60° and wo at −60° in the x-z plane: h = n again.
  const glm::vec3 wi(std::sin(glm::radians(60.0f)), 0, 0.5f), wo(-wi.x, 0, 0.5f);
  EXPECT_NEAR(phong_brdf(albedo, specular, 16.0f, n, wi, wo).y, f.y, 1e-5f);
  // wi = n, wo at 60°: n·h = cos 30°.
  const float expected = albedo.y / DUO_PI + specular.y * 24.0f / (8.0f * DUO_PI) * std::pow(std::cos(glm::radians(30.0f)), 16.0f);
  EXPECT_NEAR(phong_brdf(albedo, specular, 16.0f, n, n, wo).y, expected, 1e-5f);
  // Below the surface: nothing.
  EXPECT_EQ(phong_brdf(albedo, specular, 16.0f, n, -n, n), glm::vec3(0.0f));
  EXPECT_EQ(phong_brdf(albedo, specular, 16.0f, n, n, -wo), glm::vec3(0.0f));
  // A zero specular is exactly Lambert.
  EXPECT_EQ(phong_brdf(albedo, glm::vec3(0.0f), 16.0f, n, wi, wo), albedo * (1.0f / DUO_PI));
}

TEST(Shading, PhongDirectIsBrdfTimesIrradianceTimesCosine) {
  Light sun{.name = "sun", .type = LightType::Directional, .direction = glm::vec3(0, -1, 0), .irradiance = glm::vec3(3.0f)};
  const LightSample s = sample_light(light_params(sun), glm::vec3(0));
  const glm::vec3 n(0, 1, 0), wo = glm::normalize(glm::vec3(1, 1, 0));
  const glm::vec3 albedo(0.3f), specular(0.6f);
  const glm::vec3 L = phong_direct(albedo, specular, 32.0f, n, wo, s, 0.5f);
  EXPECT_NEAR(L.x, phong_brdf(albedo, specular, 32.0f, n, s.wi, wo).x * 3.0f * 1.0f * 0.5f, 1e-6f);
  // With no specular it is lambert_direct.
  EXPECT_NEAR(phong_direct(albedo, glm::vec3(0.0f), 32.0f, n, wo, s, 1.0f).x, lambert_direct(albedo, n, s, 1.0f).x, 1e-7f);
  EXPECT_EQ(phong_ambient(glm::vec3(0.25f), glm::vec3(0.5f), glm::vec3(2.0f)), glm::vec3(1.5f));
}

// The lobe's directional albedo ρ(wo) = ∫ lobe(wi, wo)·cos θi dωi (specular = 1),
// by a midpoint rule over the hemisphere in (cos θ, φ): 2000 × 720 cells
// resolve even the exponent-1000 lobe (width ~0.05 rad ≈ 40 cells in cos θ near
// the peak). White-furnace check of the (e + 8)/(8π) normalization: it is an
// approximation (RTR 3rd ed. §7.6 presents it as an approximation, exact neither with the cosine
// and the hemisphere's edge), measured here to overshoot at normal incidence by
// up to 7.5 % (ρ = 1.024 at e = 1, 1.075 at e = 8, 1.027 at e = 64, ~1.0 at
// e = 1000), and to fall well below 1 at grazing view (no Fresnel, lobe cut by
// the horizon). The bound asserted is therefore 1.08, not 1: with the loader's
// albedo + specular <= 1 a phong surface reflects at most 8 % more than it
// receives.
double lobe_albedo(float exponent, float view_deg) {
  const glm::vec3 n(0, 0, 1);
  const glm::vec3 wo(std::sin(glm::radians(view_deg)), 0, std::cos(glm::radians(view_deg)));
  constexpr int kCos = 2000, kPhi = 720;
  double sum = 0.0;
  for (int i = 0; i < kCos; ++i) {
    const float z = (float(i) + 0.5f) / kCos;
    const float r = std::sqrt(1.0f - z * z);
    for (int j = 0; j < kPhi; ++j) {
      const float phi = 2.0f * DUO_PI * (float(j) + 0.5f) / kPhi;
      const glm::vec3 wi(r * std::cos(phi), r * std::sin(phi), z);
      sum += double(phong_brdf(glm::vec3(0.0f), glm::vec3(1.0f), exponent, n, wi, wo).x) * z;
    }
  }
  return sum * (2.0 * DUO_PI) / (double(kCos) * kPhi);  // dω = d(cos θ) dφ
}

TEST(Shading, BlinnPhongLobeReflectsAtMostWhatItReceives) {
  for (float exponent : {1.0f, 4.0f, 8.0f, 16.0f, 64.0f, 1000.0f})
    for (float view_deg : {0.0f, 45.0f, 80.0f}) {
      const double rho = lobe_albedo(exponent, view_deg);
      EXPECT_LE(rho, 1.08) << "exponent " << exponent << " view " << view_deg;
      EXPECT_GT(rho, view_deg == 0.0f ? 0.95 : 0.02) << "exponent " << exponent << " view " << view_deg;
    }
  EXPECT_NEAR(lobe_albedo(1000.0f, 0.0f), 1.0, 0.03);
}

TEST(Shading, AreaLightAtItsCentreIsACosineLobe) {
  // A 2 × 2 panel at height 3 facing down, radiance 4: L·A = 16 W/sr along the normal.
  Light panel{.name = "panel", .type = LightType::Area,
              .corners = {glm::vec3(-1, 3, -1), glm::vec3(1, 3, -1), glm::vec3(1, 3, 1), glm::vec3(-1, 3, 1)},
              .radiance = glm::vec3(4.0f)};
  summarize_emitter(panel, area_light_mesh(panel));
  const LightParams p = light_params(panel);
  EXPECT_EQ(p.type, DUO_LIGHT_AREA);
  EXPECT_NEAR(p.color.x, 16.0f, 1e-5f);
  LightSample below = sample_light(p, glm::vec3(0, 1, 0));
  EXPECT_NEAR(below.irradiance.x, 16.0f / 4.0f, 1e-5f);  // straight below, d = 2
  EXPECT_NEAR(below.cone, 1.0f, 1e-6f);
  // 45° off the normal at distance √2·2: E = 16·cos 45°/8.
  LightSample oblique = sample_light(p, glm::vec3(2, 1, 0));
  EXPECT_NEAR(oblique.irradiance.x, 16.0f * std::sqrt(0.5f) / 8.0f, 1e-5f);
  // Behind a one-sided panel: dark, and light_reaches says so; two-sided: mirrored.
  const LightSample above = sample_light(p, glm::vec3(0, 5, 0));
  EXPECT_EQ(above.irradiance, glm::vec3(0.0f));
  EXPECT_FALSE(light_reaches(glm::vec3(0, 1, 0), above));
  panel.two_sided = true;
  EXPECT_NEAR(sample_light(light_params(panel), glm::vec3(0, 5, 0)).irradiance.x, 4.0f, 1e-5f);
}

TEST(Shading, AnEmitterThatIsNotFlatIsAPointOfItsMeanIntensity) {
  // A unit cube of radiance 2: area 6, so the stand-in is a point at its
  // centre of intensity L·A/4 = 3 W/sr in every direction (a convex body's
  // projected area averages A/4).
  Light lamp{.name = "lamp", .type = LightType::Area, .radiance = glm::vec3(2.0f), .two_sided = true};
  TriangleMesh cube = make_box(glm::vec3(1.0f));
  for (glm::vec3& v : cube.positions) v += glm::vec3(0, 5, 0);
  summarize_emitter(lamp, cube);
  EXPECT_FALSE(lamp.flat);
  EXPECT_NEAR(lamp.area, 6.0f, 1e-5f);
  const LightParams p = light_params(lamp);
  EXPECT_EQ(p.type, DUO_LIGHT_POINT);
  EXPECT_NEAR(p.color.x, 3.0f, 1e-5f);
  for (glm::vec3 at : {glm::vec3(0, 3, 0), glm::vec3(2, 5, 0), glm::vec3(0, 7, 0)})
    EXPECT_NEAR(sample_light(p, at).irradiance.x, 3.0f / 4.0f, 1e-5f) << "2 units from the centre";
}

}  // namespace
}  // namespace duo::shading
