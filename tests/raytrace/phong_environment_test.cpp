// Phong materials in the Whitted and path-tracing integrators, and the path
// tracer's importance-sampled equirect environment: against deterministic
// quadratures of the shared phong_brdf, the rasterizer's formula, each other,
// and BSDF-only references. Small images and few spp: the file runs in about a
// second on two cores (Release).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/environment.h"
#include "common/scene/scene_loader.h"
#include "common/shading/shading.h"
#include "raytrace/bsdf.h"
#include "raytrace/environment_light.h"
#include "raytrace/raytrace_renderer.h"
#include "tests/support/scene_builders.h"
#include "test_scene.h"

namespace duo::test {
namespace {

double grey(glm::vec3 v) { return (double(v.x) + v.y + v.z) / 3.0; }

// The mean grey beauty over the pixels that see object `id`, and its standard
// error from the path tracer's variance channel (the variance of each pixel's
// mean): se = √(Σ var)/n.
struct PixelMean {
  double mean = 0, se = 0;
  int pixels = 0;
};
PixelMean pixel_mean(const Image& image, float id) {
  PixelMean m;
  double var = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (value(image, x, y, "objectid") == id) {
        m.mean += grey(beauty(image, x, y));
        var += value(image, x, y, "variance");
        ++m.pixels;
      }
  m.mean /= m.pixels;
  m.se = std::sqrt(var) / m.pixels;
  return m;
}

// Directional albedo ∫ f(wi, wo) cos θi dωi of phong_brdf (grey parameters) by
// the midpoint rule over 256 × 512 (θ, φ) cells of the hemisphere about n = +z,
// in double. The lobe (exponent ≤ 32) is ≳ 0.3 rad wide in wi; the cells are
// 0.006 × 0.012 rad, so the rule's error is far below the Monte Carlo bounds.
// The midpoint rule for ∫ f(wi) dω over nt × np (θ, φ) cells of the hemisphere about +z, in double.
template <class F>
double hemisphere_integral(int nt, int np, F f) {
  double sum = 0;
  for (int i = 0; i < nt; ++i) {
    const double theta = (i + 0.5) * (M_PI / 2) / nt;
    for (int j = 0; j < np; ++j) {
      const double phi = (j + 0.5) * 2 * M_PI / np;
      const glm::vec3 wi(float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)),
                         float(std::cos(theta)));
      sum += f(wi) * std::sin(theta);
    }
  }
  return sum * (M_PI / 2 / nt) * (2 * M_PI / np);
}

double directional_albedo(float albedo, float specular, float exponent, double cos_o) {
  const glm::vec3 n(0, 0, 1), wo(float(std::sqrt(std::max(0.0, 1 - cos_o * cos_o))), 0.0f, float(cos_o));
  return hemisphere_integral(256, 512, [&](glm::vec3 wi) {
    return double(shading::phong_brdf(glm::vec3(albedo), glm::vec3(specular), exponent, n, wi, wo).x) * double(wi.z);
  });
}

// --- the BSDF's sampling density -------------------------------------------------

TEST(PhongBsdf, MixturePdfIntegratesToOneLessTheLobeBelowTheHorizon) {
  // At normal incidence wi = reflect(−n, h) is above the surface iff θ_h < 45°;
  // the Blinn lobe puts P(θ_h > 45°) = cos^(e+1)(45°) of its mass beyond, so the
  // mixture pdf integrates to 1 − P_s·cos^(e+1)(π/4) over the hemisphere (this
  // checks the 1/(4 wo·h) Jacobian and the lobe's normalization). Midpoint rule
  // over 512 × 1024 cells; bound 2e-3 (the rule's error at e = 20, measured ~1e-4).
  const float e = 20.0f;
  const raytrace::Bsdf bsdf = raytrace::Bsdf::phong(phong(glm::vec3(0.3f), glm::vec3(0.6f), e));
  const double p_s = 0.6 / 0.9;  // luminance ratio (grey)
  const glm::vec3 n(0, 0, 1);
  for (const double cos_o : {1.0, 0.5}) {
    const glm::vec3 wo(float(std::sqrt(1 - cos_o * cos_o)), 0.0f, float(cos_o));
    const double sum = hemisphere_integral(512, 1024, [&](glm::vec3 wi) { return double(bsdf.pdf(n, wi, wo)); });
    RecordProperty("pdf_integral_cos_o_" + std::to_string(cos_o), std::to_string(sum));
    if (cos_o == 1.0)
      EXPECT_NEAR(sum, 1.0 - p_s * std::pow(std::cos(M_PI / 4), e + 1), 2e-3);
    else  // oblique: more of the lobe falls below; never above 1
      EXPECT_LT(sum, 1.0 + 2e-3);
  }
}

// --- phong in the Whitted integrator ---------------------------------------------

TEST(WhittedPhong, PlaneIsTheRasterizersFormulaExactly) {
  // raster/shaders/lighting_fs.glsl shades a phong point by
  // phong_direct(…, wo, centre sample, visibility) + phong_ambient(albedo,
  // specular, mean environment); with a hard, unoccluded light and aa = 1 the
  // ray tracer must give the same per pixel. Bound: 1e-5 relative (float
  // rounding of the hit point and the view direction).
  Scene scene;
  scene.camera = camera({0, 2, 3}, {0, 0, 0}, 16, 12);
  scene.environment.radiance = {0.2f, 0.25f, 0.3f};
  const Material m = phong({0.4f, 0.3f, 0.2f}, {0.5f, 0.5f, 0.5f}, 32.0f);
  add_mesh(scene, ground({0, 0, 0}, 20), add_material(scene, m), "floor");
  scene.lights.push_back(directional("sun", {0.2f, -1, 0.9f}, glm::vec3(3)));  // its highlight is in view
  const Image image = render_with(scene, "raytrace", {}).image;
  const shading::LightParams light = shading::light_params(scene.lights[0]);
  double peak = 0;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x) {
      ASSERT_EQ(value(image, x, y, "objectid"), 1.0f);
      const glm::vec3 d = pixel_direction(scene.camera, x, y);
      const glm::vec3 p = scene.camera.position + (scene.camera.position.y / -d.y) * d;
      const glm::vec3 want = shading::phong_ambient(m.albedo, m.specular, scene.environment.radiance) +
                             shading::phong_direct(m.albedo, m.specular, m.exponent, glm::vec3(0, 1, 0), -d,
                                                   shading::sample_light(light, p), 1.0f);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(beauty(image, x, y)[k], want[k], 1e-5f * want[k]) << x << ", " << y;
      EXPECT_EQ(value(image, x, y, "albedo.R"), m.albedo.x);
      peak = std::max(peak, grey(want));
    }
  EXPECT_GT(peak, 1.0);  // the highlight is in the image, so the lobe is tested
}

// --- phong in the path tracer -------------------------------------------------------

TEST(PathTracerPhong, FurnaceConvergesToTheDirectionalAlbedo) {
  // A convex phong cube under a uniform environment L: every sampled bounce that
  // stays above the surface escapes, so pixel = L·A(wo), A the directional
  // albedo of phong_brdf at the pixel's view angle (quadrature above). Bound:
  // the mean over the cube's pixels within 4 standard errors (variance channel)
  // + 1e-4 for the quadrature.
  const float albedo = 0.3f, specular = 0.6f, exponent = 20.0f, env = 0.8f;
  Scene scene;
  scene.camera = camera({2.5f, 2, 4}, {0, 0, 0}, 20, 20);  // three faces, view angles 0°…70°
  scene.environment.radiance = glm::vec3(env);
  add_mesh(scene, make_box(glm::vec3(1.5f)), add_material(scene, phong(glm::vec3(albedo), glm::vec3(specular), exponent)),
           "cube");
  const Image image = render_with(scene, "pathtrace", {{"spp", 64}}).image;
  double want = 0;
  int pixels = 0;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) {
      if (value(image, x, y, "objectid") != 1.0f) continue;
      const glm::vec3 n(value(image, x, y, "normal.X"), value(image, x, y, "normal.Y"), value(image, x, y, "normal.Z"));
      want += env * directional_albedo(albedo, specular, exponent, -glm::dot(n, pixel_direction(scene.camera, x, y)));
      ++pixels;
    }
  want /= pixels;
  const PixelMean got = pixel_mean(image, 1.0f);
  ASSERT_GT(pixels, 80);
  EXPECT_GT(got.se, 0.0);  // the lobe is sampled: there is noise to bound
  EXPECT_NEAR(got.mean, want, 4 * got.se + 1e-4);
  RecordProperty("phong_furnace", std::to_string(got.mean) + " vs " + std::to_string(want) + " (se " +
                                      std::to_string(got.se) + ")");
}

TEST(PathTracerPhong, DirectLightMatchesWhittedUnderAnAreaLight) {
  // NEE + BSDF sampling with MIS (pathtrace, max_depth 1) and NEE alone
  // (Whitted's area-light estimate with phong_brdf) estimate the same direct
  // light. The camera sees the panel's highlight on the floor. Bound: the mean
  // of the per-pixel difference within 3 of its standard errors (from the
  // differences' spread, so the image's own variation cancels).
  const ObjectDifference d = direct_light_path_against_whitted(
      {{"type", "phong"}, {"albedo", {0.3, 0.3, 0.3}}, {"specular", {0.6, 0.6, 0.6}}, {"exponent", 32}});
  ASSERT_GT(d.pixels, 200);
  EXPECT_GT(d.reference_peak, 3 * d.reference_mean);  // the highlight is in view
  EXPECT_NEAR(d.mean, 0.0, 3 * d.se);
  RecordProperty("phong_area_difference", std::to_string(d.mean) + " (se " + std::to_string(d.se) + ", mean " +
                                              std::to_string(d.reference_mean) + ")");
}

// --- the importance-sampled environment ---------------------------------------------

TEST(EnvironmentLight, PdfIntegratesToOneOverTheSphere) {
  // ∫ pdf dω = 1 over the sphere, for a dim map with a bright 2 × 2 patch,
  // turned by 30°. Midpoint rule in (θ, φ), dω = sin θ dθ dφ, on a grid aligned
  // with the texels (4 × 12 cells per texel; 30° is 64 of the 768 azimuth
  // steps), directions written from environment.h's convention (u = 0.5 looks
  // down −z, u grows towards +x; v = θ/π). Within a cell pdf·sin θ is constant,
  // so the rule is exact but for rounding: bound 1e-4.
  Environment environment = equirect_environment(
      64, 32, [](int x, int y) { return (x / 2 == 9 && y / 2 == 4) ? glm::vec3(500.0f) : glm::vec3(0.05f); }, 30.0f);
  const raytrace::EnvironmentLight light(environment);
  ASSERT_TRUE(light.active());
  double sum = 0;
  const int rows = 32 * 4, columns = 64 * 12;
  for (int i = 0; i < rows; ++i) {
    const double theta = M_PI * (i + 0.5) / rows;
    for (int j = 0; j < columns; ++j) {
      const double phi = 2 * M_PI * ((j + 0.5) / columns - 0.5);
      const glm::vec3 d(float(std::sin(theta) * std::sin(phi)), float(std::cos(theta)),
                        float(-std::sin(theta) * std::cos(phi)));
      sum += double(light.pdf(d)) * std::sin(theta);
    }
  }
  sum *= (M_PI / rows) * (2 * M_PI / columns);
  EXPECT_NEAR(sum, 1.0, 1e-4);
  RecordProperty("environment_pdf_integral", std::to_string(sum));
  // A sample's pdf is pdf(its direction), and its radiance the lookup's.
  raytrace::Rng rng(0, 0, 0, 1);
  for (int k = 0; k < 64; ++k) {
    const raytrace::EnvironmentSample s = light.sample(rng.uniform2());
    ASSERT_GT(s.pdf, 0.0f);
    EXPECT_NEAR(s.pdf, light.pdf(s.wi), 1e-3f * s.pdf);
    EXPECT_EQ(s.radiance, environment_radiance(environment, s.wi));
  }
  EXPECT_FALSE(raytrace::EnvironmentLight(Environment{}).active());  // constant: not sampled
}

Scene furnace_cube(const Material& material, Environment environment) {
  Scene scene;
  scene.camera = camera({2.5f, 2, 4}, {0, 0, 0}, 16, 16);
  scene.environment = std::move(environment);
  add_mesh(scene, make_box(glm::vec3(1.5f)), add_material(scene, material), "cube");
  return scene;
}

TEST(PathTracerEnvironment, ConstantMapRendersAsTheConstantEnvironment) {
  // An equirect map of one value L is the constant environment L, now found by
  // NEE as well as by the BSDF. Lambertian cube: the constant environment gives
  // ρL exactly (σ = 0), the map the same within 4 standard errors + 1e-5; phong
  // cube: the two renders' means within 4 combined standard errors. The
  // background is the map's lookup: L to 1e-6.
  const glm::vec3 L(0.5f, 0.7f, 0.9f);
  Environment constant;
  constant.radiance = L;
  const Environment map = equirect_environment(16, 8, [&](int, int) { return L; }, 30.0f);
  for (const Material& m : {diffuse(glm::vec3(0.6f)), phong(glm::vec3(0.3f), glm::vec3(0.6f), 20.0f)}) {
    const Image a = render_with(furnace_cube(m, constant), "pathtrace", {{"spp", 32}}).image;
    const Image b = render_with(furnace_cube(m, map), "pathtrace", {{"spp", 32}}).image;
    const PixelMean ma = pixel_mean(a, 1.0f), mb = pixel_mean(b, 1.0f);
    EXPECT_GT(mb.se, 0.0);  // the map is sampled: NEE and BSDF samples differ
    if (m.type == MaterialType::Diffuse) {
      EXPECT_NEAR(ma.mean, 0.6 * grey(L), 1e-5);
      EXPECT_NEAR(mb.mean, 0.6 * grey(L), 4 * mb.se + 1e-5);
    } else {
      EXPECT_NEAR(mb.mean, ma.mean, 4 * std::hypot(ma.se, mb.se));
    }
    RecordProperty(std::string(m.type == MaterialType::Diffuse ? "diffuse" : "phong") + "_constant_vs_map",
                   std::to_string(ma.mean) + " vs " + std::to_string(mb.mean) + " (se " + std::to_string(mb.se) + ")");
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        if (value(b, x, y, "objectid") != 0.0f) continue;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(beauty(b, x, y)[k], L[k], 1e-6f);
      }
  }
}

TEST(PathTracerEnvironment, SunPatchMatchesBsdfSamplingWithFarLessVariance) {
  // A dim map (0.05) with a 2 × 2-texel "sun" of 500 at θ ≈ 45°, turned by 30°,
  // over a Lambertian floor, direct light only (max_depth 1). The irradiance is
  // the same at every point of the floor, so all pixels estimate one value.
  // Unbiased: the importance-sampled mean (64 spp) within 3 combined standard
  // errors of a BSDF-only reference (pathtrace.env_sampling false, 4096 spp).
  // Variance: per-sample variance (variance channel × spp) at least 4× lower
  // with importance sampling.
  Scene scene;
  scene.camera = camera({0, 1, 0}, {0, 0, 0}, 8, 8, 10.0f, {0, 0, -1});
  scene.environment = equirect_environment(
      64, 32, [](int x, int y) { return (x / 2 == 9 && y / 2 == 4) ? glm::vec3(500.0f) : glm::vec3(0.05f); }, 30.0f);
  add_mesh(scene, ground({0, 0, 0}, 50.0f), add_material(scene, diffuse(glm::vec3(0.5f))), "floor");
  const int spp = 64, ref_spp = 4096;
  const Image sampled = render_with(scene, "pathtrace", {{"spp", spp}, {"pathtrace.max_depth", 1}}).image;
  const Image ref = render_with(scene, "pathtrace",
                                {{"spp", ref_spp}, {"pathtrace.max_depth", 1}, {"pathtrace.env_sampling", false}, {"seed", 3}})
                        .image;
  const PixelMean s = pixel_mean(sampled, 1.0f), r = pixel_mean(ref, 1.0f);
  ASSERT_EQ(s.pixels, 64);
  EXPECT_NEAR(s.mean, r.mean, 3 * std::hypot(s.se, r.se));
  // Per-sample variances: se² · pixels · spp.
  const double var_sampled = s.se * s.se * s.pixels * spp, var_bsdf = r.se * r.se * r.pixels * ref_spp;
  const double ratio = var_bsdf / var_sampled;
  EXPECT_GE(ratio, 4.0);
  RecordProperty("sun_means", std::to_string(s.mean) + " (se " + std::to_string(s.se) + ") vs " +
                                  std::to_string(r.mean) + " (se " + std::to_string(r.se) + ")");
  RecordProperty("sun_variance_ratio", std::to_string(ratio));
}

}  // namespace
}  // namespace duo::test
