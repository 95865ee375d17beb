#pragma once
// A flattened shape: world-space triangles with per-vertex normals. Every shape of
// the scene file becomes one TriangleMesh with its own object id.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace duo {

struct Bounds3 {
  glm::vec3 min{std::numeric_limits<float>::infinity()};
  glm::vec3 max{-std::numeric_limits<float>::infinity()};
  void extend(glm::vec3 p) { min = glm::min(min, p); max = glm::max(max, p); }
  void extend(const Bounds3& b) { min = glm::min(min, b.min); max = glm::max(max, b.max); }
  bool empty() const { return min.x > max.x; }
  glm::vec3 center() const { return 0.5f * (min + max); }
  glm::vec3 extent() const { return max - min; }
};

struct TriangleMesh {
  std::string name;              // the shape's name (or "shape<i>")
  std::uint32_t object_id = 0;   // 1-based; 0 is the background in the objectid channel
  std::uint32_t material = 0;    // index into Scene::materials
  std::vector<glm::vec3> positions;  // world space
  std::vector<glm::vec3> normals;    // world space, unit, one per position
  std::vector<glm::uvec3> triangles; // counter-clockwise seen from the normal's side
  // Texture coordinates, one per position, v = 0 at the image's top (glTF's
  // TEXCOORD_0); empty when the mesh has none.
  std::vector<glm::vec2> uvs;
  // Tangents, one per position when the material has a normal map: xyz unit and
  // orthogonal to the normal, w = ±1 the bitangent's sign, b = w · n × t (glTF's
  // TANGENT, or generated: common/scene/tangents.h).
  std::vector<glm::vec4> tangents;
  // Index into Scene::lights when this mesh is an emitter: an area light's quad
  // or an emissive shape (common/scene/area_light.h); -1 otherwise.
  std::int32_t area_light = -1;

  Bounds3 bounds() const {
    Bounds3 b;
    for (glm::vec3 p : positions) b.extend(p);
    return b;
  }
};

}  // namespace duo
