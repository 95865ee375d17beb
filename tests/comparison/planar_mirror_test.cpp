// Planar stencil reflections (reflection.technique=planar) against the ray
// tracer's reflection.R/G/B on a mirror quad with coloured boxes in front of
// it, under a constant environment and a directional light: no shadow falls
// on anything the mirror shows (reflections are unshadowed: a point light
// between the boxes and the mirror lights the sides the mirror sees), so
// away from outlines both backends evaluate the same formulas at the same points.
#include <cmath>
#include <cstdio>
#include <memory>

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

// A textured metallic-roughness panel before the mirror (an 8 × 8 base-colour
// and metallic-roughness map, magnified in the reflection): the forward pass
// applies the maps and the metallic-roughness BRDF as the G-buffer and
// Whitted do, with the DFG table's ambient of the environment's mean (what
// Whitted's metallic-roughness ambient is). Bounds: the base colour's of
// tests/comparison/textures_test.cpp (GL's fixed-point filter weights on
// llvmpipe), 1e-2 largest and 2e-3 RMSE over the mirror's interior (steps
// between texels kept); measured 2.5e-4 largest, 2.0e-5 RMSE over 1894 px, of
// which the panel changes 391 (the bound: 300).
TEST(PlanarMirror, TexturedMetallicRoughnessReflectsAsWhittedShadesIt) {
  const Scene bare = mirror_quad_scene();
  Scene scene = bare;
  auto image = std::make_shared<TextureImage>();
  image->width = image->height = 8;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      image->rgba.insert(image->rgba.end(), {std::uint8_t(40 + 25 * x), std::uint8_t(60 + 20 * y),
                                             std::uint8_t(200 - 10 * (x + y)), 255});
  Material panel = test::metallic_roughness({0.9f, 0.8f, 0.7f}, 0.5f, 0.6f);
  panel.base_color_map.image = image;
  panel.metallic_roughness_map.image = image;
  // Between the boxes and the mirror, facing it (−z), lit by the bulb in front of it.
  test::add_mesh(scene, make_quad({glm::vec3(0.6f, -0.9f, -0.6f), {-0.6f, -0.9f, -0.6f}, {-0.6f, 0.1f, -0.6f},
                                   {0.6f, 0.1f, -0.6f}}),
                 test::add_material(scene, panel), "panel");
  const RenderResult reference = test::render_raytrace(scene);
  const RenderResult planar = test::render_raster(scene, {{"reflection.technique", "planar"}});
  // Steps of up to 35 % between neighbours kept (the texels'), outlines left out.
  const test::ReflectionError interior = test::reflection_error(reference.image, planar.image, 1.0f, 1, 0.35f);
  std::printf("textured panel in the mirror: interior %zu px max %.3g RMSE %.3g\n", interior.pixels,
              interior.max_abs, interior.rmse);
  ASSERT_GT(interior.pixels, 500u);
  EXPECT_LT(interior.max_abs, 1e-2);
  EXPECT_LT(interior.rmse, 2e-3);
  // The panel is what the mirror shows there: its reflection differs from the bare scene's.
  const Image without = test::render_raster(bare, {{"reflection.technique", "planar"}}).image;
  const int rr = without.channel("reflection.R"), id = without.channel("objectid");
  int shown = 0;
  for (int y = 0; y < without.height(); ++y)
    for (int x = 0; x < without.width(); ++x)
      shown += without.at(x, y, id) == 1.0f && std::abs(planar.image.at(x, y, rr) - without.at(x, y, rr)) > 0.05f;
  std::printf("mirror pixels the panel changes: %d\n", shown);
  EXPECT_GT(shown, 300);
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

// mirror-room: the mirror floor's planar reflection holds the mirror sphere,
// shaded as engines shade a mirror inside a single-bounce reflection: the
// environment along its reflected ray (reflection_forward_fs.glsl). That is
// the ray tracer's image at raytrace.max_depth=1 (past its last bounce a
// mirror shows the same). Judged on the floor pixels whose reflected primary
// ray surely meets the sphere (its closest approach to the centre under 0.95
// of the radius: the tessellated sphere lies within 0.1 % of it), from both
// images' reflection.R/G/B. Bound: RMSE 1 % of the mean reflected radiance
// there, the sphere's interpolated normals evaluated at the same reflected
// points (measured when written: 2.1e-4 of it). Before, mirrors were left out
// of the reflected view and these pixels showed the wall behind the sphere.
TEST(PlanarMirror, TheMirrorFloorsReflectionHoldsTheMirrorSphere) {
  const Scene scene = test::bundled_scene("mirror-room");
  const RenderResult reference = test::render_raytrace(scene, {{"raytrace.max_depth", 1}});
  const RenderResult planar = test::render_raster(scene, {{"reflection.technique", "planar"}});
  const glm::dvec3 centre(1.2, 1.5, -0.5);
  constexpr double kRadius = 1.2;
  const Image& ref = reference.image;
  const Image& test = planar.image;
  const int id = ref.channel("objectid"), rr = ref.channel("reflection.R"), tr = test.channel("reflection.R");
  int pixels = 0;
  double squared = 0.0, sum = 0.0;
  for (int y = 0; y < ref.height(); ++y)
    for (int x = 0; x < ref.width(); ++x) {
      if (ref.at(x, y, id) != 1.0f || test.at(x, y, test.channel("objectid")) != 1.0f) continue;  // the floor
      const glm::dvec3 o(scene.camera.position);
      const glm::dvec3 d(primary_ray_direction(scene.camera, float(x) + 0.5f, float(y) + 0.5f));
      const glm::dvec3 p = o + d * (-o.y / d.y);
      const glm::dvec3 r = glm::normalize(glm::dvec3(d.x, -d.y, d.z));
      const double along = glm::dot(centre - p, r);
      if (!(along > 0.0) || glm::length(p + along * r - centre) > 0.95 * kRadius) continue;
      ++pixels;
      for (int c = 0; c < 3; ++c) {
        const double e = double(test.at(x, y, tr + c)) - double(ref.at(x, y, rr + c));
        squared += e * e;
        sum += ref.at(x, y, rr + c);
      }
    }
  ASSERT_GT(pixels, 1000);
  const double rmse = std::sqrt(squared / (3.0 * pixels)), mean = sum / (3.0 * pixels);
  std::printf("mirror-room: the sphere in the floor's planar reflection, %d px: RMSE %.3g of mean %.3g\n", pixels,
              rmse, mean);
  EXPECT_LT(rmse, 0.01 * mean);
}

}  // namespace
}  // namespace duo
