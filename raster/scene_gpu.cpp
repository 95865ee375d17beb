#include "raster/scene_gpu.h"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "common/scene/mesh_check.h"
#include "common/shading/shading.h"
#include "common/util/error.h"
#include "raster/shaders/raster_shared.h"

namespace duo::raster {

GpuMaterial gpu_material(const Material& material) {
  switch (material.type) {
    case MaterialType::Diffuse:
      return {glm::vec4(material.albedo, float(shading::DUO_MATERIAL_DIFFUSE)), glm::vec4(0.0f), glm::vec4(0.0f)};
    case MaterialType::Mirror:
      return {glm::vec4(material.reflectance, float(shading::DUO_MATERIAL_MIRROR)), glm::vec4(0.0f), glm::vec4(0.0f)};
    case MaterialType::Phong:
      return {glm::vec4(material.albedo, float(shading::DUO_MATERIAL_PHONG)), glm::vec4(0.0f),
              glm::vec4(material.specular, material.exponent)};
    case MaterialType::MetallicRoughness:
      return {glm::vec4(material.albedo, float(shading::DUO_MATERIAL_METALLIC_ROUGHNESS)), glm::vec4(0.0f),
              glm::vec4(material.metallic, material.roughness, 0.0f, 0.0f)};
    case MaterialType::Emissive:
      break;
  }
  return {glm::vec4(glm::vec3(0.0f), float(shading::DUO_MATERIAL_EMISSIVE)), glm::vec4(material.radiance, 0.0f),
          glm::vec4(0.0f, 0.0f, material.emissive_map ? 1.0f : 0.0f, 0.0f)};
}

std::vector<GpuMaterial> gpu_materials(const Scene& scene) {
  std::vector<GpuMaterial> materials;
  for (const Material& m : scene.materials) materials.push_back(gpu_material(m));
  // A one-sided area light's quad emits only on its normals' side (the quad's
  // material is its own: common/scene/area_light.h).
  for (const Light& light : scene.lights)
    if (light.type == LightType::Area && !light.two_sided && light.mesh >= 0)
      materials[scene.meshes[std::size_t(light.mesh)].material].emission.a = 1.0f;
  return materials;
}

GpuScene::GpuScene(const Scene& scene, float anisotropy) : maps_(scene, anisotropy) {
  std::vector<GpuVertex> vertices;
  std::vector<GpuTextureFrame> frames;  // with maps only
  std::vector<std::uint32_t> indices;
  vertices.reserve(scene.triangle_count() * 3);
  indices.reserve(scene.triangle_count() * 3);
  for (const TriangleMesh& mesh : scene.meshes) {
    if (vertices.size() + mesh.positions.size() > std::numeric_limits<std::uint32_t>::max())
      throw InputError(scene.source.string() + ": more than 2^32 vertices");
    const auto base = std::uint32_t(vertices.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      vertices.push_back({mesh.positions[i], mesh.normals[i], mesh.object_id, mesh.material});
      if (maps_.any())
        frames.push_back({mesh.uvs.empty() ? glm::vec2(0.0f) : mesh.uvs[i],
                          mesh.tangents.empty() ? glm::vec4(0.0f) : mesh.tangents[i]});
    }
    vertex_ranges_.emplace_back(base, std::uint32_t(vertices.size()));
    const auto first = std::uint32_t(indices.size()), count = std::uint32_t(3 * mesh.triangles.size());
    if (!runs_.empty() && runs_.back().material == mesh.material)
      runs_.back().count += count;
    else
      runs_.push_back({mesh.material, first, count});
    for (glm::uvec3 t : mesh.triangles) {
      indices.insert(indices.end(), {base + t.x, base + t.y, base + t.z});
      zero_area_triangles_ += zero_area(mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]);
    }
  }
  std::vector<GpuMaterial> materials = gpu_materials(scene);
  for (const Material& m : scene.materials)
    surface_words_ = surface_words_ || m.type == MaterialType::MetallicRoughness || m.emissive_map;
  if (materials.empty()) materials.push_back({});  // a zero-size buffer cannot be bound

  index_count_ = GLsizei(indices.size());
  vertices_ = gl::create_buffer();
  indices_ = gl::create_buffer();
  materials_ = gl::create_buffer();
  // glNamedBufferStorage rejects a size of 0; an empty scene still gets valid buffers.
  glNamedBufferStorage(vertices_.get(), GLsizeiptr(std::max<std::size_t>(1, vertices.size()) * sizeof(GpuVertex)),
                       vertices.empty() ? nullptr : vertices.data(), 0);
  glNamedBufferStorage(indices_.get(), GLsizeiptr(std::max<std::size_t>(1, indices.size()) * sizeof(std::uint32_t)),
                       indices.empty() ? nullptr : indices.data(), 0);
  glNamedBufferStorage(materials_.get(), GLsizeiptr(materials.size() * sizeof(GpuMaterial)), materials.data(), 0);

  using namespace shared;
  vertex_array_ = gl::create_vertex_array();
  const GLuint vao = vertex_array_.get();
  glVertexArrayVertexBuffer(vao, 0, vertices_.get(), 0, sizeof(GpuVertex));
  glVertexArrayElementBuffer(vao, indices_.get());
  auto attribute = [&](int location, GLint size, GLenum type, std::size_t offset, bool integer, GLuint binding = 0) {
    glEnableVertexArrayAttrib(vao, GLuint(location));
    if (integer)
      glVertexArrayAttribIFormat(vao, GLuint(location), size, type, GLuint(offset));
    else
      glVertexArrayAttribFormat(vao, GLuint(location), size, type, GL_FALSE, GLuint(offset));
    glVertexArrayAttribBinding(vao, GLuint(location), binding);
  };
  attribute(DUO_ATTRIBUTE_POSITION, 3, GL_FLOAT, offsetof(GpuVertex, position), false);
  attribute(DUO_ATTRIBUTE_NORMAL, 3, GL_FLOAT, offsetof(GpuVertex, normal), false);
  attribute(DUO_ATTRIBUTE_OBJECT_ID, 1, GL_UNSIGNED_INT, offsetof(GpuVertex, object_id), true);
  attribute(DUO_ATTRIBUTE_MATERIAL, 1, GL_UNSIGNED_INT, offsetof(GpuVertex, material), true);
  if (frames.empty()) return;
  texture_frames_ = gl::create_buffer();
  glNamedBufferStorage(texture_frames_.get(), GLsizeiptr(frames.size() * sizeof(GpuTextureFrame)), frames.data(), 0);
  glVertexArrayVertexBuffer(vao, 1, texture_frames_.get(), 0, sizeof(GpuTextureFrame));
  attribute(DUO_ATTRIBUTE_UV, 2, GL_FLOAT, offsetof(GpuTextureFrame, uv), false, 1);
  attribute(DUO_ATTRIBUTE_TANGENT, 4, GL_FLOAT, offsetof(GpuTextureFrame, tangent), false, 1);
}

void GpuScene::draw_with_maps(const gl::Program& program) const {
  if (!maps_.any()) {  // the program's DUO_MAPS is false (maps_variant): no map uniforms
    draw();
    return;
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(shared::DUO_BINDING_MATERIALS), materials_.get());
  glBindVertexArray(vertex_array_.get());
  for (const IndexRun& run : runs_) {
    if (run.count == 0) continue;
    maps_.bind(run.material, program);
    // GL takes the bound index buffer's byte offset in a pointer (GL 4.5 §10.3.9).
    const auto offset = std::uintptr_t(run.first) * sizeof(std::uint32_t);
    glDrawElements(GL_TRIANGLES, GLsizei(run.count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(offset));  // NOLINT(performance-no-int-to-ptr): GL's offset-as-pointer
  }
  glBindVertexArray(0);
  GpuMaterialMaps::unbind();
}

void GpuScene::draw() const {
  if (index_count_ == 0) return;
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(shared::DUO_BINDING_MATERIALS), materials_.get());
  glBindVertexArray(vertex_array_.get());
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace duo::raster
