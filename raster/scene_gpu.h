#pragma once
// The scene's triangles on the GPU: every mesh in one vertex buffer and one
// index buffer, so each pass draws the whole scene with a single call, and the
// material table as a shader storage buffer indexed per vertex.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/scene.h"
#include "raster/gl/object.h"
#include "raster/gl/program.h"
#include "raster/material_maps.h"

namespace duo::raster {

// One vertex; attribute locations DUO_ATTRIBUTE_* (raster/shaders/raster_shared.glsl).
struct GpuVertex {
  glm::vec3 position;        // world units
  glm::vec3 normal;          // unit shading normal
  std::uint32_t object_id;   // TriangleMesh::object_id
  std::uint32_t material;    // index into the material buffer
};

// A vertex's texture frame, a second vertex stream uploaded only for scenes
// with texture maps (without it the attributes read GL's default, 0).
struct GpuTextureFrame {
  glm::vec2 uv;       // TriangleMesh::uvs, 0 without
  glm::vec4 tangent;  // TriangleMesh::tangents, 0 without
};

// One material as gbuffer_fs.glsl reads it (std430: three vec4).
struct GpuMaterial {
  glm::vec4 albedo_type;  // rgb: the albedo channel (diffuse and phong albedo, mirror reflectance, emitter 0); a: DUO_MATERIAL_*
  glm::vec4 emission;     // rgb: emitted radiance (emitters only), W/(m²·sr); a: 1 = only towards the vertex normals
  glm::vec4 specular;     // phong: rgb specular reflectance, a Blinn-Phong exponent; metallic_roughness: x metallic,
                          // y roughness; emissive: z 1 with an emissive map; else 0
};

GpuMaterial gpu_material(const Material& material);
// The scene's material table as the buffer holds it: each material's, a
// one-sided area light's quad marked as emitting on its normals' side only.
std::vector<GpuMaterial> gpu_materials(const Scene& scene);

class GpuScene {
 public:
  // Uploads the meshes, materials and texture maps (anisotropy: as
  // GpuMaterialMaps takes it) of a scene that passed validate_meshes
  // (common/scene/mesh_check.h). Throws InputError past 2^32 vertices.
  explicit GpuScene(const Scene& scene, float anisotropy = 1.0f);

  // Draws every triangle with the current program; binds the material buffer.
  void draw() const;
  // The same with each material's texture maps bound for `program` (the
  // G-buffer's): one draw per run of meshes with one material, in mesh order,
  // so depth ties resolve as in draw(); a single draw() when no material has maps.
  void draw_with_maps(const gl::Program& program) const;
  const GpuMaterialMaps& maps() const { return maps_; }
  // Whether the G-buffer keeps per-texel metallic, roughness or emission
  // words (a metallic-roughness material or an emissive map).
  bool surface_words() const { return surface_words_; }
  // The material table (GpuMaterial[]), for passes that read a pixel's
  // material by the G-buffer's material word.
  GLuint material_buffer() const { return materials_.get(); }
  bool empty() const { return index_count_ == 0; }
  // Triangles of zero area (mesh_check.h's zero_area), counted while uploading:
  // drawn, they produce no fragment.
  std::uint64_t zero_area_triangles() const { return zero_area_triangles_; }
  // Where Scene::meshes[mesh]'s vertices sit in the vertex buffer: [first, end)
  // (gl_VertexID in draw()); an empty range for an index out of range (−1: none).
  glm::uvec2 vertex_range(std::int32_t mesh) const {
    return mesh >= 0 && std::size_t(mesh) < vertex_ranges_.size() ? vertex_ranges_[std::size_t(mesh)] : glm::uvec2(0);
  }

 private:
  gl::VertexArray vertex_array_;
  gl::Buffer vertices_, texture_frames_, indices_, materials_;
  GLsizei index_count_ = 0;
  std::uint64_t zero_area_triangles_ = 0;
  std::vector<glm::uvec2> vertex_ranges_;  // per mesh
  struct IndexRun {
    std::uint32_t material, first, count;  // [first, first + count) of the index buffer
  };
  std::vector<IndexRun> runs_;  // consecutive meshes of one material
  GpuMaterialMaps maps_;
  bool surface_words_ = false;
};

}  // namespace duo::raster
