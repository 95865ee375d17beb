// Generated tangents against MikkTSpace's (Mikkelsen 2008), the frame glTF 2.0
// asks for where a file brings none: Blender computes TANGENT with MikkTSpace
// on export, so scenes/assets/suzanne.glb holds the answer for Suzanne's and
// the UV sphere's own positions, normals and uvs.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "common/scene/tangents.h"

namespace duo {
namespace {

template <typename T>
std::vector<T> read(const tinygltf::Model& model, int accessor) {
  const tinygltf::Accessor& a = model.accessors.at(std::size_t(accessor));
  const tinygltf::BufferView& v = model.bufferViews.at(std::size_t(a.bufferView));
  const std::size_t stride = v.byteStride ? v.byteStride : sizeof(T);
  std::vector<T> out(a.count);
  for (std::size_t i = 0; i < a.count; ++i)
    std::memcpy(&out[i], model.buffers[std::size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset + i * stride,
                sizeof(T));
  return out;
}

struct Agreement {
  double within_5deg = 0.0, within_20deg = 0.0, same_handedness = 0.0;
};

// The mesh `name` of the asset, its tangents generated and held against the file's.
Agreement agreement(const std::string& name) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, DUO_SCENES_DIR "/assets/suzanne.glb")) << error;
  for (const tinygltf::Mesh& m : model.meshes) {
    if (m.name != name) continue;
    const tinygltf::Primitive& p = m.primitives.at(0);
    TriangleMesh mesh;
    mesh.positions = read<glm::vec3>(model, p.attributes.at("POSITION"));
    mesh.normals = read<glm::vec3>(model, p.attributes.at("NORMAL"));
    mesh.uvs = read<glm::vec2>(model, p.attributes.at("TEXCOORD_0"));
    const std::vector<glm::vec4> expected = read<glm::vec4>(model, p.attributes.at("TANGENT"));
    const tinygltf::Accessor& indices = model.accessors.at(std::size_t(p.indices));
    std::vector<std::uint32_t> index;
    if (indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
      for (std::uint16_t i : read<std::uint16_t>(model, p.indices)) index.push_back(i);
    else
      index = read<std::uint32_t>(model, p.indices);
    for (std::size_t t = 0; t + 2 < index.size(); t += 3) mesh.triangles.push_back({index[t], index[t + 1], index[t + 2]});
    generate_tangents(mesh);
    Agreement a;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const float cosine = glm::dot(glm::vec3(mesh.tangents[i]), glm::normalize(glm::vec3(expected[i])));
      a.within_5deg += cosine >= std::cos(glm::radians(5.0f));
      a.within_20deg += cosine >= std::cos(glm::radians(20.0f));
      a.same_handedness += mesh.tangents[i].w == expected[i].w;
    }
    const auto n = double(expected.size());
    return {a.within_5deg / n, a.within_20deg / n, a.same_handedness / n};
  }
  ADD_FAILURE() << "no mesh " << name;
  return {};
}

// Bounds: MikkTSpace also welds the corners that share a position, normal and
// uv, and splits vertices where the frames of their faces disagree, which a
// per-vertex sum over the index buffer does not; on smooth, consistently
// mapped surfaces the two agree. Measured: Suzanne 96.8 % of vertices within
// 5°, 99.9 % within 20°, 99.9 % with MikkTSpace's handedness; the sphere
// 100 % for all three.
TEST(TangentsAgainstMikkTSpace, SuzanneAndTheSphere) {
  const Agreement suzanne = agreement("Suzanne"), sphere = agreement("Sphere");
  for (const auto& [name, a] : {std::pair{"Suzanne", suzanne}, std::pair{"Sphere", sphere}})
    std::printf("%s: %.1f %% within 5°, %.1f %% within 20°, %.1f %% the same handedness\n", name,
                100 * a.within_5deg, 100 * a.within_20deg, 100 * a.same_handedness);
  EXPECT_GE(suzanne.within_5deg, 0.95);
  EXPECT_GE(suzanne.within_20deg, 0.995);
  EXPECT_GE(suzanne.same_handedness, 0.995);
  EXPECT_GE(sphere.within_5deg, 0.999);
  EXPECT_EQ(sphere.same_handedness, 1.0);
}

}  // namespace
}  // namespace duo
