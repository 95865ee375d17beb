// common/scene/environment.h: the equirect (u, v) convention, bilinear
// lookups, the sky model and the solid-angle-weighted mean.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "common/scene/environment.h"

namespace duo {
namespace {

Environment equirect(Image map, float rotation_deg = 0.0f, float scale = 1.0f) {
  Environment e;
  e.type = EnvironmentType::Equirect;
  e.equirect = std::make_shared<Image>(std::move(map));
  e.rotation_deg = rotation_deg;
  e.scale = scale;
  return e;
}

TEST(Environment, UvConventionPinsTheAxes) {
  // u = 0.5 + atan2(x, −z)/2π, v = acos(y)/π; tolerance: float trigonometry.
  auto uv = [](glm::vec3 d, float rot = 0.0f) { return direction_to_uv(glm::normalize(d), rot); };
  EXPECT_NEAR(uv({0, 0, -1}).x, 0.5f, 1e-6f);
  EXPECT_NEAR(uv({0, 0, -1}).y, 0.5f, 1e-6f);
  EXPECT_NEAR(uv({1, 0, 0}).x, 0.75f, 1e-6f);
  EXPECT_NEAR(uv({-1, 0, 0}).x, 0.25f, 1e-6f);
  EXPECT_NEAR(std::fmod(uv({0, 0, 1}).x, 1.0f), 0.0f, 1e-6f);
  EXPECT_NEAR(uv({0, 1, 0}).y, 0.0f, 1e-6f);   // straight up: row 0
  EXPECT_NEAR(uv({0, -1, 0}).y, 1.0f, 1e-6f);  // straight down: the last row
  // Turning the map by +90° about +y carries its centre column (u = 0.5, once
  // along −z) to −z turned by +90° about +y, i.e. −x.
  const glm::vec3 rotated_minus_z(-1, 0, 0);
  EXPECT_NEAR(uv(rotated_minus_z, 90.0f).x, 0.5f, 1e-5f);
}

TEST(Environment, UvAndDirectionAreInverse) {
  for (float rot : {0.0f, 37.0f, -120.0f})
    for (float u = 0.03f; u < 1.0f; u += 0.11f)
      for (float v = 0.02f; v < 1.0f; v += 0.13f) {
        const glm::vec3 d = uv_to_direction({u, v}, rot);
        EXPECT_NEAR(glm::length(d), 1.0f, 1e-5f);
        const glm::vec2 back = direction_to_uv(d, rot);
        EXPECT_NEAR(back.x, u, 1e-5f) << "rot " << rot << " v " << v;
        EXPECT_NEAR(back.y, v, 1e-5f);
      }
}

TEST(Environment, EquirectLookupIsBilinearBetweenTexelCentres) {
  Image map(4, 2, {"R", "G", "B"});
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 3; ++c) map.at(x, y, c) = float(x + 10 * y);
  const Environment e = equirect(map, 0.0f, 2.0f);
  // Texel (1, 0)'s centre: u = 1.5/4, v = 0.5/2.
  EXPECT_NEAR(environment_radiance(e, uv_to_direction({1.5f / 4, 0.25f})).x, 2.0f * 1.0f, 1e-4f);
  // Halfway between texels 1 and 2 of row 0, and halfway down to row 1 (v = 0.5).
  EXPECT_NEAR(environment_radiance(e, uv_to_direction({0.5f, 0.5f})).x, 2.0f * (1.5f + 5.0f), 1e-4f);
  // u wraps: halfway between texel 3 and texel 0 on row 0.
  EXPECT_NEAR(environment_radiance(e, uv_to_direction({0.999999f, 0.25f})).x, 2.0f * 1.5f, 1e-3f);
  // v clamps: straight up reads row 0 only (between texels 1 and 2 at u = 0.5).
  EXPECT_NEAR(environment_radiance(e, glm::vec3(0, 1, 0)).x, 2.0f * 1.5f, 1e-3f);
}

TEST(Environment, MeanIsSolidAngleWeighted) {
  Environment constant;
  constant.radiance = glm::vec3(0.3f, 0.2f, 0.1f);
  EXPECT_EQ(environment_mean_radiance(constant), constant.radiance);

  // Upper row 1, lower row 0: each row covers one hemisphere, so the mean is 0.5
  // whatever the width (a plain texel average with more rows would not be).
  Image halves(6, 2, {"R", "G", "B"});
  for (int x = 0; x < 6; ++x)
    for (int c = 0; c < 3; ++c) halves.at(x, 0, c) = 1.0f;
  EXPECT_NEAR(environment_mean_radiance(equirect(halves)).x, 0.5f, 1e-6f);
  // Four rows 1, 0, 0, 0: the top band θ ∈ [0, 45°] is (1 − cos 45°)/2 of the sphere.
  Image cap(3, 4, {"R", "G", "B"});
  for (int x = 0; x < 3; ++x) cap.at(x, 0, 0) = 1.0f;
  EXPECT_NEAR(environment_mean_radiance(equirect(cap, 0.0f, 3.0f)).x, 3.0f * (1.0f - std::sqrt(0.5f)) / 2.0f,
              1e-6f);
}

TEST(Environment, SkyIsFiniteSmoothAndBrightestAtTheSun) {
  Environment sky;
  sky.type = EnvironmentType::Sky;
  sky.sun_direction = glm::normalize(glm::vec3(0.3f, 0.6f, -0.7f));
  const glm::vec3 at_sun = environment_radiance(sky, sky.sun_direction);
  const glm::vec3 zenith = environment_radiance(sky, {0, 1, 0});
  const glm::vec3 ground = environment_radiance(sky, {0, -1, 0});
  EXPECT_GT(at_sun.x, 10.0f * zenith.x);
  EXPECT_GT(zenith.z, zenith.x);  // blue overhead
  EXPECT_LT(ground.x, zenith.x + 0.5f);
  // Continuous across the horizon: a 1e-3 step changes it by little.
  const glm::vec3 a = environment_radiance(sky, glm::normalize(glm::vec3(1, 1e-3f, 0)));
  const glm::vec3 b = environment_radiance(sky, glm::normalize(glm::vec3(1, -1e-3f, 0)));
  EXPECT_LT(glm::length(a - b), 0.01f);
  // The mean is finite, positive, and between the darkest and brightest values.
  const glm::vec3 mean = environment_mean_radiance(sky);
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(std::isfinite(mean[c]));
    EXPECT_GT(mean[c], ground[c] * 0.5f);
    EXPECT_LT(mean[c], at_sun[c]);
  }
  // The glow adds to the mean: hiding it below the horizon lowers it.
  Environment no_sun_below = sky;
  no_sun_below.sun_direction = glm::vec3(0, -1, 0);  // glow hidden by the horizon factor
  const float disc = (mean.x - environment_mean_radiance(no_sun_below).x);
  EXPECT_GT(disc, 0.0f);
}

TEST(Environment, SkyMeanCatchesAZenithSun) {
  // The sun lobe sun·exp(2000(cos γ − 1)) is 5e-4 wide in cos γ: its integral
  // is analytic, 2π(1 − e^-4000)/2000 per unit colour, and with the sun at the
  // zenith the horizon factor is 1 all over it. The rest of the sky is smooth
  // (the halo is 1/16 wide), so a plain uniform-in-cos θ quadrature gets it
  // right. Their sum within 0.2 % (a uniform grid for the whole sky was 2.6 %
  // low; measured here with the sun-axis grid: at most 0.006 %).
  Environment sky;
  sky.type = EnvironmentType::Sky;
  sky.sun_direction = glm::vec3(0, 1, 0);
  const glm::vec3 sun_colour(50.0f, 45.0f, 37.5f);  // shading.glsl's sky_radiance
  glm::dvec3 smooth(0.0);
  constexpr int kBands = 1024, kAzimuths = 256;
  for (int i = 0; i < kBands; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / kBands, r = std::sqrt(std::max(0.0, 1.0 - z * z));
    for (int j = 0; j < kAzimuths; ++j) {
      const double phi = 2.0 * M_PI * (j + 0.5) / kAzimuths;
      const glm::vec3 d(float(r * std::cos(phi)), float(z), float(r * std::sin(phi)));
      const float horizon = glm::smoothstep(-0.05f, 0.05f, d.y);
      smooth += glm::dvec3(environment_radiance(sky, d) - sun_colour * std::exp(2000.0f * (d.y - 1.0f)) * horizon);
    }
  }
  smooth /= double(kBands * kAzimuths);
  const double lobe = 2.0 * M_PI * (1.0 - std::exp(-4000.0)) / 2000.0 / (4.0 * M_PI);
  const glm::vec3 mean = environment_mean_radiance(sky);
  for (int c = 0; c < 3; ++c) {
    const double expected = smooth[c] + sun_colour[c] * lobe;
    EXPECT_NEAR(mean[c], expected, 2e-3 * expected) << c;
  }
}

}  // namespace
}  // namespace duo
