// The shared shading formulas (common/shading/shading.glsl) against hand-derived values.
#include <gtest/gtest.h>

#include "common/shading/shading.h"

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

}  // namespace
}  // namespace duo::shading
