// shadow.bias_side=caster moves casters in the shadow pass (Unity URP's
// ApplyShadowBias) instead of moving the receiver. The depth test sees the
// same offset either way; what differs is that a smooth caster moved inwards
// along its normals shrinks, so its shadow does too. Measured on a sphere's
// shadow on a floor, lit 30° off vertical.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "common/scene/shapes.h"
#include "common/util/error.h"
#include "raster/shadow/light_view.h"
#include "tests/raster/test_scenes.h"
#include "tests/support/scene_builders.h"

namespace duo::raster {
namespace {

constexpr float kRadius = 0.5f;
constexpr int kResolution = 512;

Scene sphere_over_floor() {
  Scene scene;
  scene.source = "sphere_over_floor";
  // Straight down on the shadow's centre, which the 30° light puts 1.5·tan 30°
  // = 0.87 beside the sphere: the camera sees most of the shadow.
  scene.camera = test::camera({0.87f, 5, 0}, {0.87f, 0, 0}, 256, 256, 30.0f, {0, 0, -1});
  test::add_mesh(scene, make_quad({glm::vec3(-5, 0, -5), glm::vec3(-5, 0, 5), glm::vec3(5, 0, 5), glm::vec3(5, 0, -5)}),
                 test::add_material(scene, test::diffuse(glm::vec3(0.8f))), "floor");
  test::add_mesh(scene, test::translated(make_sphere(kRadius, 5), {0, 1.5f, 0}),
                 test::add_material(scene, test::diffuse(glm::vec3(0.5f))), "ball");
  scene.lights.push_back(test::directional("sun", {std::sin(glm::radians(30.0f)), -std::cos(glm::radians(30.0f)), 0.0f},
                                           glm::vec3(3.0f)));
  return scene;
}

// Floor pixels in the sun's shadow.
int shadowed_floor_pixels(const Image& image) {
  const int id = image.channel("objectid"), visibility = image.channel("visibility.sun");
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.at(x, y, id) == 1.0f && image.at(x, y, visibility) < 0.5f) ++n;
  return n;
}

test::SettingList normal_offset(const char* side, float texels) {
  return {{"shadow.bias", "slope+normal_offset"}, {"shadow.normal_bias", texels},
          {"shadow.normal_bias_angle", "1-cos"},   {"shadow.bias_side", side},
          {"shadow.resolution", kResolution}};
}

// A caster-side normal offset of k texels moves a sphere's vertex inwards by
// k·texel·(1 − cos θ), θ from the light: at the silhouette (θ = 90°) by the
// whole k·texel, and a vertex φ past it, on the lit side, by k·texel·(1 − sin φ).
// The shadow's radius is then the largest (R − k·texel·(1 − sin φ))·cos φ, a
// little over R − k·texel. On the receiver side the floor (cos θ = cos 30°)
// moves by 0.13·k texels along its normal and the shadow keeps its size.
TEST(ShadowBiasSide, CasterSideNormalOffsetShrinksASmoothCastersShadow) {
  const Scene scene = sphere_over_floor();
  const float texel = fit_light_view(scene.lights[0], scene.bounds()).extent.x / float(kResolution);
  const float k = 0.2f * kRadius / texel;  // moves the silhouette in by a fifth of the radius
  double radius = 0.0;                     // of the shrunk shadow, in units of R
  for (double phi = 0.0; phi < 1.5; phi += 1e-4)
    radius = std::max(radius, (1.0 - 0.2 * (1.0 - std::sin(phi))) * std::cos(phi));
  const int receiver = shadowed_floor_pixels(test::render_raster(scene, normal_offset("receiver", k)).image);
  const int caster = shadowed_floor_pixels(test::render_raster(scene, normal_offset("caster", k)).image);
  const int unbiased = shadowed_floor_pixels(test::render_raster(scene, normal_offset("receiver", 0.0f)).image);
  ASSERT_GT(unbiased, 5000) << "the shadow should be large in the image";
  // Receiver side: within 2 % of the unbiased shadow (a 0.1-texel offset of
  // the floor; measured when written: 8152 and 8152 pixels).
  EXPECT_NEAR(double(receiver) / unbiased, 1.0, 0.02) << receiver << " vs " << unbiased;
  // Caster side: radius² = 0.678 of it. The bound 0.03 covers the tessellated
  // sphere's polygonal silhouette and the boundary pixels (measured when
  // written: 5612 / 8152 = 0.688), and excludes R − k·texel's 0.64.
  EXPECT_NEAR(double(caster) / unbiased, radius * radius, 0.03) << caster << " vs " << unbiased;
}

// A constant bias in world units or texels moves the caster along the
// light's rays, away from it: a floor point the sphere's bottom shades only
// just (the ray grazes it) is the same either way, so the shadow's size does
// not change, and with caster and receiver sides given the same bias the
// shadows agree to a few boundary pixels.
TEST(ShadowBiasSide, CasterAndReceiverConstantBiasGiveTheSameShadow) {
  const Scene scene = sphere_over_floor();
  auto constant = [&](const char* side) {
    return shadowed_floor_pixels(test::render_raster(scene, {{"shadow.bias", "constant"},
                                                             {"shadow.constant_bias", "2 texels"},
                                                             {"shadow.bias_side", side},
                                                             {"shadow.resolution", kResolution}})
                                     .image);
  };
  const int receiver = constant("receiver"), caster = constant("caster");
  ASSERT_GT(receiver, 5000);
  // Bound: 1 % of the area, about the shadow's rim in pixels (its perimeter
  // is ~330 px against ~8000 inside); measured when written: 8152 and 8152.
  EXPECT_NEAR(double(caster) / receiver, 1.0, 0.01) << caster << " vs " << receiver;
}

// shadow.slope_bias_clamp in texels (Unreal's preset: "7.5 texels", its
// tan θ ≤ 1) caps the slope term at that many texels of depth. On a floor lit
// 5° above the horizon (tan θ ≈ 11) a texel's own depth error is ½·tan θ ≈ 5.7
// texels: the unclamped factor 7.5 (≈ 86 texels there) leaves no acne, a cap
// of half a texel must give it back.
TEST(ShadowBiasSide, TexelSlopeClampLimitsTheSlopeTerm) {
  const Light grazing = test::directional("sun", {1.0f, -0.0875f, 0.0f}, glm::vec3(3.0f));
  const Scene scene = test::box_over_plane(grazing, 128);
  auto acne = [&](const test::SettingList& extra) {
    test::SettingList s = {{"shadow.bias", "slope"}, {"shadow.polygon_offset_factor", 7.5},
                           {"shadow.polygon_offset_units", 0.0}, {"shadow.resolution", 256}};
    s.insert(s.end(), extra.begin(), extra.end());
    const test::VisibilityComparison c = test::compare_visibility(scene, test::render_raster(scene, s).image, 0, 1, 256);
    return double(c.wrongly_shadowed) / std::max(c.compared, 1);
  };
  const double unclamped = acne({}), clamped = acne({{"shadow.slope_bias_clamp", "0.5 texels"}}),
               wide = acne({{"shadow.slope_bias_clamp", "100 texels"}});
  // Measured when written: 0, 0.36 and 0 of the compared floor pixels.
  EXPECT_LT(unclamped, 0.001);
  EXPECT_GT(clamped, 0.1) << "a half-texel cap is below the depth error of every texel at 5°";
  EXPECT_EQ(wide, unclamped) << "a cap above the slope term changes nothing";
}

// Settings that contradict each other are refused: a depth cap in world
// units, a caster-side constant bias in depth units (no distance to move a
// vertex by), a bias side with neither constant nor normal_offset in use.
TEST(ShadowBiasSide, ContradictionsAreRefused) {
  const Scene scene = sphere_over_floor();
  EXPECT_THROW(test::render_raster(scene, {{"shadow.slope_bias_clamp", "1 world"}}), InputError);
  EXPECT_THROW(test::render_raster(scene, {{"shadow.bias", "constant"}, {"shadow.constant_bias", "0.001 depth"},
                                           {"shadow.bias_side", "caster"}}),
               InputError);
  EXPECT_THROW(test::render_raster(scene, {{"shadow.bias", "slope"}, {"shadow.bias_side", "caster"}}), InputError);
}

}  // namespace
}  // namespace duo::raster
