// The renderer as a whole: determinism across thread counts, timing and device
// report, input validation, and speed on the Cornell box.
#include <iostream>

#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "raytrace/raytrace_renderer.h"
#include "tests/support/scene_builders.h"
#include "test_scene.h"

namespace duo::test {
namespace {

// Lit by one hard light: a shadow ray per point it reaches.
Scene cornell_box() {
  return spot_lit_cornell_box(load_scene(std::filesystem::path(DUO_SCENES_DIR) / "cornell-box.json"));
}

// A scene exercising every path: several lights, shadows, all three materials.
Scene busy_scene() {
  Scene scene;
  scene.camera = camera({0, 4, 8}, {0, 0.5f, 0}, 123, 77);  // sizes not multiples of the tile
  scene.environment.radiance = {0.1f, 0.1f, 0.15f};
  add_mesh(scene, ground({0, 0, 0}, 10), add_material(scene, diffuse({0.7f, 0.7f, 0.7f})), "floor");
  add_mesh(scene, translated(make_sphere(1.0f, 3), {-1.5f, 1, 0}), add_material(scene, mirror(glm::vec3(0.9f))), "ball");
  add_mesh(scene, translated(make_box(glm::vec3(1.2f)), {1.5f, 0.6f, 0}), add_material(scene, diffuse({0.8f, 0.2f, 0.1f})), "box");
  add_emitter(scene, translated(make_box({3, 0.1f, 0.5f}), {0, 3, -2}), {5, 5, 4}, "lamp");
  scene.lights.push_back(directional("sun", {0.4f, -1, -0.3f}, {2, 2, 1.8f}));
  scene.lights.push_back(spot("spot", {0, 5, 2}, {0, -1, -0.4f}, {30, 25, 20}, 15, 30));
  scene.lights.push_back(point("bulb", {-2, 2.5f, 2}, {8, 8, 10}));
  return scene;
}

TEST(Raytrace, ImageIsBitIdenticalForAnyThreadCount) {
  // Exact: every pixel is computed by one call that depends only on (x, y).
  const Scene scene = busy_scene();
  const Image one = render(scene, 1).image;
  EXPECT_TRUE(bit_identical(one, render(scene, 2).image));
  EXPECT_TRUE(bit_identical(one, render(scene, 3).image));  // more threads than cores
  EXPECT_TRUE(bit_identical(one, render(scene, 2).image));  // and again: no schedule dependence
}

TEST(Raytrace, ReportsPassesTotalAndDevice) {
  const RenderResult result = render(busy_scene(), 2);
  ASSERT_EQ(result.passes.size(), 2u);
  EXPECT_EQ(result.passes[0].name, "bvh_build");
  EXPECT_EQ(result.passes[1].name, "trace");
  EXPECT_GT(result.passes[1].ms, 0.0);
  EXPECT_GE(result.total_ms, result.passes[0].ms + result.passes[1].ms);
  EXPECT_EQ(result.device, "Embree 3.13.5, 2 threads");
  EXPECT_EQ(render(busy_scene(), 1).device, "Embree 3.13.5, 1 thread");
  EXPECT_EQ(render(busy_scene(), 5).device, "Embree 3.13.5, 5 threads");  // more than the cores, if asked
  // Rays: one primary per pixel; for every visible point at most one shadow ray
  // per hard light and raytrace.light_samples (16) for the lamp, an area light.
  const std::uint64_t primary = std::stoull(result.image.metadata.at("raytrace.primary_rays"));
  const std::uint64_t shadow = std::stoull(result.image.metadata.at("raytrace.shadow_rays"));
  EXPECT_EQ(primary, 123u * 77u);
  EXPECT_GT(shadow, 0u);
  EXPECT_LE(shadow, (3 + 16) * primary);
}

TEST(Raytrace, RejectsInconsistentInput) {
  Scene scene = busy_scene();
  scene.meshes[1].normals.pop_back();
  EXPECT_THROW(render(scene), InputError);
  scene = busy_scene();
  scene.meshes[2].triangles.push_back({0, 1, 9999});
  EXPECT_THROW(render(scene), InputError);
  scene = busy_scene();
  scene.meshes[0].material = 42;
  EXPECT_THROW(render(scene), InputError);
  scene = busy_scene();
  scene.camera.width = 0;
  EXPECT_THROW(render(scene), InputError);
  Settings settings;
  EXPECT_THROW(raytrace::render(busy_scene(), settings, {.threads = -1}), InputError);
}

TEST(Raytrace, EmptyMeshIsSkipped) {
  Scene scene = busy_scene();
  const Image before = render(scene).image;
  TriangleMesh empty;
  add_mesh(scene, empty, 0, "empty");
  // The object ids after it keep their meaning; here nothing is after it, and the image is unchanged.
  EXPECT_TRUE(bit_identical(before, render(scene).image));
}

TEST(Raytrace, CornellBoxCountsTheRaysItTraces) {
  // Speed is measured by benchmarks, not here; this checks the ray counts that
  // the Mrays/s figures are computed from: one primary ray per pixel, and a
  // shadow ray for every visible point the light can reach, so at least one for
  // each lit pixel and at most one for each pixel that sees geometry.
  const Scene scene = cornell_box();
  ASSERT_EQ(scene.camera.width, 512);
  ASSERT_EQ(scene.lights.size(), 1u);
  const RenderResult result = render(scene);
  int hits = 0, lit = 0;
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      hits += value(result.image, x, y, "objectid") != 0.0f;
      lit += value(result.image, x, y, "visibility." + scene.lights[0].name) == 1.0f;
    }
  const long long shadow_rays = std::stoll(result.image.metadata.at("raytrace.shadow_rays"));
  EXPECT_EQ(std::stoll(result.image.metadata.at("raytrace.primary_rays")), 512 * 512);
  EXPECT_GE(shadow_rays, lit);
  EXPECT_LE(shadow_rays, hits);
  // Something was drawn: the camera looks into the closed box, much of it lit.
  EXPECT_GT(hits, 512 * 512 * 3 / 4);
  EXPECT_GT(lit, 512 * 512 / 3);  // the 65° cone leaves the ceiling and the wall tops unlit
}

}  // namespace
}  // namespace duo::test
