// Cube-mapped reflections against the ray tracer's reflection.R/G/B
// (Whitted, raytrace.max_depth 8) in a closed box room with coloured walls:
// the environment never reaches a mirror there, so only reflected geometry
// can be right.
#include <cstdio>

#include <gtest/gtest.h>

#include "common/metrics/comparison.h"
#include "reflection_support.h"
#include "render_both.h"

namespace duo {
namespace {

Scene room_scene(const Material& floor) {
  Scene scene;
  test::add_room(scene, {2.0f, 1.5f, 2.0f}, floor);
  scene.lights.push_back(test::point("bulb", {0.5f, 2.0f, 0.8f}, glm::vec3(4.0f)));
  scene.environment.radiance = glm::vec3(0.1f);
  return scene;
}

// Mirror sphere (r = 0.6) at (0, 1.2, 0), 64 × 64, cube faces 128 texels.
// Measured (llvmpipe, 1547 sphere pixels): reflection RMSE environment
// 0.198 (the room is closed: the environment is never what a mirror sees),
// cube_dynamic from the sphere's centre 0.066 — what remains is the
// sphere's shadow on the floor (reflections are unshadowed), the offset
// between centre and surface (worst for the nearby floor and the bulb's
// bright spot on the ceiling) and the cube's texels. Bound: dynamic below
// half the environment's error (measured ratio 0.33).
TEST(ReflectionCube, DynamicCubeFromTheSphereBeatsTheEnvironment) {
  Scene scene = room_scene(test::diffuse(glm::vec3(0.6f)));
  TriangleMesh ball = make_sphere(0.6f, 3);
  const std::uint32_t id =
      test::add_mesh(scene, test::translated(ball, {0, 1.2f, 0}), test::add_material(scene, test::mirror(glm::vec3(0.9f))), "ball");
  scene.camera = test::camera({0.3f, 1.5f, 1.9f}, {0, 1.2f, 0}, 64, 64, 50.0f);
  const RenderResult reference = test::render_raytrace(scene);
  const RenderResult environment = test::render_raster(scene);
  const RenderResult dynamic =
      test::render_raster(scene, {{"reflection.technique", "cube_dynamic"}, {"reflection.resolution", 128}});
  const test::ReflectionError e = test::reflection_error(reference.image, environment.image, float(id));
  const test::ReflectionError d = test::reflection_error(reference.image, dynamic.image, float(id));
  std::printf("mirror sphere: %zu px, reflection RMSE environment %.4f, cube_dynamic %.4f (compare: %.4f)\n",
              e.pixels, e.rmse, d.rmse, compare_images(reference.image, dynamic.image).reflection->rmse);
  test::print_reflection_passes("environment", environment);
  test::print_reflection_passes("cube_dynamic", dynamic);
  ASSERT_GT(e.pixels, 500u);
  EXPECT_LT(d.rmse, 0.5 * e.rmse);
}

// Mirror floor of the room, one probe at its centre (on the floor), 64 × 64,
// faces 128 texels. Measured (llvmpipe, 2774 floor pixels): reflection RMSE
// uncorrected 0.118, parallax-corrected against the room (the scene bounds)
// 0.0038: the proxy box is exactly the room and nothing stands in it, so
// the correction leaves only the cube's texel filtering. Bound: corrected
// below a quarter of the uncorrected error (measured ratio 0.03).
TEST(ReflectionCube, ParallaxCorrectionBeatsPlainLookupsOnAMirrorFloor) {
  Scene scene = room_scene(test::mirror(glm::vec3(0.9f)));
  scene.camera = test::camera({0.0f, 2.6f, 1.9f}, {0, 0, -0.5f}, 64, 64, 60.0f);
  const float floor = 1.0f;  // the room's first quad
  const RenderResult reference = test::render_raytrace(scene);
  const std::vector<std::pair<std::string, nlohmann::json>> cube = {{"reflection.technique", "cube_dynamic"},
                                                                    {"reflection.resolution", 128}};
  auto corrected_settings = cube;
  corrected_settings.emplace_back("reflection.parallax", true);
  const RenderResult plain = test::render_raster(scene, cube);
  const RenderResult corrected = test::render_raster(scene, corrected_settings);
  const test::ReflectionError p = test::reflection_error(reference.image, plain.image, floor);
  const test::ReflectionError c = test::reflection_error(reference.image, corrected.image, floor);
  std::printf("mirror floor: %zu px, reflection RMSE uncorrected %.4f, parallax %.4f\n", p.pixels, p.rmse, c.rmse);
  test::print_reflection_passes("parallax", corrected);
  ASSERT_GT(p.pixels, 1000u);
  EXPECT_LT(c.rmse, 0.25 * p.rmse);
}

// mirror-room's floor with a parallax-corrected dynamic cube (its probe at the
// floor's centre): the sphere (a mirror, shaded in the capture with the
// environment along its reflected ray) and the crate are in the floor's
// reflection: leaving either out of the scene changes the floor's
// reflection.R/G/B (by more than 1 %) on many pixels. Both stand inside the
// proxy box, which the correction is exact for only on its walls, so they
// appear displaced and stretched (the crate over the red wall's reflection):
// the technique's own error, which compare measures. Measured when written
// (480 × 320): 10708 pixels for the sphere, 7052 for the crate. Bound: 1000
// each. Before, mirrors were left out of captures: 0 for the sphere.
TEST(ReflectionCube, TheParallaxCorrectedFloorReflectsTheSphereAndTheCrate) {
  const Scene scene = test::bundled_scene("mirror-room");
  const std::vector<std::pair<std::string, nlohmann::json>> parallax = {{"reflection.technique", "cube_dynamic"},
                                                                        {"reflection.parallax", true}};
  const Image with = test::render_raster(scene, parallax).image;
  for (const std::string& name : {std::string("ball"), std::string("crate")}) {
    Scene without = scene;
    for (TriangleMesh& m : without.meshes)
      if (m.name == name) m.triangles.clear();  // kept as an empty mesh: the object ids stay the same
    const Image image = test::render_raster(without, parallax).image;
    const int id = with.channel("objectid"), r = with.channel("reflection.R");
    int changed = 0;
    for (int y = 0; y < with.height(); ++y)
      for (int x = 0; x < with.width(); ++x) {
        if (with.at(x, y, id) != 1.0f || image.at(x, y, id) != 1.0f) continue;  // the floor in both
        bool differs = false;
        for (int c = 0; c < 3; ++c) {
          const float a = with.at(x, y, r + c), b = image.at(x, y, r + c);
          differs |= std::abs(a - b) > 0.01f * std::max(a, b);
        }
        changed += differs ? 1 : 0;
      }
    std::printf("mirror-room floor, parallax cube: %d pixels change without the %s\n", changed, name.c_str());
    EXPECT_GT(changed, 1000) << name;
  }
}

// The reflection error that ranks (issue 19): mean LDR-FLIP of reflection.R/G/B
// (tone-mapped, so the sun's glints in the mirrors, 22–30 pixels of radiance
// up to ~40, count as the bright pixels they are, not as squared outliers).
// On mirror-room (480 × 320, against Whitted's 8 bounces) it orders the
// techniques as their images do: planar (walls, crate and sphere in the floor)
// before the parallax-corrected cube (walls right, objects displaced) before
// the plain cube (the floor shows the sky) before the environment. RMSE puts
// the parallax cube last. Measured when written: FLIP planar 0.121,
// parallax 0.303, cube 0.536, environment 0.608; RMSE 0.173, 0.349, 0.261,
// 0.290.
TEST(ReflectionCube, ReflectionFlipRanksTheMirrorRoomTechniquesAsTheImagesShow) {
  const Scene scene = test::bundled_scene("mirror-room");
  const Image reference = test::render_raytrace(scene).image;
  using Sets = std::vector<std::pair<std::string, nlohmann::json>>;
  const std::vector<std::pair<std::string, Sets>> techniques = {
      {"planar", {{"reflection.technique", "planar"}}},
      {"parallax", {{"reflection.technique", "cube_dynamic"}, {"reflection.parallax", true}}},
      {"cube", {{"reflection.technique", "cube_dynamic"}}},
      {"environment", {{"reflection.technique", "environment"}}}};
  std::vector<double> flip, rmse;
  for (const auto& [name, sets] : techniques) {
    const ReflectionErrors e = compare_images(reference, test::render_raster(scene, sets).image).reflection.value();
    std::printf("mirror-room %s: reflection FLIP %.4f, RMSE %.4f\n", name.c_str(), e.flip, e.rmse);
    flip.push_back(e.flip);
    rmse.push_back(e.rmse);
  }
  for (std::size_t k = 1; k < flip.size(); ++k) EXPECT_LT(flip[k - 1], flip[k]) << techniques[k].first;
  EXPECT_GT(rmse[1], rmse[3]) << "RMSE ranks the parallax cube below the environment: the glints";
}

}  // namespace
}  // namespace duo
