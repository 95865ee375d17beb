// Baked AO (ao.technique=baked) against the ray tracer's AO at the baker's
// own points (ao.export): a box on a floor in the corner of two walls.
// Depth-map AO is infinite-radius AO, so the reference is ambient_occlusion
// with radius ∞ at the same positions and normals.
#include <cmath>

#include <gtest/gtest.h>

#include "raster/ao/baked_ao_export.h"
#include "raytrace/embree/scene_build.h"
#include "raytrace/integrators/ao.h"
#include "render_both.h"
#include "tests/support/scene_builders.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

// An nu × nv grid of quads from `origin` along edges u and v, normal u × v (unit).
TriangleMesh grid(glm::vec3 origin, glm::vec3 u, glm::vec3 v, int nu, int nv) {
  TriangleMesh m;
  const glm::vec3 n = glm::normalize(glm::cross(u, v));
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i)
      m.positions.push_back(origin + u * (float(i) / nu) + v * (float(j) / nv)), m.normals.push_back(n);
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const unsigned a = unsigned(j * (nu + 1) + i), b = a + 1, c = a + unsigned(nu) + 1, d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  return m;
}

// Floor y = 0, walls x = −1 and z = −1 facing into the room, a 0.6 box (no
// bottom) at (0.2, 0, 0.1). Surfaces run a little past every crease (walls
// and box sides from y = −0.05, the floor from −1.1), and no grid line falls
// on another surface's plane: a vertex exactly on an occluder's plane makes
// the reference's rays start on the occluder, where hit or miss is arbitrary.
Scene corner_scene() {
  Scene s;
  s.camera = test::camera({1.6f, 1.4f, 1.9f}, {-0.2f, 0.2f, -0.2f}, 32, 32);
  const std::uint32_t grey = test::add_material(s, test::diffuse(glm::vec3(0.6f)));
  test::add_mesh(s, grid({-1.1f, 0, 1.5f}, {2.6f, 0, 0}, {0, 0, -2.6f}, 16, 16), grey, "floor");
  test::add_mesh(s, grid({-1, -0.05f, 1.5f}, {0, 0, -2.6f}, {0, 1.55f, 0}, 16, 12), grey, "wall_x");
  test::add_mesh(s, grid({-1.1f, -0.05f, -1}, {2.6f, 0, 0}, {0, 1.55f, 0}, 16, 12), grey, "wall_z");
  const glm::vec3 lo(-0.1f, -0.05f, -0.2f), hi(0.5f, 0.6f, 0.4f);
  const glm::vec3 dx(hi.x - lo.x, 0, 0), dy(0, hi.y - lo.y, 0), dz(0, 0, hi.z - lo.z);
  test::add_mesh(s, grid({lo.x, hi.y, hi.z}, dx, -dz, 6, 6), grey, "box_top");
  test::add_mesh(s, grid({lo.x, lo.y, hi.z}, dx, dy, 6, 6), grey, "box_front");
  test::add_mesh(s, grid({hi.x, lo.y, lo.z}, -dx, dy, 6, 6), grey, "box_back");
  test::add_mesh(s, grid({hi.x, lo.y, hi.z}, -dz, dy, 6, 6), grey, "box_right");
  test::add_mesh(s, grid({lo.x, lo.y, lo.z}, dz, dy, 6, 6), grey, "box_left");
  s.environment.radiance = glm::vec3(1.0f);
  return s;
}

class BakedAoCorner : public test::TempDirTest {
 protected:
  static void SetUpTestSuite() {
    scene_ = new Scene(corner_scene());
    device_ = new raytrace::embree::Device();
    bvh_ = new raytrace::SceneBvh(raytrace::build_scene_bvh(*device_, *scene_));
  }
  static void TearDownTestSuite() {
    delete bvh_;
    delete device_;
    delete scene_;
  }

  // The baker's points for these settings (ao.technique=baked, exported).
  std::vector<raster::BakedAoPoint> bake(std::vector<std::pair<std::string, nlohmann::json>> settings) {
    const std::string file = (dir / "points.json").string();
    settings.push_back({"ao.technique", "baked"});
    settings.push_back({"ao.export", file});
    test::render_raster(*scene_, settings);
    return raster::read_baked_ao_points(file);
  }

  // RMSE of the baked AO against the ray tracer's at the same points.
  // 4096 rays each: the reference's own noise is ≤ 0.5/√4096 = 0.008 per point
  // (binomial, before stratification lowers it), small beside the errors measured.
  static double rmse(const std::vector<raster::BakedAoPoint>& points) {
    double sum = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double ref = raytrace::ambient_occlusion(*bvh_, points[i].position, points[i].normal,
                                                     raytrace::embree::kInfinity, 4096, std::uint32_t(i));
      sum += (points[i].ao - ref) * (points[i].ao - ref);
    }
    return std::sqrt(sum / double(points.size()));
  }

  static Scene* scene_;
  static raytrace::embree::Device* device_;
  static raytrace::SceneBvh* bvh_;
};

Scene* BakedAoCorner::scene_ = nullptr;
raytrace::embree::Device* BakedAoCorner::device_ = nullptr;
raytrace::SceneBvh* BakedAoCorner::bvh_ = nullptr;

TEST_F(BakedAoCorner, VertexErrorFallsWithDirections) {
  // Measured (Fibonacci, 512² maps): 0.088, 0.027, 0.0095 — about N^-0.8, a
  // lattice converging faster than random directions' N^-0.5. Each 4× step
  // must cut the error by 1.5× (measured 3.2× and 2.9×): the reference's
  // noise (≤ 0.008 a point, the same points and seeds in all three) cannot
  // turn that around. The absolute bounds are 1.5× the measured values.
  std::vector<double> errors;
  for (int n : {16, 64, 256}) {
    const auto points = bake({{"ao.directions", n}, {"ao.map_resolution", 512}});
    ASSERT_EQ(points.size(), 289u + 2 * 221u + 5 * 49u);  // every vertex exported
    errors.push_back(rmse(points));
    RecordProperty("rmse_directions_" + std::to_string(n), std::to_string(errors.back()));
  }
  EXPECT_LT(errors[0], 0.13);
  EXPECT_LT(errors[1], errors[0] / 1.5);
  EXPECT_LT(errors[2], errors[1] / 1.5);
  EXPECT_LT(errors[2], 0.015);
}

TEST_F(BakedAoCorner, MapResolutionSetsAFloor) {
  // Coarse maps misplace occluders by up to a texel (2R/32 = 0.13 units
  // here) and the bias offsets each point by one: an error that more
  // directions do not remove. Measured RMSE, 256 → 1024 directions:
  // 32² maps 0.0267 → 0.0238 (-11%), 512² maps 0.0095 → 0.0033 (-65%).
  // Bounds: the coarse error stays above 0.018 (reference noise only adds
  // to an RMSE) and falls by less than 25%; the fine one falls by more than
  // half; the coarse floor is more than 3× the fine error (measured 7×).
  auto error = [&](int resolution, int n) {
    const double e = rmse(bake({{"ao.directions", n}, {"ao.map_resolution", resolution}}));
    RecordProperty("rmse_" + std::to_string(resolution) + "_" + std::to_string(n), std::to_string(e));
    return e;
  };
  const double coarse_256 = error(32, 256), coarse_1024 = error(32, 1024);
  const double fine_256 = error(512, 256), fine_1024 = error(512, 1024);
  EXPECT_GT(coarse_1024, 0.018);
  EXPECT_GT(coarse_1024, 0.75 * coarse_256);
  EXPECT_LT(fine_1024, 0.5 * fine_256);
  EXPECT_GT(coarse_1024, 3.0 * fine_1024);
}

TEST_F(BakedAoCorner, LightmapTexelsMatchPointForPoint) {
  // Every covered texel centre (8 texels per unit: ~1070 here) against the
  // ray tracer at its exported position and normal, both direction sets.
  // Measured RMSE at 256 directions: fibonacci 0.0094, stratified 0.0229 (its
  // random jitter integrates worse than the lattice); bounds 1.5× those, and
  // the lattice must stay the better (2.4× measured).
  double errors[2] = {0.0, 0.0};
  int i = 0;
  for (const char* set : {"fibonacci", "stratified"}) {
    const auto points = bake({{"ao.storage", "lightmap"}, {"ao.lightmap_texels_per_unit", 8}, {"ao.directions", 256},
                              {"ao.direction_set", set}});
    EXPECT_GT(points.size(), 1000u);
    errors[i++] = rmse(points);
    RecordProperty(std::string("rmse_lightmap_") + set, std::to_string(errors[i - 1]));
  }
  EXPECT_LT(errors[0], 0.015);
  EXPECT_LT(errors[1], 0.035);
  EXPECT_LT(errors[0], errors[1]);
}

}  // namespace
}  // namespace duo
