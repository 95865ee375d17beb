// The path tracer's importance-sampled procedural sky (raytrace/environment_light.h):
// the tabulated density against quadratures (it integrates to 1 and follows the
// sky's luminance), sample() against pdf(), an importance-sampled irradiance
// against a brute-force quadrature of the same integral, and the variance it
// saves a path-traced floor under the sky. Runs in about a second on two cores
// (Release), most of it building tables (~25 ms each) and quadratures.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/environment.h"
#include "raytrace/environment_light.h"
#include "raytrace/sampling/rng.h"
#include "raytrace/sampling/sampling.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scene.h"

namespace duo::test {
namespace {

using raytrace::kSkyHeight;
using raytrace::kSkyWidth;

Environment sky(glm::vec3 sun) {
  Environment e;
  e.type = EnvironmentType::Sky;
  e.sun_direction = glm::normalize(sun);
  return e;
}

// Suns the tests try: 35° up at an azimuth off the grid's axes, at the zenith
// (the grid's pole, the default sun_direction), and 5° below the horizon (the
// smoothstep cuts most of its glow).
const glm::vec3 kSunHigh(0.45f, 0.57f, -0.69f), kSunZenith(0, 1, 0), kSunLow(0.6f, -0.087f, 0.8f);

double lum(glm::vec3 v) { return double(raytrace::luminance(v)); }

// The direction of (θ, φ) in environment.h's convention (u = 0.5 + φ/2π looks
// down −z at φ = 0 and grows towards +x; v = θ/π from +y).
glm::vec3 direction(double theta, double phi) {
  return {float(std::sin(theta) * std::sin(phi)), float(std::cos(theta)), float(-std::sin(theta) * std::cos(phi))};
}

// The midpoint rule for ∫ f(ω) dω over θ in [0, θmax] (about +y) with nt × np
// (θ, φ) cells, in double.
template <class F>
double sphere_integral(double theta_max, int nt, int np, F f) {
  double sum = 0;
  for (int i = 0; i < nt; ++i) {
    const double theta = (i + 0.5) * theta_max / nt;
    double row = 0;
    for (int j = 0; j < np; ++j) row += f(direction(theta, (j + 0.5) * 2 * M_PI / np));
    sum += row * std::sin(theta);
  }
  return sum * (theta_max / nt) * (2 * M_PI / np);
}
// Steps of 0.0031 rad in θ (and in φ at the horizon): 7 per σ of the sun's
// exp(−1000γ²) (σ = 0.022 rad), where the midpoint rule of a Gaussian is all
// but exact; E agrees with a 4× finer rule's to 1e-4 relative (measured here:
// 1.234643 vs 1.234641, and 1.433134 vs 1.433018 for the zenith sun), far
// below the Monte Carlo bounds it is compared with.
constexpr int kQuadratureRows = 500, kQuadratureColumns = 2000;

// ∫ f(L(ω)) dω over the sphere and E = ∫ f(L(ω)) max(0, ω.y) dω over the upper
// hemisphere, for a scalar f of the RGB radiance.
template <class F>
double sky_total(const Environment& e, F f) {
  return sphere_integral(M_PI, 2 * kQuadratureRows, kQuadratureColumns,
                         [&](glm::vec3 d) { return f(environment_radiance(e, d)); });
}
template <class F>
double sky_irradiance(const Environment& e, F f) {
  return sphere_integral(M_PI / 2, kQuadratureRows, kQuadratureColumns,
                         [&](glm::vec3 d) { return f(environment_radiance(e, d)) * d.y; });
}

double grey(glm::vec3 v) { return (double(v.x) + v.y + v.z) / 3.0; }

// The centre of the table's cell (i, j), whose pdf·sin θ is that cell's alone.
glm::vec3 cell_centre(int i, int j) {
  return direction(M_PI * (j + 0.5) / kSkyHeight, 2 * M_PI * ((i + 0.5) / kSkyWidth - 0.5));
}

// The sky is sampled at its table's full resolution, the constant is not. (The
// table's build time is measured by micro_bench's BM_SkySamplingTableBuild,
// not here: speed is not a unit test's to judge.)
TEST(SkySampling, IsActiveForTheSkyAtItsTableResolution) {
  EXPECT_FALSE(raytrace::EnvironmentLight(Environment{}).active());
  const raytrace::EnvironmentLight light(sky(kSunHigh));
  EXPECT_TRUE(light.active());
  EXPECT_NE(light.to_string().find("sky 1024x512"), std::string::npos) << light.to_string();
}

TEST(SkySampling, PdfIntegratesToOneOverTheSphere) {
  // ∫ pdf dω = 1, with dω = sin θ dθ dφ, by one point per cell of the table
  // at (0.3, 0.7) of its width and height (so neither its centre nor an edge):
  // within a cell pdf·sin θ is constant (p(u, v)/2π²), so the rule is exact but
  // for float rounding, and checks pdf()'s conversion from (u, v). Bound 1e-4
  // (measured here: 1 − 1e-7 for all three suns). And the least pdf of those
  // 512K directions is > 0 (measured here: 0.024 /sr; the floor alone would
  // give kSkyFloor/4π = 8e-5).
  for (const glm::vec3 sun : {kSunHigh, kSunZenith, kSunLow}) {
    const Environment e = sky(sun);
    const raytrace::EnvironmentLight light(e);
    ASSERT_TRUE(light.active());
    const int rows = kSkyHeight, columns = kSkyWidth;
    double sum = 0;
    float least = 1e30f;
    for (int i = 0; i < rows; ++i) {
      const double theta = M_PI * (i + 0.7) / rows;
      double row = 0;
      for (int j = 0; j < columns; ++j) {
        const float p = light.pdf(direction(theta, 2 * M_PI * ((j + 0.3) / columns - 0.5)));
        least = std::min(least, p);
        row += double(p);
      }
      sum += row * std::sin(theta);
    }
    sum *= (M_PI / rows) * (2 * M_PI / columns);
    EXPECT_NEAR(sum, 1.0, 1e-4);
    EXPECT_GT(least, 0.0f);  // the sky is > 0 everywhere, so must the density be
    RecordProperty("sky_pdf_integral", std::to_string(sum));
  }
}

TEST(SkySampling, PdfFollowsTheSkysLuminance) {
  // The table's purpose: pdf(ω) ≈ lum L(ω) / ∫ lum L dω (∫ by this file's own
  // quadrature, independent of the code under test). The ratio r = pdf·∫lum / lum: at the
  // centre of the sun's cell and of a cell in the first and the last row within
  // 2% (the cell mean against its centre value; measured here: 0.993–1.000),
  // and at 2000 uniform directions the 5–95% range within [0.95, 1.05] (a
  // cell's flat density against the sky's slope across it; measured here:
  // 0.994–1.006) and every r within [0.7, 1.4] (the worst on the sun's steep
  // flank; measured here: 0.80–1.09).
  for (const glm::vec3 sun : {kSunHigh, kSunZenith, kSunLow}) {
    const Environment e = sky(sun);
    const raytrace::EnvironmentLight light(e);
    const double total = sky_total(e, lum);
    auto ratio = [&](glm::vec3 d) { return double(light.pdf(d)) * total / lum(environment_radiance(e, d)); };
    const glm::vec2 sun_uv = direction_to_uv(e.sun_direction);
    const int si = std::min(int(sun_uv.x * kSkyWidth), kSkyWidth - 1), sj = std::min(int(sun_uv.y * kSkyHeight), kSkyHeight - 1);
    const double at_sun = ratio(cell_centre(si, sj)), at_zenith = ratio(cell_centre(100, 0)),
                 at_nadir = ratio(cell_centre(700, kSkyHeight - 1));
    raytrace::Rng rng(1, 2, 3, 4);
    std::vector<double> r;
    for (int k = 0; k < 2000; ++k) {
      const glm::vec2 u = rng.uniform2();
      const double z = 1 - 2 * double(u.x), s = std::sqrt(std::max(0.0, 1 - z * z)), phi = 2 * M_PI * u.y;
      r.push_back(ratio(glm::vec3(float(s * std::cos(phi)), float(z), float(s * std::sin(phi)))));
    }
    std::sort(r.begin(), r.end());
    RecordProperty("sky_pdf_over_luminance", "sun " + std::to_string(at_sun) + ", rows 0 and last " +
                                                 std::to_string(at_zenith) + " " + std::to_string(at_nadir) +
                                                 ", 5-95% " + std::to_string(r[100]) + ".." + std::to_string(r[1899]) +
                                                 ", all " + std::to_string(r.front()) + ".." + std::to_string(r.back()));
    EXPECT_NEAR(at_sun, 1.0, 0.02);
    EXPECT_NEAR(at_zenith, 1.0, 0.02);
    EXPECT_NEAR(at_nadir, 1.0, 0.02);
    EXPECT_GT(r[100], 0.95);
    EXPECT_LT(r[1899], 1.05);
    EXPECT_GT(r.front(), 0.7);
    EXPECT_LT(r.back(), 1.4);
  }
}

TEST(SkySampling, SampleAgreesWithPdf) {
  // For 20000 u per sun: pdf(sample(u).wi) == sample(u).pdf within 1e-3
  // relative (the direction's round trip through (u, v) in float; measured
  // here: ≤ 6e-4, most ≤ 3e-7), but for a point that float rounding puts onto
  // a cell edge, whose density is either neighbour's: those must lie within
  // 1e-3 cells of an edge, and be rare (measured here: none; with a 4 × 4
  // table, 1 of 60000). The sample's radiance is the sky's.
  int on_edges = 0;
  for (const glm::vec3 sun : {kSunHigh, kSunZenith, kSunLow}) {
    const Environment e = sky(sun);
    const raytrace::EnvironmentLight light(e);
    raytrace::Rng rng(7, 0, 0, 1);
    double worst = 0;
    for (int k = 0; k < 20000; ++k) {
      const raytrace::EnvironmentSample s = light.sample(rng.uniform2());
      ASSERT_GT(s.pdf, 0.0f);
      ASSERT_NEAR(glm::length(s.wi), 1.0f, 1e-6f);
      EXPECT_EQ(s.radiance, environment_radiance(e, s.wi));
      const float p = light.pdf(s.wi);
      if (std::abs(p - s.pdf) <= 1e-3f * s.pdf) {
        worst = std::max(worst, std::abs(double(p) - s.pdf) / s.pdf);
        continue;
      }
      // (u, v) in cells; v from atan2, precise near the poles.
      const double x = direction_to_uv(s.wi).x * kSkyWidth;
      const double y = std::atan2(std::hypot(double(s.wi.x), double(s.wi.z)), double(s.wi.y)) / M_PI * kSkyHeight;
      const double to_edge = std::min(std::abs(x - std::round(x)), std::abs(y - std::round(y)));
      EXPECT_LT(to_edge, 1e-3) << "sample " << k << ": pdf " << s.pdf << " vs " << p;
      ++on_edges;
    }
    RecordProperty("sky_sample_pdf_worst_relative_difference", std::to_string(worst));
  }
  EXPECT_LE(on_edges, 6);  // 1e-4 of the samples
  RecordProperty("sky_samples_on_cell_edges", std::to_string(on_edges) + " of 60000");
}

TEST(SkySampling, ImportanceSampledIrradianceMatchesQuadrature) {
  // The irradiance (luminance) on an upward surface, E = ∫ lum L(ω) max(0, ω.y)
  // dω, by N = 65536 importance samples, Σ lum L·max(0, ω.y)/pdf / N, within 3
  // standard errors of the quadrature (measured here: sun 35° up 1.2395 ±
  // 0.0055 vs 1.2346, +0.9 se; zenith sun 1.4393 ± 0.0065 vs 1.4331, +0.95
  // se). The per-sample variance against cosine-weighted sampling's (the
  // diffuse BSDF's, N samples too): at least 2× lower (measured here: 2.7×,
  // sun 35° up; 5.1×, zenith). The sun is only ~7% of E at 35°, but most of
  // cosine sampling's variance; the importance samples pay instead for the
  // lower hemisphere they also draw (their density follows L, not L·cos).
  for (const glm::vec3 sun : {kSunHigh, kSunZenith}) {
    const Environment e = sky(sun);
    const raytrace::EnvironmentLight light(e);
    const double want = sky_irradiance(e, lum);
    const int n = 65536;
    raytrace::Rng rng(11, 0, 0, 1);
    double sum = 0, sum2 = 0, cos_sum = 0, cos_sum2 = 0;
    for (int k = 0; k < n; ++k) {
      const raytrace::EnvironmentSample s = light.sample(rng.uniform2());
      const double x = s.pdf > 0 ? lum(s.radiance) * std::max(0.0f, s.wi.y) / s.pdf : 0.0;
      sum += x, sum2 += x * x;
      const glm::vec3 c = raytrace::cosine_hemisphere(rng.uniform2());  // about +z
      const double y = lum(environment_radiance(e, glm::vec3(c.x, c.z, c.y))) * M_PI;  // L cos / (cos/π), about +y
      cos_sum += y, cos_sum2 += y * y;
    }
    const double mean = sum / n, var = sum2 / n - mean * mean, se = std::sqrt(var / n);
    const double cos_mean = cos_sum / n, cos_var = cos_sum2 / n - cos_mean * cos_mean;
    EXPECT_NEAR(mean, want, 3 * se);
    EXPECT_GT(cos_var / var, 2.0);
    RecordProperty("sky_irradiance", std::to_string(mean) + " (se " + std::to_string(se) + ") vs quadrature " +
                                         std::to_string(want));
    RecordProperty("sky_irradiance_variance_ratio_vs_cosine", std::to_string(cos_var / var));
  }
}

TEST(SkySampling, PathTracedFloorHasFarLessVarianceWithSkyNee) {
  // A Lambertian floor (ρ = 0.5) under the sky, sun 35° up, seen from straight
  // above: every pixel sees the same irradiance, and the floor only the sky, so
  // its radiance is ρ/π·E (E by quadrature, grey = (R+G+B)/3). The path tracer
  // with sky NEE (the default) and with pathtrace.env_sampling false (BSDF
  // sampling only), 64 spp each: both means within 3 standard errors of ρ/π·E
  // (se from the variance channel; measured here: NEE 0.22762 ± 0.00155, BSDF
  // 0.23051 ± 0.00630, vs 0.22733), and the mean variance channel at least 8×
  // lower with NEE (measured here: 16.5×; the seeds are fixed, so the margin
  // is for changes to the sampling code, not for chance).
  Scene scene;
  scene.camera = camera({0, 1, 0}, {0, 0, 0}, 8, 8, 10.0f, {0, 0, -1});
  scene.environment = sky(kSunHigh);
  const float rho = 0.5f;
  add_mesh(scene, ground({0, 0, 0}, 50.0f), add_material(scene, diffuse(glm::vec3(rho))), "floor");
  const double want = rho / M_PI * sky_irradiance(scene.environment, grey);
  const int spp = 64;
  struct Stats {
    double mean = 0, se = 0, variance = 0;
  };
  auto stats = [&](const Image& image) {
    Stats s;
    int pixels = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        EXPECT_EQ(value(image, x, y, "objectid"), 1.0f);
        s.mean += grey(beauty(image, x, y));
        s.variance += value(image, x, y, "variance");
        ++pixels;
      }
    s.mean /= pixels;
    s.se = std::sqrt(s.variance) / pixels;
    s.variance /= pixels;
    return s;
  };
  const Image nee = render_with(scene, "pathtrace", {{"spp", spp}}).image;
  const Image bsdf = render_with(scene, "pathtrace", {{"spp", spp}, {"pathtrace.env_sampling", false}}).image;
  const Stats a = stats(nee), b = stats(bsdf);
  const double ratio = b.variance / a.variance;
  EXPECT_NEAR(a.mean, want, 3 * a.se);
  EXPECT_NEAR(b.mean, want, 3 * b.se);
  EXPECT_GT(ratio, 8.0);
  save_if_failed(nee, "sky_floor_nee");
  save_if_failed(bsdf, "sky_floor_bsdf");
  RecordProperty("sky_floor_means", std::to_string(a.mean) + " (se " + std::to_string(a.se) + ") and " +
                                        std::to_string(b.mean) + " (se " + std::to_string(b.se) + ") vs " +
                                        std::to_string(want));
  RecordProperty("sky_floor_variance_ratio", std::to_string(ratio));
}

}  // namespace
}  // namespace duo::test
