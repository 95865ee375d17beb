// glTF metallic-roughness materials in the Whitted and path-tracing
// integrators, against quadratures of the shared metallic_roughness_brdf
// (common/shading/shading.glsl), the rasterizer's formula term for term, and
// each other. Small images: the file runs in a few seconds on two cores.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "common/shading/dfg_table.h"
#include "common/shading/shading.h"
#include "raytrace/bsdf.h"
#include "raytrace/sampling/rng.h"
#include "tests/support/scene_builders.h"
#include "test_scene.h"

namespace duo::test {
namespace {

double grey(glm::vec3 v) { return (double(v.x) + v.y + v.z) / 3.0; }

glm::vec3 normal_of(const Image& image, int x, int y) {
  return {value(image, x, y, "normal.X"), value(image, x, y, "normal.Y"), value(image, x, y, "normal.Z")};
}

// The midpoint rule for ∫ f(ω) dω over 512 × 1024 (θ, φ) cells of the hemisphere about +z, in double.
template <class F>
double hemisphere_integral(F f) {
  constexpr int nt = 512, np = 1024;
  double sum = 0;
  for (int i = 0; i < nt; ++i) {
    const double theta = (i + 0.5) * (M_PI / 2) / nt;
    for (int j = 0; j < np; ++j) {
      const double phi = (j + 0.5) * 2 * M_PI / np;
      sum += f(glm::vec3(float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)),
                         float(std::cos(theta)))) *
             std::sin(theta);
    }
  }
  return sum * (M_PI / 2 / nt) * (2 * M_PI / np);
}

glm::vec3 view(double cos_o) { return {float(std::sqrt(std::max(0.0, 1 - cos_o * cos_o))), 0.0f, float(cos_o)}; }

// ∫ f(wi, wo) cos θi dωi of the shared BRDF (grey base colour b) by the rule
// above (measured converged to 1e-5 at roughness ≥ 0.25 by common's DfgTable test).
double directional_albedo(float b, float metallic, float roughness, double cos_o) {
  const glm::vec3 n(0, 0, 1), wo = view(cos_o);
  return hemisphere_integral([&](glm::vec3 wi) {
    return double(shading::metallic_roughness_brdf(glm::vec3(b), metallic, roughness, n, wi, wo).x) * wi.z;
  });
}

TEST(MetallicRoughnessBsdf, MixturePdfIntegratesToOneLessTheLobeBelowTheHorizon) {
  // ∫ pdf(wi) dωi over the hemisphere = 1 − P_s·(the visible normals' mass
  // that reflects wo below the surface): checks the 1/(4 wo·h) Jacobian and
  // the lobe choice against the VNDF (whose own integral common's tests
  // check). The lost mass by Monte Carlo over the sampler, 10⁵ draws
  // (σ ≈ 1.5e-3 at a 20 % loss). Bound 5e-3.
  const raytrace::Bsdf bsdf = raytrace::Bsdf::metallic_roughness(metallic_roughness(glm::vec3(0.8f), 0.5f, 0.7f));
  const glm::vec3 n(0, 0, 1);
  for (const double cos_o : {1.0, 0.3}) {
    const glm::vec3 wo = view(cos_o);
    const double sum = hemisphere_integral([&](glm::vec3 wi) { return double(bsdf.pdf(n, wi, wo)); });
    raytrace::Rng rng(7, 0, 0, 1);
    int lost = 0;
    constexpr int draws = 100000;
    for (int k = 0; k < draws; ++k) lost += !bsdf.sample(n, wo, rng).valid;
    RecordProperty("pdf_integral_cos_o_" + std::to_string(cos_o), std::to_string(sum));
    EXPECT_NEAR(sum, 1.0 - double(lost) / draws, 5e-3) << "cos_o " << cos_o;
  }
}

TEST(PathTracerMetallicRoughness, RoughMetalFurnaceLosesExactlyTheSingleScatterEnergy) {
  // A convex white-metal cube under a uniform environment L: a bounce that
  // stays above the surface escapes, one that the lobe sends below is
  // absorbed, so pixel = L·E(μ), E the shared BRDF's directional albedo at
  // the pixel's view angle (quadrature above): the cube loses 1 − E, the
  // energy single-scattering microfacet models leave out. Bound: the mean
  // over the cube's pixels within 4 standard errors + 2e-4 for the quadrature.
  const float env = 0.8f;
  for (const float roughness : {0.5f, 1.0f}) {
    Scene scene;
    scene.camera = camera({2.5f, 2, 4}, {0, 0, 0}, 20, 20);  // three faces, view angles 0°…70°
    scene.environment.radiance = glm::vec3(env);
    add_mesh(scene, make_box(glm::vec3(1.5f)), add_material(scene, metallic_roughness(glm::vec3(1.0f), 1.0f, roughness)),
             "cube");
    const Image image = render_with(scene, "pathtrace", {{"spp", 64}}).image;
    double want = 0, got = 0, var = 0;
    int pixels = 0;
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 20; ++x) {
        if (value(image, x, y, "objectid") != 1.0f) continue;
        const double mu = -glm::dot(normal_of(image, x, y), pixel_direction(scene.camera, x, y));
        want += env * directional_albedo(1.0f, 1.0f, roughness, mu);
        got += grey(beauty(image, x, y));
        var += value(image, x, y, "variance");
        ++pixels;
      }
    ASSERT_GT(pixels, 80);
    want /= pixels, got /= pixels;
    const double se = std::sqrt(var) / pixels;
    EXPECT_LT(want, 0.95 * env) << "the lobe loses energy: the test has something to find";
    EXPECT_NEAR(got, want, 4 * se + 2e-4) << "roughness " << roughness;
    RecordProperty("furnace_" + std::to_string(roughness),
                   std::to_string(got) + " vs " + std::to_string(want) + " (se " + std::to_string(se) + ")");
  }
}

TEST(PathTracerMetallicRoughness, SmoothMetalIsAMirrorWeightedBySchlick) {
  // Roughness 0: the specular lobe is a mirror, so under a uniform L a metal
  // of base colour b reflects exactly L·F(μ), F = b + (1 − b)(1 − μ)⁵, with no
  // noise (one path per sample, all of equal weight). Bound: 1e-4 relative.
  const float env = 0.5f, base = 0.4f;
  Scene scene;
  scene.camera = camera({0, 2, 3}, {0, 0, 0}, 16, 12);
  scene.environment.radiance = glm::vec3(env);
  add_mesh(scene, ground({0, 0, 0}, 20), add_material(scene, metallic_roughness(glm::vec3(base), 1.0f, 0.0f)), "floor");
  const Image image = render_with(scene, "pathtrace", {{"spp", 4}}).image;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x) {
      const double mu = -pixel_direction(scene.camera, x, y).y;
      const double want = env * (base + (1 - base) * std::pow(1 - mu, 5.0));
      EXPECT_NEAR(grey(beauty(image, x, y)), want, 1e-4 * want) << x << ", " << y;
    }
}

TEST(WhittedMetallicRoughness, PlaneIsTheRasterizersFormulaExactly) {
  // The rasterizer shades a metallic-roughness point by
  // metallic_roughness_direct(…, centre sample, visibility) +
  // metallic_roughness_ambient(…, table(n·wo, roughness), L, L) under a
  // constant environment L; with a hard, unoccluded light and aa = 1 the ray
  // tracer gives the same per pixel. Bound: 1e-5 relative (float rounding).
  Scene scene;
  scene.camera = camera({0, 2, 3}, {0, 0, 0}, 16, 12);
  scene.environment.radiance = {0.2f, 0.25f, 0.3f};
  const Material m = metallic_roughness({0.9f, 0.6f, 0.3f}, 0.7f, 0.35f);
  add_mesh(scene, ground({0, 0, 0}, 20), add_material(scene, m), "floor");
  scene.lights.push_back(directional("sun", {0.2f, -1, 0.9f}, glm::vec3(3)));  // its highlight is in view
  const Image image = render_with(scene, "raytrace", {}).image;
  const shading::LightParams light = shading::light_params(scene.lights[0]);
  double peak = 0;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x) {
      const glm::vec3 d = pixel_direction(scene.camera, x, y);
      const glm::vec3 p = scene.camera.position + (scene.camera.position.y / -d.y) * d, n(0, 1, 0);
      const glm::vec3 dfg = shading::DfgTable::get().lookup(-d.y, m.roughness);
      const glm::vec3 want =
          shading::metallic_roughness_ambient(m.albedo, m.metallic, dfg, scene.environment.radiance,
                                              scene.environment.radiance) +
          shading::metallic_roughness_direct(m.albedo, m.metallic, m.roughness, n, -d, shading::sample_light(light, p),
                                             1.0f);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(beauty(image, x, y)[k], want[k], 1e-5f * want[k]) << x << ", " << y;
      EXPECT_EQ(value(image, x, y, "albedo.R"), m.albedo.x) << "the albedo channel is the base colour";
      peak = std::max(peak, grey(want));
    }
  EXPECT_GT(peak, 1.0);  // the highlight is in the image, so the lobe is tested
}

TEST(PathTracerMetallicRoughness, DirectLightMatchesWhittedUnderAnAreaLight) {
  // NEE + BSDF sampling with MIS (pathtrace, max_depth 1) and NEE alone
  // (Whitted's area-light estimate with the shared BRDF) estimate the same
  // direct light, for a glossy dielectric and a rough metal. Bound: the mean
  // per-pixel difference within 3 of its standard errors.
  for (const char* material : {R"({"type": "metallic_roughness", "base_color": [0.5, 0.5, 0.5], "metallic": 0, "roughness": 0.3})",
                               R"({"type": "metallic_roughness", "base_color": [0.9, 0.9, 0.9], "metallic": 1, "roughness": 0.5})"}) {
    const ObjectDifference d = direct_light_path_against_whitted(nlohmann::json::parse(material));
    ASSERT_GT(d.pixels, 200);
    EXPECT_GT(d.reference_peak, 3 * d.reference_mean) << material << ": the highlight is in view";
    EXPECT_NEAR(d.mean, 0.0, 3 * d.se) << material;
    RecordProperty(std::string("area_difference_metallic_") + (std::string(material).find("\"metallic\": 1") != std::string::npos ? "1" : "0"),
                   std::to_string(d.mean) + " (se " + std::to_string(d.se) + ", mean " + std::to_string(d.reference_mean) + ")");
  }
}

}  // namespace
}  // namespace duo::test
