#pragma once
// Unique lightmap coordinates for the baked AO's lightmap storage: a simple
// chart packer (Debian has no xatlas). Per mesh, triangles that share an edge
// and face the same way join one chart (a planar face of the bundled
// primitives: a quad, a box side, a tessellated floor), which is laid flat in
// its own plane at `texels_per_unit`; charts are packed into rows ("shelves",
// tallest first) with `padding` texels of gutter on every side, which the
// baker fills by dilation so bilinear lookups near a chart's edge read its
// own values. Triangles of curved meshes (an icosphere) are charts of one.
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/mesh.h"

namespace duo::raster {

struct LightmapAtlas {
  int width = 0, height = 0;  // texels
  int charts = 0;
  // Three per triangle, meshes in order and each mesh's triangles in order:
  // the corner's atlas position in texels (texel (i, j) has its centre at
  // (i + ½, j + ½)); divide by (width, height) for texture coordinates.
  std::vector<glm::vec2> corners;
  // The chart of each triangle, and each chart's texel rectangle including
  // its gutter (x0, y0, x1, y1), x1 and y1 exclusive.
  std::vector<int> triangle_chart;
  std::vector<glm::ivec4> chart_rects;
};

// texels_per_unit > 0 (texels per world unit), padding ≥ 1 (texels). The
// atlas is as wide as √(total chart area) or the widest chart, whichever is
// more; the caller checks its size against the GL's limit.
LightmapAtlas pack_lightmap_atlas(const std::vector<TriangleMesh>& meshes, float texels_per_unit, int padding);

}  // namespace duo::raster
