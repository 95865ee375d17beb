// The baked AO's chart packer (raster/ao/lightmap_atlas.h): planar faces are
// one chart each, charts keep their texel density, never overlap, and keep
// their gutter, so dilation and bilinear lookups stay inside a chart.
#include <gtest/gtest.h>

#include "common/scene/shapes.h"
#include "raster/ao/lightmap_atlas.h"

namespace duo::raster {
namespace {

constexpr int kPadding = 2;

// An n × n grid of quads on the unit square at y = 0 (shared vertices, facing +y).
TriangleMesh grid(int n) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.push_back({float(i) / n, 0.0f, float(j) / n}), m.normals.push_back({0, 1, 0});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const unsigned a = unsigned(j * (n + 1) + i), b = a + 1, c = a + unsigned(n) + 1, d = c + 1;
      m.triangles.push_back({a, c, b});
      m.triangles.push_back({b, c, d});
    }
  return m;
}

// Every triangle's corners lie in its chart's rectangle, `padding` texels from
// its edge; no two rectangles overlap; all lie in the atlas.
void expect_valid(const LightmapAtlas& atlas, const std::vector<TriangleMesh>& meshes) {
  std::size_t triangles = 0;
  for (const TriangleMesh& m : meshes) triangles += m.triangles.size();
  ASSERT_EQ(atlas.corners.size(), 3 * triangles);
  ASSERT_EQ(atlas.triangle_chart.size(), triangles);
  ASSERT_EQ(int(atlas.chart_rects.size()), atlas.charts);
  for (std::size_t t = 0; t < triangles; ++t) {
    const glm::ivec4 r = atlas.chart_rects[std::size_t(atlas.triangle_chart[t])];
    for (int k = 0; k < 3; ++k) {
      const glm::vec2 c = atlas.corners[3 * t + std::size_t(k)];
      // 1e-4 texel: the corners are float sums of a chart offset and a projection.
      EXPECT_GE(c.x, r.x + kPadding - 1e-4f);
      EXPECT_GE(c.y, r.y + kPadding - 1e-4f);
      EXPECT_LE(c.x, r.z - kPadding + 1e-4f);
      EXPECT_LE(c.y, r.w - kPadding + 1e-4f);
    }
  }
  for (std::size_t a = 0; a < atlas.chart_rects.size(); ++a) {
    const glm::ivec4 r = atlas.chart_rects[a];
    EXPECT_GE(r.x, 0);
    EXPECT_GE(r.y, 0);
    EXPECT_LE(r.z, atlas.width);
    EXPECT_LE(r.w, atlas.height);
    for (std::size_t b = a + 1; b < atlas.chart_rects.size(); ++b) {
      const glm::ivec4 s = atlas.chart_rects[b];
      EXPECT_TRUE(r.z <= s.x || s.z <= r.x || r.w <= s.y || s.w <= r.y) << "charts " << a << " and " << b << " overlap";
    }
  }
}

TEST(LightmapAtlas, TessellatedPlaneIsOneChartAtItsTexelDensity) {
  const std::vector<TriangleMesh> meshes{grid(8)};
  const LightmapAtlas atlas = pack_lightmap_atlas(meshes, 20.0f, kPadding);
  expect_valid(atlas, meshes);
  EXPECT_EQ(atlas.charts, 1);
  // The unit square is 20 texels a side, plus the gutter on both sides.
  EXPECT_EQ(atlas.width, 20 + 2 * kPadding);
  EXPECT_EQ(atlas.height, 20 + 2 * kPadding);
  // Lengths are kept: the grid's first edge (1/8 unit) spans 2.5 texels (float rounding only).
  EXPECT_NEAR(glm::distance(atlas.corners[0], atlas.corners[2]), 2.5f, 1e-4f);
}

TEST(LightmapAtlas, BoxFacesAndSphereTrianglesAreChartsThatDoNotOverlap) {
  const std::vector<TriangleMesh> meshes{make_box({1.0f, 2.0f, 0.5f}), make_sphere(1.0f, 1),
                                         make_quad({glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 1, 0),
                                                    glm::vec3(0, 1, 0)})};
  const LightmapAtlas atlas = pack_lightmap_atlas(meshes, 16.0f, kPadding);
  expect_valid(atlas, meshes);
  EXPECT_EQ(atlas.charts, 6 + 80 + 1);  // box sides, the icosphere's 20·4 faces, the quad
  // Shelf packing wastes little: the rectangles fill most of the atlas
  // (measured 0.87 here; 0.7 leaves room for a change in chart order).
  double area = 0.0;
  for (const glm::ivec4 r : atlas.chart_rects) area += double(r.z - r.x) * (r.w - r.y);
  EXPECT_GT(area / (double(atlas.width) * atlas.height), 0.7);
}

}  // namespace
}  // namespace duo::raster
