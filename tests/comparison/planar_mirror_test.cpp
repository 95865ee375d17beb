// Planar stencil reflections (reflection.technique=planar) against the ray
// tracer's reflection.R/G/B on a mirror quad with coloured boxes in front of
// it, under a constant environment and a directional light: no shadow falls
// on anything the mirror shows (reflections are unshadowed: a point light
// between the boxes and the mirror lights the sides the mirror sees), so
// away from outlines both backends evaluate the same formulas at the same points.
#include <cstdio>

#include <gtest/gtest.h>

#include "reflection_support.h"
#include "render_both.h"

namespace duo {
namespace {

Scene mirror_quad_scene() {
  Scene scene;
  const std::uint32_t glass = test::add_material(scene, test::mirror({0.9f, 0.85f, 0.8f}));
  test::add_mesh(scene, make_quad({glm::vec3(-1.5f, -1, -1), {1.5f, -1, -1}, {1.5f, 1.2f, -1}, {-1.5f, 1.2f, -1}}),
                 glass, "mirror");
  const glm::vec3 colours[3] = {{0.8f, 0.2f, 0.2f}, {0.2f, 0.7f, 0.2f}, {0.2f, 0.3f, 0.8f}};
  for (int i = 0; i < 3; ++i)
    test::add_mesh(scene, test::translated(make_box(glm::vec3(0.5f)), {-0.9f + 0.9f * float(i), -0.2f + 0.3f * float(i), 0.2f}),
                   test::add_material(scene, test::diffuse(colours[i])), "box" + std::to_string(i));
  scene.lights.push_back(test::point("bulb", {0.2f, 1.0f, -0.5f}, glm::vec3(1.5f)));
  scene.environment.radiance = glm::vec3(0.3f, 0.35f, 0.4f);
  scene.camera = test::camera({0.3f, 1.5f, 3.0f}, {0.0f, -0.1f, -1.0f}, 96, 96, 50.0f);
  return scene;
}

// Measured (96 × 96, llvmpipe): over the mirror's 1485 interior pixels
// (2 px from its outline and from any 2 % jump in the reference's
// reflection) max |Δ| 0: the mirrored view's pixel centres are the
// reflected primary rays, so both evaluate the same formulas at the same
// points; over all 2813 mirror pixels RMSE 1.4e-6, max 2.6e-5 (outlines of
// the reflected boxes, where hit points differ by rounding). Bounds:
// interior max 1e-4 (0.03 % of the reflected values, 0.1…0.4), leaving
// room for another driver's rounding; whole mirror RMSE 0.01, which a
// reflected outline one pixel off on another rasteriser would still meet.
TEST(PlanarMirror, StencilReflectionsMatchTheRayTracerAwayFromEdges) {
  const Scene scene = mirror_quad_scene();
  const RenderResult reference = test::render_raytrace(scene);
  const RenderResult planar = test::render_raster(scene, {{"reflection.technique", "planar"}});
  const test::ReflectionError interior = test::reflection_error(reference.image, planar.image, 1.0f, 2, 0.02f);
  const test::ReflectionError all = test::reflection_error(reference.image, planar.image, 1.0f);
  std::printf("planar mirror: interior %zu px max %.3g RMSE %.3g; all %zu px RMSE %.4g max %.3g\n", interior.pixels,
              interior.max_abs, interior.rmse, all.pixels, all.rmse, all.max_abs);
  test::print_reflection_passes("planar", planar);
  ASSERT_GT(interior.pixels, 1000u);
  EXPECT_LT(interior.max_abs, 1e-4);
  EXPECT_LT(all.rmse, 0.01);
  // The beauty of a mirror pixel is its reflection, as the ray tracer's.
  const Image& image = planar.image;
  const int r = image.channel("R"), rr = image.channel("reflection.R"), id = image.channel("objectid");
  int differ = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.at(x, y, id) == 1.0f) differ += image.at(x, y, r) != image.at(x, y, rr);
  EXPECT_EQ(differ, 0);
}

// With aa=2 on both backends the reflection channel is resolved like every
// other (the 2 × 2 block's mean on the raster side, the strata's mean on the
// ray tracer's), from the same stratum centres, so the interior still agrees
// to rounding. Bounds as above; measured when written: interior 1382 px max 0,
// all 2810 px RMSE 5.3e-4 (outline pixels the two backends cover differently).
TEST(PlanarMirror, SupersampledReflectionsResolveLikeTheRayTracers) {
  const Scene scene = mirror_quad_scene();
  Settings settings;
  settings.set("aa", 2);
  const RenderResult reference = raytrace::render(scene, settings);
  const RenderResult planar = test::render_raster(scene, {{"reflection.technique", "planar"}, {"aa", 2}});
  const test::ReflectionError interior = test::reflection_error(reference.image, planar.image, 1.0f, 2, 0.02f);
  const test::ReflectionError all = test::reflection_error(reference.image, planar.image, 1.0f);
  std::printf("planar mirror aa=2: interior %zu px max %.3g; all %zu px RMSE %.4g\n", interior.pixels,
              interior.max_abs, all.pixels, all.rmse);
  ASSERT_GT(interior.pixels, 1000u);
  EXPECT_LT(interior.max_abs, 1e-4);
  EXPECT_LT(all.rmse, 0.01);
}

}  // namespace
}  // namespace duo
