// The scene format's `gltf` shape: a small glTF 2.0 file written by the test
// with tinygltf (a unit quad on a translated, rotated node, a red base colour,
// a point light on a child node), read back as .gltf and as .glb.
#include <cmath>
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
  material.pbrMetallicRoughness.metallicFactor = 0.25;
  material.pbrMetallicRoughness.roughnessFactor = 0.6;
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
    EXPECT_EQ(material.type, MaterialType::MetallicRoughness);
    EXPECT_NEAR(material.albedo.r, 0.8f, 1e-6f);
    EXPECT_NEAR(material.albedo.b, 0.05f, 1e-6f);
    EXPECT_NEAR(material.metallic, 0.25f, 1e-6f);
    EXPECT_NEAR(material.roughness, 0.6f, 1e-6f);
    ASSERT_EQ(scene.lights.size(), 1u);
    const Light& light = scene.lights[0];
    EXPECT_EQ(light.name, "prop_bulb");
    EXPECT_EQ(light.type, LightType::Point);
    EXPECT_NEAR(light.intensity.g, 10.0f / 683.0f, 1e-7f) << "20 cd × colour 0.5, at 683 lm/W";
    // The child's (0, 0, 1) turned with its parent is (1, 0, 0), then moved by (2, 0, 0).
    EXPECT_NEAR(light.position.x, 3.0f, 1e-5f);
    EXPECT_NEAR(light.position.z, 0.0f, 1e-5f);
  }
}

fs::path write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// Blender's exporter writes a 3 W/m² sun as 2049 lux and a point light in
// candela (both ×683 lm/W, its photometric lighting mode); they arrive in
// watts, as Blender's importer reads them back.
TEST_F(GltfImport, PhotometricLightsArriveInRadiometricUnits) {
  tinygltf::Model model = quad_model(true);
  tinygltf::Light sun;
  sun.name = "sun";
  sun.type = "directional";
  sun.intensity = 2049.0;
  model.lights.push_back(sun);
  tinygltf::Node holder;
  tinygltf::Value::Object reference;
  reference["light"] = tinygltf::Value(1);
  holder.extensions["KHR_lights_punctual"] = tinygltf::Value(reference);
  model.nodes.push_back(holder);
  model.scenes[0].nodes.push_back(2);
  write_model(model, dir / "sun.gltf", false);
  const Scene scene = load_scene(write_scene(dir, "sun.gltf"));
  ASSERT_EQ(scene.lights.size(), 2u);
  EXPECT_EQ(scene.lights[1].name, "prop_sun");
  EXPECT_EQ(scene.lights[1].type, LightType::Directional);
  EXPECT_NEAR(scene.lights[1].irradiance.r, 3.0f, 1e-6f) << "2049 lux / 683 lm/W";
  EXPECT_NEAR(scene.lights[1].direction.z, -1.0f, 1e-6f) << "down the node's −Z";
  EXPECT_NEAR(scene.lights[0].intensity.r, 20.0f / 683.0f, 1e-7f);
}

TEST_F(GltfImport, EmissiveStrengthScalesTheEmission) {
  tinygltf::Model model = quad_model(true);
  model.materials[0].emissiveFactor = {1.0, 0.8, 0.5};
  tinygltf::Value::Object strength;
  strength["emissiveStrength"] = tinygltf::Value(4.0);
  model.materials[0].extensions["KHR_materials_emissive_strength"] = tinygltf::Value(strength);
  model.extensionsUsed.push_back("KHR_materials_emissive_strength");
  write_model(model, dir / "glow.gltf", false);
  const Scene scene = load_scene(write_scene(dir, "glow.gltf"));
  const Material& m = scene.materials[scene.meshes.at(0).material];
  EXPECT_EQ(m.type, MaterialType::Emissive);
  EXPECT_NEAR(m.radiance.g, 3.2f, 1e-6f) << "0.8 × strength 4";
  strength["emissiveStrength"] = tinygltf::Value(-1.0);
  model.materials[0].extensions["KHR_materials_emissive_strength"] = tinygltf::Value(strength);
  write_model(model, dir / "bad.gltf", false);
  EXPECT_THROW(load_scene(write_scene(dir, "bad.gltf")), InputError);
}

// An imported light is reachable by --set as a scene file's light is, with its checks.
TEST_F(GltfImport, ImportedLightsTakeSetOverrides) {
  write_model(quad_model(true), dir / "prop.gltf", false);
  const fs::path scene_file = write_scene(dir, "prop.gltf");
  const Scene scene = load_scene(scene_file, {{"lights.prop_bulb.intensity", "[1, 2, 3]"},
                                              {"lights.prop_bulb.position", "[0, 5, 0]"}});
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene.lights[0].intensity, glm::vec3(1, 2, 3));
  EXPECT_EQ(scene.lights[0].position, glm::vec3(0, 5, 0));
  try {
    load_scene(scene_file, {{"lights.prop_bulb.intensity", "[-1, 0, 0]"}});
    FAIL() << "a negative intensity must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("prop_bulb"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("intensity"), std::string::npos) << e.what();
  }
  try {
    load_scene(scene_file, {{"lights.prop_lamp.intensity", "[1, 1, 1]"}});
    FAIL() << "no light prop_lamp";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--set lights.prop_lamp.intensity: nothing named 'prop_lamp'"),
              std::string::npos)
        << e.what();
  }
}

// Each primitive is an object of its own, named <shape>.<node>, with its own
// object id; the shapes after it number on, and the scene's own materials may
// be left out when the file brings them.
TEST_F(GltfImport, EveryNodeIsAnObjectOfItsOwn) {
  tinygltf::Model model = quad_model(true);
  tinygltf::Node second;
  second.name = "lid";
  second.mesh = 0;
  second.translation = {0, 3, 0};
  model.nodes.push_back(second);
  model.scenes[0].nodes.push_back(2);
  model.nodes[0].name = "base";
  write_model(model, dir / "two.gltf", false);
  const Scene scene = load_scene(write_text(dir / "two.json", R"({"format": "duorender-scene", "version": 1,
    "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "vfov_deg": 45, "width": 32, "height": 32},
    "shapes": [{"type": "gltf", "name": "prop", "file": "two.gltf"},
               {"type": "quad", "material": "prop.red paint", "corners": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]]}]})"));
  ASSERT_EQ(scene.meshes.size(), 3u);
  EXPECT_EQ(scene.meshes[0].name, "prop.base");
  EXPECT_EQ(scene.meshes[1].name, "prop.lid");
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) EXPECT_EQ(scene.meshes[i].object_id, i + 1) << i;
  EXPECT_NEAR(scene.meshes[1].positions[0].y, 3.0f, 1e-6f);
}

// The asset Blender 3.4's own exporter writes (tests/assets/make_lit_gltf.py,
// its default photometric mode): a 3 W/m² sun 60° up, exported as 2049 lux,
// arrives as 3 W/m²; its camera (40° vertical, 3:2) is the scene's; floor and
// box are objects of their own with their materials, and the scene file names
// no camera, material or light of its own.
TEST_F(GltfImport, ABlenderExportArrivesWithItsSunCameraAndParts) {
  const fs::path asset = fs::path(DUO_SCENES_DIR).parent_path() / "tests/assets/lit-box.glb";
  const Scene scene = load_scene(write_text(dir / "lit.json", R"({"format": "duorender-scene", "version": 1,
    "shapes": [{"type": "gltf", "name": "asset", "file": ")" + asset.string() + R"("}]})"));
  ASSERT_EQ(scene.lights.size(), 1u);
  const Light& sun = scene.lights[0];
  EXPECT_EQ(sun.name, "asset_sun");
  EXPECT_EQ(sun.type, LightType::Directional);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(sun.irradiance[c], 3.0f, 1e-6f) << "2049 lux / 683 lm/W";
  EXPECT_NEAR(sun.direction.y, -std::sin(glm::radians(60.0f)), 1e-5f) << "60° above the horizon";
  EXPECT_NEAR(sun.direction.z, -0.5f, 1e-5f);
  EXPECT_NEAR(scene.camera.vfov_deg, 40.0f, 1e-4f);
  EXPECT_EQ(scene.camera.width, 640);
  EXPECT_EQ(scene.camera.height, 427) << "640 / 1.5";
  EXPECT_NEAR(glm::distance(scene.camera.position, glm::vec3(0, 3, 6)), 0.0f, 1e-5f);
  const glm::vec3 forward = glm::normalize(scene.camera.look_at - scene.camera.position);
  EXPECT_NEAR(forward.y, -std::sin(glm::radians(25.0f)), 1e-5f) << "tilted 25° down";
  ASSERT_EQ(scene.meshes.size(), 2u);
  EXPECT_EQ(scene.meshes[0].name, "asset.floor");
  EXPECT_EQ(scene.meshes[1].name, "asset.box");
  EXPECT_EQ(scene.meshes[1].object_id, 2u);
  const Material& red = scene.materials[scene.meshes[1].material];
  EXPECT_EQ(red.name, "asset.red");
  EXPECT_NEAR(red.albedo.r, 0.8f, 1e-6f);
  EXPECT_NEAR(red.albedo.g, 0.1f, 1e-6f);
}

// A .glb named as the scene is a scene of its own: one shape named after the
// file's stem (characters outside identifiers become '_'), the file's camera,
// lights and materials, --set overrides included, and the import's errors name the file.
TEST_F(GltfImport, AGltfFileIsASceneOfItsOwn) {
  const fs::path asset = fs::path(DUO_SCENES_DIR).parent_path() / "tests/assets/lit-box.glb";
  fs::copy_file(asset, dir / "my lit.box.glb");
  const Scene scene = load_scene(dir / "my lit.box.glb", {{"lights.my_lit_box_sun.irradiance", "[1, 2, 3]"},
                                                          {"environment", R"({"type": "constant", "radiance": [0.1, 0.1, 0.1]})"}});
  ASSERT_EQ(scene.meshes.size(), 2u);
  EXPECT_EQ(scene.meshes[1].name, "my_lit_box.box");
  EXPECT_EQ(scene.materials[scene.meshes[1].material].type, MaterialType::MetallicRoughness);
  EXPECT_EQ(scene.camera.width, 640) << "the file's camera";
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_NEAR(scene.lights[0].irradiance.b, 3.0f, 1e-6f) << "--set reaches the file's light";
  EXPECT_NEAR(scene.environment.radiance.g, 0.1f, 1e-6f);
  std::ofstream(dir / "broken.glb") << "not a glb";
  try {
    load_scene(dir / "broken.glb");
    ADD_FAILURE() << "a broken .glb loads";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.glb"), std::string::npos) << e.what();
  }
}

// A glTF camera: the scene's when it names one or has none of its own; the
// size given, else 640 wide at the camera's aspect ratio.
TEST_F(GltfImport, CamerasAreTheScenesWhenNamedOrWhenItHasNone) {
  tinygltf::Model model = quad_model(true);
  tinygltf::Camera camera;
  camera.name = "view";
  camera.type = "perspective";
  camera.perspective.yfov = glm::radians(40.0);
  camera.perspective.aspectRatio = 2.0;
  camera.perspective.znear = 0.1;
  model.cameras.push_back(camera);
  tinygltf::Node holder;
  holder.camera = 0;
  holder.translation = {0, 1, 6};
  model.nodes.push_back(holder);
  model.scenes[0].nodes.push_back(2);
  write_model(model, dir / "cam.gltf", false);
  const std::string head = R"({"format": "duorender-scene", "version": 1, )";
  const std::string shapes = R"("shapes": [{"type": "gltf", "name": "prop", "file": "cam.gltf"}]})";
  const Scene implicit = load_scene(write_text(dir / "a.json", head + shapes));
  EXPECT_NEAR(implicit.camera.vfov_deg, 40.0f, 1e-4f);
  EXPECT_NEAR(glm::distance(implicit.camera.position, glm::vec3(0, 1, 6)), 0.0f, 1e-6f);
  EXPECT_NEAR(implicit.camera.look_at.z, 5.0f, 1e-6f) << "down the node's −Z";
  EXPECT_EQ(implicit.camera.width, 640);
  EXPECT_EQ(implicit.camera.height, 320);
  const Scene named =
      load_scene(write_text(dir / "b.json", head + R"("camera": {"gltf": "prop.view", "width": 100}, )" + shapes));
  EXPECT_EQ(named.camera.width, 100);
  EXPECT_EQ(named.camera.height, 50);
  // The CLI's --width on a scene whose camera is the file's.
  const Scene sized = load_scene(dir / "a.json", {{"camera.width", "200"}});
  EXPECT_EQ(sized.camera.width, 200);
  EXPECT_EQ(sized.camera.height, 100);
  EXPECT_NEAR(sized.camera.vfov_deg, 40.0f, 1e-4f);
  try {
    load_scene(write_text(dir / "c.json", head + R"("camera": {"gltf": "prop.other"}, )" + shapes));
    FAIL() << "an unknown glTF camera must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/camera/gltf: no glTF camera 'prop.other' (there are prop.view)"),
              std::string::npos)
        << e.what();
  }
  write_model(quad_model(true), dir / "nocam.gltf", false);
  EXPECT_THROW(load_scene(write_text(dir / "d.json", head + R"("shapes": [{"type": "gltf", "file": "nocam.gltf"}]})")),
               InputError)
      << "no camera anywhere";
}

// What the file holds but the scene cannot render is one warning naming each.
TEST_F(GltfImport, UnrenderedFeaturesAreNamedInAWarning) {
  tinygltf::Model model = quad_model(true);
  model.materials[0].pbrMetallicRoughness.metallicFactor = 1.0;
  tinygltf::Animation spin;  // its sampler's data is never read, only counted
  tinygltf::AnimationSampler sampler;
  sampler.input = model.meshes[0].primitives[0].indices;
  sampler.output = model.meshes[0].primitives[0].attributes.at("POSITION");
  spin.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = 0, channel.target_node = 0, channel.target_path = "translation";
  spin.channels.push_back(channel);
  model.animations.push_back(spin);
  tinygltf::Camera flat;
  flat.type = "orthographic";
  flat.orthographic.xmag = flat.orthographic.ymag = 1.0;
  flat.orthographic.zfar = 10.0;
  model.cameras.push_back(flat);
  tinygltf::Node holder;
  holder.camera = 0;
  model.nodes.push_back(holder);
  model.scenes[0].nodes.push_back(2);
  model.extensionsUsed.push_back("KHR_materials_clearcoat");
  write_model(model, dir / "rich.gltf", false);
  const Scene scene = load_scene(write_scene(dir, "rich.gltf"));
  ASSERT_EQ(scene.warnings.size(), 1u);
  const std::string& w = scene.warnings[0];
  EXPECT_NE(w.find("rich.gltf: present but not rendered: "), std::string::npos) << w;
  for (const char* feature : {"animations (1)",
                              "orthographic cameras (1)", "extension KHR_materials_clearcoat (1)"})
    EXPECT_NE(w.find(feature), std::string::npos) << feature << " in " << w;
  model = quad_model(true);
  model.materials[0].pbrMetallicRoughness.metallicFactor = 0.0;
  write_model(model, dir / "plain.gltf", false);
  EXPECT_TRUE(load_scene(write_scene(dir, "plain.gltf")).warnings.empty());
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
