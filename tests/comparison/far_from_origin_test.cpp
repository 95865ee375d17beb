// Far from origin (issue 7): an acne-grazing-like scene (a floor and box
// casters under a sun 5° above the horizon, seen obliquely) translated by
// (d, d, d), d = 0, 1e4, 1e5, 1e6, and rendered by both backends. Every vertex
// and the camera are multiples of 0.5, exactly representable as floats up to
// 2^22, so the translated scenes hold exactly the same geometry: any change
// in an image comes from the renderer's arithmetic, not from the input.
//
// Measured per offset against the same renderer's untranslated image:
//   - mismatch: the fraction of pixels whose object id differs (silhouettes
//     moved) or whose sun visibility differs (shadows moved, acne);
//   - for the ray tracer, self-shadowing: sun-facing pixels shadowed where the
//     untranslated image and its 8 neighbours are lit.
// The rasterizer is rendered with raster.camera_relative=true (the default:
// the whole frame rebased to the camera, raster/raster_renderer.cpp) and
// false (world coordinates).
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/shapes.h"
#include "render_both.h"
#include "tests/support/scene_builders.h"

namespace duo {
namespace {

constexpr double kOffsets[] = {0.0, 1e4, 1e5, 1e6};

Scene far_scene(double offset) {
  const glm::vec3 d = glm::vec3(float(offset));
  Scene scene;
  scene.source = "far_from_origin";
  scene.camera = test::camera(glm::vec3(0, 6, 14) + d, d, 192, 128, 50.0f);
  test::add_mesh(scene, test::ground(d, 10.0f), test::add_material(scene, test::diffuse(glm::vec3(0.7f))), "floor");
  const std::uint32_t caster = test::add_material(scene, test::diffuse(glm::vec3(0.6f, 0.45f, 0.3f)));
  test::add_mesh(scene, test::translated(make_box(glm::vec3(2.0f)), glm::vec3(-3, 1, 1) + d), caster, "crate");
  test::add_mesh(scene, test::translated(make_box(glm::vec3(1.5f, 3.0f, 1.5f)), glm::vec3(2.5f, 1.5f, -1) + d), caster,
                 "pillar");
  test::add_mesh(scene, test::translated(make_box(glm::vec3(3.0f, 0.5f, 1.5f)), glm::vec3(1, 0.25f, 4) + d), caster,
                 "slab");
  scene.lights.push_back(test::directional("sun", {-0.86273f, -0.08716f, -0.49810f}, glm::vec3(3.0f)));
  scene.environment.radiance = glm::vec3(0.15f, 0.17f, 0.2f);
  return scene;
}

struct Difference {
  double mismatch = 0.0;     // fraction of pixels whose object id or sun visibility differs
  double id_mismatch = 0.0;  // fraction of pixels whose object id differs (primary visibility only)
  int self_shadowed = 0;     // shadowed here, lit with all 8 neighbours in the untranslated image
};

Difference difference(const Image& base, const Image& moved) {
  const int id = base.channel("objectid"), vis = base.channel("visibility.sun");
  Difference r;
  int differing = 0, id_differing = 0;
  for (int y = 0; y < base.height(); ++y)
    for (int x = 0; x < base.width(); ++x) {
      const bool differs = base.at(x, y, id) != moved.at(x, y, id) ||
                           std::abs(base.at(x, y, vis) - moved.at(x, y, vis)) > 0.5f;
      differing += differs ? 1 : 0;
      id_differing += base.at(x, y, id) != moved.at(x, y, id) ? 1 : 0;
      if (x == 0 || y == 0 || x + 1 == base.width() || y + 1 == base.height()) continue;
      bool lit = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) lit &= base.at(x + dx, y + dy, vis) > 0.5f;
      if (lit && moved.at(x, y, vis) < 0.5f && moved.at(x, y, id) == base.at(x, y, id)) ++r.self_shadowed;
    }
  r.mismatch = double(differing) / (double(base.width()) * base.height());
  r.id_mismatch = double(id_differing) / (double(base.width()) * base.height());
  return r;
}

class FarFromOrigin : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::map<int, Image> base;
    for (double offset : kOffsets) {
      const Scene scene = far_scene(offset);
      Row row{offset, {}, {}, {}, {}};
      const Image rt = test::render_raytrace(scene).image;
      const Image rt_world = test::render_raytrace(scene, {{"raytrace.camera_relative", false}}).image;
      const Image rebased = test::render_raster(scene, {{"raster.camera_relative", true}}).image;
      const Image world = test::render_raster(scene, {{"raster.camera_relative", false}}).image;
      if (offset == 0.0) {
        base.emplace(0, rt);
        base.emplace(1, rebased);
        base.emplace(2, world);
      }
      row.raytrace = difference(base.at(0), rt);
      row.raytrace_world = difference(base.at(0), rt_world);
      row.rebased = difference(base.at(1), rebased);
      row.world = difference(base.at(2), world);
      rows_.push_back(row);
    }
    std::printf("far from origin: %% of pixels whose object id or sun visibility (id only) differs from the "
                "untranslated image\n");
    std::printf("  offset | ray tracer       | rt not rebased   | raster rebased   | raster not rebased | rt self-shadowed px (not rebased)\n");
    for (const Row& r : rows_)
      std::printf("  %6.0e | %6.3f (%6.3f) | %6.3f (%6.3f) | %6.3f (%6.3f) | %6.3f (%6.3f)   | %d (%d)\n", r.offset,
                  100 * r.raytrace.mismatch, 100 * r.raytrace.id_mismatch, 100 * r.raytrace_world.mismatch,
                  100 * r.raytrace_world.id_mismatch, 100 * r.rebased.mismatch, 100 * r.rebased.id_mismatch,
                  100 * r.world.mismatch, 100 * r.world.id_mismatch, r.raytrace.self_shadowed,
                  r.raytrace_world.self_shadowed);
  }
  struct Row {
    double offset;
    Difference raytrace, raytrace_world, rebased, world;
  };
  static inline std::vector<Row> rows_;
};

// The ray tracer traces in the camera-relative frame (common/scene/translate.h)
// with origins lifted by the hit point's error bound plus Embree's
// (raytrace/ray_offset.h). The frame holds this scene's geometry exactly (every
// coordinate a multiple of 0.5, the frame's origin on a 64-unit grid), so the
// moved images equal the unmoved one. Bounds (issue 18): no self-shadowed pixel
// and no object id change at any offset; id or visibility mismatch at most
// 0.1 % up to 1e5 and 0.5 % at 1e6 (a few pixels on shadow edges). Measured: 0
// at every offset. Before (Wächter & Binder's 256 ulps of |p| in world
// coordinates): 0.61 % at 1e4, 4.1 % at 1e5, 5.2 % at 1e6.
TEST_F(FarFromOrigin, RayTracerMatchesTheUnmovedSceneAtEveryOffset) {
  for (const Row& r : rows_) {
    EXPECT_EQ(r.raytrace.self_shadowed, 0) << "offset " << r.offset;
    EXPECT_EQ(r.raytrace.id_mismatch, 0.0) << "offset " << r.offset;
    EXPECT_LE(r.raytrace.mismatch, r.offset <= 1e5 ? 0.001 : 0.005) << "offset " << r.offset;
  }
}

// What the frame buys: in world coordinates (raytrace.camera_relative=false)
// hit points are rounded to ulp(|p|) and the origins' bound grows with |p|
// (0.7 units at 1e6); under the 5° sun a vertical error δ moves a shadow edge
// by δ/tan 5° ≈ 11δ along the floor. Measured: mismatch 0.008 % at 1e4,
// 0.077 % at 1e5, 2.08 % at 1e6 (32 pixels there lit in the unmoved image
// with all their neighbours turn dark: moved shadow edges). Bound: above
// 0.5 % at 1e6, so the rebased bound above separates the two.
TEST_F(FarFromOrigin, RayTracerInWorldCoordinatesMovesShadowEdges) {
  EXPECT_GT(rows_.back().raytrace_world.mismatch, 0.005);
}

// Without rebasing, every transform cancels a translation of ~|p| against
// p·M in float, and the G-buffer stores world positions rounded to
// ulp(|p|) (7.8 mm at 1e5, 6.25 cm at 1e6) before the shadow lookup
// re-projects them. Silhouettes move by ~|p|·2⁻²⁴ per term (about half a
// pixel of this camera at 1e6), and under the 5° sun the shadow lookups turn
// to acne. Measured: object id mismatch 0.004 % at 1e4, 0.11 % at 1e5,
// 1.29 % at 1e6; id or visibility 0.008 %, 37.9 %, 33.2 %. Bounds: id above
// 0.5 % at 1e6, id or visibility above 10 % from 1e5.
TEST_F(FarFromOrigin, RasterDegradesWithoutRebasing) {
  EXPECT_GT(rows_.back().world.id_mismatch, 0.005);
  for (const Row& r : rows_) {
    if (r.offset >= 1e5) {
      EXPECT_GT(r.world.mismatch, 0.10) << "offset " << r.offset;
    }
  }
}

// Rebased (raster.camera_relative=true, raster/raster_renderer.cpp), the
// scene is translated by the camera position snapped to a 64-unit grid (this
// scene's size, 20, rounded up to a power of two, times 2) before upload.
// Every vertex and the camera here are multiples of 0.5, so the translation
// is exact, and the frame holds the untranslated scene moved by +16 (1e4),
// −32 (1e5) or 0 (1e6) units: what the GPU computes differs from offset 0 only
// by rounding at ulp(32) = 4 µm, against 7.8 mm (1e5) and 6.25 cm (1e6) in
// world coordinates. Measured: 0 at every offset, id and visibility.
// Bound: 0.1 % of pixels (a few pixels on shadow edges).
TEST_F(FarFromOrigin, RasterHoldsWithRebasing) {
  for (const Row& r : rows_) EXPECT_LE(r.rebased.mismatch, 0.001) << "offset " << r.offset;
}

}  // namespace
}  // namespace duo
