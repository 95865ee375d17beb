// Shadow maps against an exact CPU ray cast, for every light type, and the
// Cornell box's spot light with the default bias.
#include <filesystem>

#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "common/scene/shapes.h"
#include "raster/raster_renderer.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

// Silhouette band: pixels next to another object are not judged (their
// neighbourhood mixes surfaces); shadow edges get their own band of 1.5
// shadow-map texels inside compare_visibility.
constexpr int kEdgeBand = 1;

// min_occluded: judged pixels the ray cast finds in shadow. The box's shadow
// covers ~2 units² of ground, ~380 pixels at 192² once edge bands are cut.
void expect_hard_shadows(const Scene& scene, const std::string& name, int min_occluded) {
  Settings settings;
  const RenderResult r = render(scene, settings);
  test::maybe_write(r.image, name);
  const test::VisibilityComparison c = test::compare_visibility(scene, r.image, 0, kEdgeBand);
  SCOPED_TRACE(c.to_string());
  EXPECT_GT(c.compared, scene.camera.width * scene.camera.height / 3);
  // The test could pass with no shadow at all if the box cast none in view.
  EXPECT_GE(c.occluded, min_occluded);
  // Away from edges the map must agree exactly: no acne, no leaks.
  EXPECT_EQ(c.wrongly_shadowed, 0);
  EXPECT_EQ(c.wrongly_lit, 0);
  test::save_if_failed(r.image, name);
}

// Lights from the upper left (−x), so the box's shadow falls on the ground at
// +x, beside the box as the camera above sees it.
TEST(RasterShadows, DirectionalLightBoxShadowsTheGround) {
  expect_hard_shadows(test::box_over_plane(test::directional("sun", {1.0f, -1.0f, 0.2f}, glm::vec3(3.0f))),
                      "shadow_directional", 250);
}

TEST(RasterShadows, SpotLightBoxShadowsTheGround) {
  // Aimed at (0.5, 0, 0).
  expect_hard_shadows(
      test::box_over_plane(test::spot("spot", {-2.5f, 6.0f, 0.3f}, {3, -6, -0.3f}, glm::vec3(50.0f), 35.0f, 50.0f)),
      "shadow_spot", 250);
}

TEST(RasterShadows, WideSpotLightUsesACubeAndShadowsTheGround) {
  // outer_deg above kMaxSpotHalfAngleDeg: stored as a cube like a point light.
  // Aimed at (0.5, 0, 0).
  expect_hard_shadows(
      test::box_over_plane(test::spot("wide", {-2.5f, 6.0f, 0.3f}, {3, -6, -0.3f}, glm::vec3(50.0f), 60.0f, 85.0f)),
      "shadow_wide_spot", 250);
}

TEST(RasterShadows, PointLightBoxShadowsTheGround) {
  expect_hard_shadows(test::box_over_plane(test::point("bulb", {-2.5f, 5.0f, 0.3f}, glm::vec3(50.0f))),
                      "shadow_point", 250);
}

TEST(RasterShadows, PointLightBetweenSurfacesShadowsOnEveryCubeFace) {
  // A point light inside a box of six walls with a small cube next to it:
  // all six faces of the cube map receive geometry, and a face with the wrong
  // orientation would shadow the wrong wall.
  Scene scene;
  scene.source = "point_in_room";
  scene.camera = test::camera({0.0f, 0.0f, 3.9f}, {0, 0, 0}, 160, 160, 100.0f);
  TriangleMesh room = make_box(glm::vec3(8.0f));
  for (glm::vec3& n : room.normals) n = -n;  // seen from inside
  test::add_mesh(scene, std::move(room), test::add_material(scene, test::diffuse(glm::vec3(0.7f))), "room");
  for (glm::vec3 offset : {glm::vec3(1.2f, 0.3f, 0.2f), glm::vec3(-0.3f, -1.3f, 0.4f), glm::vec3(0.2f, 0.4f, -1.5f)}) {
    test::add_mesh(scene, test::translated(make_box(glm::vec3(0.6f)), offset),
                   test::add_material(scene, test::diffuse(glm::vec3(0.5f))), "cube");
  }
  scene.lights.push_back(test::point("bulb", {0, 0, 0}, glm::vec3(20.0f)));
  expect_hard_shadows(scene, "shadow_point_room", 300);
}

TEST(RasterShadows, BeautyInShadowIsAmbientOnly) {
  // A ground pixel in the box's shadow gets lambert_ambient alone: 0.8 · 0.1.
  const Scene scene = test::box_over_plane(test::directional("sun", {1.0f, -1.0f, 0.0f}, glm::vec3(3.0f)), 96);
  Settings settings;
  const RenderResult r = render(scene, settings);
  // The box (x ∈ [−0.5, 0.5], y ∈ [1, 2]) under light at 45° shadows the ground
  // at x ∈ [0.5, 2.5]; x = 1.5 is seen beside the box from the camera above,
  // whose image x runs along world +x (x = 12·tan 30° at the right edge), and
  // whose centre row is z ≈ 0.
  const float ndc_x = 1.5f / (12.0f * std::tan(glm::radians(30.0f)));
  const int x = int((ndc_x + 1.0f) * 0.5f * 96.0f);
  const int y = 48;
  ASSERT_EQ(r.image.at(x, y, r.image.channel("objectid")), 1.0f);
  EXPECT_EQ(r.image.at(x, y, r.image.channel("visibility.sun")), 0.0f);
  EXPECT_NEAR(r.image.at(x, y, 0), 0.08f, 1e-6f);
}

TEST(RasterShadows, FiveLightsEachGetTheirVisibilityChannel) {
  // Lights 0–3 share the first visibility target, light 4 the second. All come
  // from the same side, so each channel is 0 in the box's shadow and 1 far away.
  Scene scene = test::box_over_plane(test::directional("d0", {1.0f, -1.0f, 0.0f}, glm::vec3(0.5f)));
  scene.lights.push_back(test::directional("d1", {1.0f, -1.05f, 0.0f}, glm::vec3(0.5f)));
  // Aimed at (1.5, 0, 0).
  scene.lights.push_back(test::spot("s2", {-6.0f, 7.0f, 0.0f}, {7.5f, -7.0f, 0.0f}, glm::vec3(50.0f), 20.0f, 40.0f));
  scene.lights.push_back(test::point("p3", {-6.0f, 7.0f, 0.0f}, glm::vec3(50.0f)));
  scene.lights.push_back(test::point("p4", {-5.9f, 7.0f, 0.1f}, glm::vec3(50.0f)));
  Settings settings;
  const RenderResult r = render(scene, settings);
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const test::VisibilityComparison c = test::compare_visibility(scene, r.image, i, kEdgeBand);
    EXPECT_GE(c.occluded, 250) << scene.lights[i].name << ": " << c.to_string();
    EXPECT_EQ(c.wrongly_shadowed + c.wrongly_lit, 0) << scene.lights[i].name << ": " << c.to_string();
  }
}

// Speed is measured by benchmarks, not here; this checks what the frame reports.
TEST(RasterCornellBox, RendersCleanAndReportsItsPasses) {
  const Scene scene = load_scene(std::filesystem::path(DUO_SOURCE_DIR) / "scenes/cornell-box.json");
  Settings settings;
  const RenderResult r = render(scene, settings);
  test::maybe_write(r.image, "cornell_box");

  std::vector<std::string> names;
  for (const PassTime& p : r.passes) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"gbuffer", "shadow.ceiling", "lighting_setup", "lighting", "readback"}));
  for (const PassTime& p : r.passes) {
    EXPECT_GE(p.ms, 0.0) << p.name;
    EXPECT_LT(p.ms, r.total_ms) << p.name << ": a pass cannot outlast the frame";
  }
  EXPECT_NE(r.device.find("OpenGL"), std::string::npos) << r.device;

  // The default bias renders the box clean: away from shadow edges the spot's
  // visibility agrees with the ray cast on every light-facing pixel in its cone.
  const test::VisibilityComparison c = test::compare_visibility(scene, r.image, 0, kEdgeBand);
  std::printf("[cornell] visibility vs ray cast: %s\n", c.to_string().c_str());
  // Floors under what this scene gives (llvmpipe: 109166 compared, 15286
  // occluded): they catch a comparison that judges little or sees no shadow.
  EXPECT_GT(c.compared, 100000);
  EXPECT_GT(c.occluded, 5000);
  EXPECT_EQ(c.wrongly_shadowed, 0);
  EXPECT_EQ(c.wrongly_lit, 0);
  test::save_if_failed(r.image, "cornell_box");
}

}  // namespace
}  // namespace duo::raster

namespace duo::raster {
namespace {

TEST(RasterShadows, WithoutBiasTheComparisonSeesAcne) {
  // The comparison above can fail: with both polygon-offset terms at 0 the
  // ground self-shadows in patches (stored and recomputed depths tie within
  // rounding), which it must count as wrongly shadowed.
  const Scene scene = test::box_over_plane(test::directional("sun", {1.0f, -1.0f, 0.2f}, glm::vec3(3.0f)));
  Settings settings;
  settings.set("shadow.polygon_offset_factor", 0.0);
  settings.set("shadow.polygon_offset_units", 0.0);
  const RenderResult r = render(scene, settings);
  const test::VisibilityComparison c = test::compare_visibility(scene, r.image, 0, kEdgeBand);
  EXPECT_GT(c.wrongly_shadowed, c.compared / 100) << c.to_string();
}

}  // namespace
}  // namespace duo::raster
