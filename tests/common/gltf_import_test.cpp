// The scene format's `gltf` shape: a small glTF 2.0 file written by the test
// with tinygltf (a unit quad on a translated, rotated node, a red base colour,
// a point light on a child node), read back as .gltf and as .glb.
#include <cstring>
#include <fstream>

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "common/scene/gltf_import.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "tests/common/scoped_env.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

namespace fs = std::filesystem;

// Quad corners (0,0,0) (1,0,0) (1,1,0) (0,1,0) facing +z, two triangles; the
// node moves it by (2, 0, 0) after turning it 90° about +y (so it faces +x);
// its child node carries a point light 1 unit along the parent's +z.
tinygltf::Model quad_model(bool with_normals) {
  tinygltf::Model model;
  const float positions[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const float normals[12] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  tinygltf::Buffer buffer;
  buffer.data.resize(sizeof positions + sizeof normals + sizeof indices);
  std::memcpy(buffer.data.data(), positions, sizeof positions);
  std::memcpy(buffer.data.data() + sizeof positions, normals, sizeof normals);
  std::memcpy(buffer.data.data() + sizeof positions + sizeof normals, indices, sizeof indices);
  model.buffers.push_back(buffer);
  auto view = [&](std::size_t offset, std::size_t length) {
    tinygltf::BufferView v;
    v.buffer = 0, v.byteOffset = offset, v.byteLength = length;
    model.bufferViews.push_back(v);
    return int(model.bufferViews.size() - 1);
  };
  auto accessor = [&](int view_index, int component, int type, std::size_t count) {
    tinygltf::Accessor a;
    a.bufferView = view_index, a.componentType = component, a.type = type, a.count = count;
    model.accessors.push_back(a);
    return int(model.accessors.size() - 1);
  };
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes["POSITION"] =
      accessor(view(0, sizeof positions), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 4);
  model.accessors.back().minValues = {0, 0, 0};
  model.accessors.back().maxValues = {1, 1, 0};
  if (with_normals)
    primitive.attributes["NORMAL"] =
        accessor(view(sizeof positions, sizeof normals), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 4);
  primitive.indices = accessor(view(sizeof positions + sizeof normals, sizeof indices),
                               TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, 6);
  primitive.material = 0;
  tinygltf::Mesh mesh;
  mesh.name = "quad";
  mesh.primitives.push_back(primitive);
  model.meshes.push_back(mesh);
  tinygltf::Material material;
  material.name = "red paint";
  material.pbrMetallicRoughness.baseColorFactor = {0.8, 0.1, 0.05, 1.0};
  model.materials.push_back(material);
  tinygltf::Light light;
  light.name = "bulb";
  light.type = "point";
  light.intensity = 20.0;
  light.color = {1.0, 0.5, 0.25};
  model.lights.push_back(light);
  model.extensionsUsed.push_back("KHR_lights_punctual");

  tinygltf::Node parent, child;
  parent.mesh = 0;
  parent.translation = {2, 0, 0};
  const double s = std::sqrt(0.5);
  parent.rotation = {0, s, 0, s};  // 90° about +y: x, y, z, w
  parent.children = {1};
  child.translation = {0, 0, 1};
  tinygltf::Value::Object reference;
  reference["light"] = tinygltf::Value(0);
  child.extensions["KHR_lights_punctual"] = tinygltf::Value(reference);
  model.nodes = {parent, child};
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  model.asset.version = "2.0";
  return model;
}

fs::path write_scene(const fs::path& dir, const std::string& gltf, const std::string& extra = "") {
  const fs::path path = dir / "scene.json";
  std::ofstream(path) << R"({"format": "duorender-scene", "version": 1,
    "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "vfov_deg": 45, "width": 32, "height": 32},
    "materials": {"grey": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
    "shapes": [{"type": "gltf", "name": "prop", "file": ")" + gltf + "\"" + extra + "}]}";
  return path;
}

class GltfImport : public test::TempDirTest {};

void write_model(const tinygltf::Model& model, const fs::path& path, bool binary) {
  tinygltf::TinyGLTF writer;
  ASSERT_TRUE(writer.WriteGltfSceneToFile(&model, path.string(), true, true, true, binary)) << path;
}

TEST_F(GltfImport, MeshesMaterialsLightsAndNodeTransforms) {
  for (const bool binary : {false, true}) {
    const std::string name = binary ? "prop.glb" : "prop.gltf";
    write_model(quad_model(true), dir / name, binary);
    const Scene scene = load_scene(write_scene(dir, name));
    ASSERT_EQ(scene.meshes.size(), 1u) << name;
    const TriangleMesh& mesh = scene.meshes[0];
    EXPECT_EQ(mesh.object_id, 1u);
    ASSERT_EQ(mesh.triangles.size(), 2u);
    // Corner (1, 0, 0) turned 90° about +y is (0, 0, −1), then moved by (2, 0, 0).
    EXPECT_NEAR(mesh.positions[1].x, 2.0f, 1e-6f);
    EXPECT_NEAR(mesh.positions[1].z, -1.0f, 1e-6f);
    EXPECT_NEAR(mesh.normals[0].x, 1.0f, 1e-6f) << "+z turned 90° about +y is +x";
    const Material& material = scene.materials[mesh.material];
    EXPECT_EQ(material.name, "prop.red paint");
    EXPECT_EQ(material.type, MaterialType::Diffuse);
    EXPECT_NEAR(material.albedo.r, 0.8f, 1e-6f);
    EXPECT_NEAR(material.albedo.b, 0.05f, 1e-6f);
    ASSERT_EQ(scene.lights.size(), 1u);
    const Light& light = scene.lights[0];
    EXPECT_EQ(light.name, "prop_bulb");
    EXPECT_EQ(light.type, LightType::Point);
    EXPECT_NEAR(light.intensity.g, 10.0f, 1e-5f) << "20 cd × colour 0.5";
    // The child's (0, 0, 1) turned with its parent is (1, 0, 0), then moved by (2, 0, 0).
    EXPECT_NEAR(light.position.x, 3.0f, 1e-5f);
    EXPECT_NEAR(light.position.z, 0.0f, 1e-5f);
  }
}

// glTF asks importers to give a primitive without normals flat ones: the two
// triangles keep their own corners, every normal the face's.
TEST_F(GltfImport, MissingNormalsBecomeFlatFaces) {
  write_model(quad_model(false), dir / "flat.gltf", false);
  const Scene scene = load_scene(write_scene(dir, "flat.gltf", R"(, "material": "grey")"));
  const TriangleMesh& mesh = scene.meshes.at(0);
  EXPECT_EQ(mesh.positions.size(), 6u);
  for (const glm::vec3 n : mesh.normals) EXPECT_NEAR(n.x, 1.0f, 1e-6f);
  EXPECT_EQ(scene.materials[mesh.material].name, "grey") << "`material` overrides the file's";
}

TEST_F(GltfImport, BadFilesNameTheSceneThePlaceAndTheFile) {
  std::ofstream(dir / "broken.gltf") << "{ not json";
  try {
    load_scene(write_scene(dir, "broken.gltf"));
    FAIL() << "a malformed glTF must be an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scene.json"), std::string::npos) << what;
    EXPECT_NE(what.find("/shapes/0/file"), std::string::npos) << what;
    EXPECT_NE(what.find("broken.gltf"), std::string::npos) << what;
  }
  EXPECT_THROW(load_scene(write_scene(dir, "missing.glb")), InputError);
  tinygltf::Model model = quad_model(true);
  model.accessors[model.meshes[0].primitives[0].indices].count = 600;  // past the end of its buffer
  write_model(model, dir / "short.gltf", false);
  EXPECT_THROW(load_scene(write_scene(dir, "short.gltf")), InputError);
}

// DUO_MAX_TRIANGLES is checked by import_gltf itself, from each primitive's
// index (or POSITION) count, before that primitive is read; it was checked
// only by the scene loader, after every mesh had been built.
TEST_F(GltfImport, TriangleCapIsCheckedFromAccessorCountsBeforeBuilding) {
  write_model(quad_model(true), dir / "quad.gltf", false);
  const test::ScopedEnv cap("DUO_MAX_TRIANGLES", "1");
  try {
    import_gltf(dir / "quad.gltf");
    FAIL() << "2 triangles imported under a cap of 1";
  } catch (const duo::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("quad.gltf"), std::string::npos) << what;
    EXPECT_NE(what.find("2 triangles, above the limit of 1 "), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace duo
