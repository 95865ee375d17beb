#include "raster/ao/lightmap_atlas.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

namespace duo::raster {
namespace {

// Faces whose unit normals differ by less than this (about 0.25°) count as one plane.
constexpr float kSameNormal = 1.0f - 1e-5f;

int find_root(std::vector<int>& parent, int i) {
  while (parent[std::size_t(i)] != i) i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
  return i;
}

// Groups one mesh's triangles into charts; returns each triangle's root.
std::vector<int> group_charts(const TriangleMesh& mesh, const std::vector<glm::vec3>& face_normals) {
  const int n = int(mesh.triangles.size());
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  std::map<std::pair<unsigned, unsigned>, int> edge_owner;  // vertex pair → first triangle with it
  for (int t = 0; t < n; ++t) {
    if (face_normals[std::size_t(t)] == glm::vec3(0.0f)) continue;  // degenerate: a chart of its own
    const glm::uvec3 tri = mesh.triangles[std::size_t(t)];
    for (int e = 0; e < 3; ++e) {
      const unsigned a = tri[e], b = tri[(e + 1) % 3];
      const auto [it, inserted] = edge_owner.try_emplace({std::min(a, b), std::max(a, b)}, t);
      if (inserted) continue;
      if (glm::dot(face_normals[std::size_t(it->second)], face_normals[std::size_t(t)]) > kSameNormal)
        parent[std::size_t(find_root(parent, t))] = find_root(parent, it->second);
    }
  }
  std::vector<int> root(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) root[std::size_t(t)] = find_root(parent, t);
  return root;
}

struct Chart {
  std::vector<int> triangles;  // global triangle indices
  glm::vec2 min{1e30f}, max{-1e30f};
  glm::ivec2 size{0};  // texels, gutter included
};

}  // namespace

LightmapAtlas pack_lightmap_atlas(const std::vector<TriangleMesh>& meshes, float texels_per_unit, int padding) {
  LightmapAtlas atlas;
  std::vector<Chart> charts;
  std::size_t total = 0;
  for (const TriangleMesh& mesh : meshes) total += mesh.triangles.size();
  atlas.corners.resize(3 * total);
  std::size_t base = 0;  // global index of the mesh's first triangle
  for (const TriangleMesh& mesh : meshes) {
    std::vector<glm::vec3> normals;
    for (glm::uvec3 t : mesh.triangles) {
      const glm::vec3 c = glm::cross(mesh.positions[t.y] - mesh.positions[t.x], mesh.positions[t.z] - mesh.positions[t.x]);
      const float length = glm::length(c);
      normals.push_back(length > 0.0f ? c / length : glm::vec3(0.0f));
    }
    const std::vector<int> root = group_charts(mesh, normals);
    std::map<int, int> chart_of_root;
    for (std::size_t t = 0; t < root.size(); ++t) {
      const auto [it, inserted] = chart_of_root.try_emplace(root[t], int(charts.size()));
      if (inserted) charts.emplace_back();
      charts[std::size_t(it->second)].triangles.push_back(int(base + t));
    }
    // Each chart flat in its plane: u along the first triangle's first edge, v = n × u.
    for (const auto& [r, c] : chart_of_root) {
      Chart& chart = charts[std::size_t(c)];
      const glm::uvec3 first = mesh.triangles[std::size_t(r)];
      const glm::vec3 origin = mesh.positions[first.x], n = normals[std::size_t(r)];
      const glm::vec3 edge = mesh.positions[first.y] - origin;
      const glm::vec3 u = glm::length(edge) > 0.0f ? glm::normalize(edge) : glm::vec3(1, 0, 0);
      const glm::vec3 v = n == glm::vec3(0.0f) ? glm::vec3(0, 1, 0) : glm::cross(n, u);
      for (int t : chart.triangles)
        for (int k = 0; k < 3; ++k) {
          const glm::vec3 p = mesh.positions[mesh.triangles[std::size_t(t) - base][k]] - origin;
          const glm::vec2 q = texels_per_unit * glm::vec2(glm::dot(p, u), glm::dot(p, v));
          atlas.corners[3 * std::size_t(t) + std::size_t(k)] = q;
          chart.min = glm::min(chart.min, q);
          chart.max = glm::max(chart.max, q);
        }
      chart.size = glm::ivec2(glm::ceil(chart.max - chart.min)) + 2 * padding;
    }
    base += mesh.triangles.size();
  }

  // Shelf packing, tallest charts first, into a row width near √(area).
  std::vector<int> order(charts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return charts[std::size_t(a)].size.y > charts[std::size_t(b)].size.y; });
  double area = 0.0;
  int widest = 1;
  for (const Chart& c : charts) area += double(c.size.x) * c.size.y, widest = std::max(widest, c.size.x);
  atlas.width = std::max(widest, int(std::ceil(std::sqrt(area))));
  atlas.chart_rects.resize(charts.size());
  int x = 0, y = 0, shelf = 0;
  for (int c : order) {
    const Chart& chart = charts[std::size_t(c)];
    if (x + chart.size.x > atlas.width) x = 0, y += shelf, shelf = 0;
    atlas.chart_rects[std::size_t(c)] = {x, y, x + chart.size.x, y + chart.size.y};
    const glm::vec2 offset = glm::vec2(x + padding, y + padding) - chart.min;
    for (int t : chart.triangles)
      for (int k = 0; k < 3; ++k) atlas.corners[3 * std::size_t(t) + std::size_t(k)] += offset;
    x += chart.size.x;
    shelf = std::max(shelf, chart.size.y);
  }
  atlas.height = std::max(1, y + shelf);
  atlas.charts = int(charts.size());
  atlas.triangle_chart.resize(base);
  for (std::size_t c = 0; c < charts.size(); ++c)
    for (int t : charts[c].triangles) atlas.triangle_chart[std::size_t(t)] = int(c);
  return atlas;
}

}  // namespace duo::raster
