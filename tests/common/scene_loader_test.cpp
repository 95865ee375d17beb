// Scene parsing: the bundled scene loads, and every kind of bad input gives one
// InputError naming the file, the JSON path and what is wrong.
#include <fstream>
#include <map>

#include <unistd.h>

#include <gtest/gtest.h>

#include "common/report/png_codec.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

void write_test_png(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> png = encode_png(Rgb8Image{1, 1, {200, 30, 30}});
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
}

namespace fs = std::filesystem;

const char* kValid = R"({
  "format": "duorender-scene", "version": 1,
  "camera": {"position": [0,1,5], "look_at": [0,0,0], "up": [0,1,0], "vfov_deg": 45, "width": 64, "height": 48},
  "materials": {"white": {"type": "diffuse", "albedo": [0.8,0.8,0.8]}},
  "shapes": [
    {"type": "quad", "name": "floor", "material": "white", "corners": [[-5,0,-5],[-5,0,5],[5,0,5],[5,0,-5]]},
    {"type": "sphere", "name": "ball", "material": "white", "subdivisions": 2, "transform": {"translate": [0,1,0]}}],
  "lights": [ {"type": "directional", "name": "sun", "direction": [-1,-1,-0.5], "irradiance": [3,3,3]} ],
  "environment": {"type": "constant", "radiance": [0.1,0.1,0.12]} })";

class SceneFile : public test::TempDirTest {
 protected:

  fs::path write(const std::string& text, const std::string& name = "scene.json") {
    fs::path p = dir / name;
    std::ofstream(p) << text;
    return p;
  }
  // The document kValid with one JSON-pointer location replaced (or removed when value is discarded).
  fs::path variant(const std::string& pointer, const nlohmann::json& value) {
    nlohmann::json doc = nlohmann::json::parse(kValid);
    if (value.is_discarded()) {
      nlohmann::json::json_pointer ptr(pointer);
      doc[ptr.parent_pointer()].erase(ptr.back());
    } else {
      doc[nlohmann::json::json_pointer(pointer)] = value;
    }
    return write(doc.dump());
  }
  // Loads and returns the InputError message ("" when it loaded).
  std::string error_of(const fs::path& p, const std::vector<SceneOverride>& overrides = {}) {
    try {
      load_scene(p, overrides);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

const nlohmann::json kRemove = nlohmann::json::value_t::discarded;

TEST_F(SceneFile, ValidSceneFlattensEveryShapeWithObjectIds) {
  Scene s = load_scene(write(kValid));
  EXPECT_EQ(s.camera.width, 64);
  EXPECT_EQ(s.camera.height, 48);
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.meshes[0].name, "floor");
  EXPECT_EQ(s.meshes[0].object_id, 1u);
  EXPECT_EQ(s.meshes[1].object_id, 2u);
  EXPECT_EQ(s.meshes[1].triangles.size(), 20u * 16u);  // icosphere, 2 subdivisions
  // The transform moved the unit sphere up by 1.
  EXPECT_NEAR(s.meshes[1].bounds().center().y, 1.0f, 1e-5f);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_NEAR(glm::length(s.lights[0].direction), 1.0f, 1e-6f);  // normalised on load
  EXPECT_FLOAT_EQ(s.environment.radiance.z, 0.12f);
}

TEST_F(SceneFile, BundledCornellBoxLoads) {
  Scene s = load_scene(fs::path(DUO_SCENES_DIR) / "cornell-box.json");
  EXPECT_EQ(s.meshes.size(), 16u);  // 15 shapes and the light's quad
  ASSERT_EQ(s.lights.size(), 1u);
  const Light& light = s.lights[0];
  EXPECT_EQ(light.type, LightType::Area);
  EXPECT_EQ(light.name, "ceiling");
  EXPECT_EQ(light.radiance, glm::vec3(17, 12, 4));  // the measured data's
  EXPECT_FLOAT_EQ(light.area, 130.0f * 105.0f);
  EXPECT_EQ(light.direction, glm::vec3(0, -1, 0));  // one-sided, facing the floor
  EXPECT_FALSE(light.two_sided);
  EXPECT_EQ(light.mesh, 15);
  EXPECT_NEAR(s.bounds().max.y, 548.8f, 1e-3f);
}

struct BadCase {
  const char* pointer;
  nlohmann::json value;
  const char* expected_path;
  const char* expected_words;
};

TEST_F(SceneFile, EachBadInputNamesFileAndJsonPath) {
  const std::vector<BadCase> cases = {
      {"/lights/0/direction", {0, 0}, "/lights/0/direction", "array of 3 numbers"},
      {"/lights/0/direction", {0, 0, 0}, "/lights/0/direction", "zero length"},
      {"/lights/0/direction", "up", "/lights/0/direction", "array of 3 numbers"},
      {"/lights/0/colour", {1, 1, 1}, "/lights/0/colour", "unknown key"},
      {"/lights/0/type", "laser", "/lights/0/type", "unknown light type"},
      {"/lights/0/irradiance", kRemove, "/lights/0/irradiance", "missing field"},
      {"/lights/0/irradiance", {1, -1, 1}, "/lights/0/irradiance", ">= 0"},
      {"/lights/0/name", "sun light", "/lights/0/name", "letters, digits"},
      {"/camera/width", 0, "/camera/width", "[1, 16384]"},
      {"/camera/height", -5, "/camera/height", "[1, 16384]"},
      {"/camera/width", 100000, "/camera/width", "[1, 16384]"},
      {"/camera/width", 64.5, "/camera/width", "integer"},
      {"/camera/vfov_deg", 0, "/camera/vfov_deg", "(0, 180)"},
      {"/camera/look_at", {0, 1, 5}, "/camera/look_at", "equals position"},
      {"/camera", kRemove, "/camera", "missing field"},
      {"/materials/white/albedo", {1.5, 0, 0}, "/materials/white/albedo", "[0, 1]"},
      {"/materials/white/type", "glass", "/materials/white/type", "unknown material type"},
      {"/shapes/1/material", "black", "/shapes/1/material", "unknown material 'black'"},
      {"/shapes/1/radius", 0, "/shapes/1/radius", "> 0"},
      {"/shapes/1/subdivisions", 99, "/shapes/1/subdivisions", "[0, 8]"},
      {"/shapes/1/transform/scale", 0, "/shapes/1/transform/scale", "non-zero"},
      {"/shapes/1/transform/spin", 3, "/shapes/1/transform/spin", "unknown key"},
      {"/shapes/0/corners", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, "/shapes/0/corners", "zero area"},
      {"/shapes/0/corners/2", {0, 0}, "/shapes/0/corners/2", "array of 3 numbers"},
      {"/shapes/0/type", "torus", "/shapes/0/type", "unknown shape type"},
      {"/shapes/0/name", "ball", "/shapes/1/name", "duplicate shape name"},
      {"/shapes", nlohmann::json::array(), "/shapes", "non-empty array"},
      {"/environment/type", "gradient", "/environment/type", "unknown environment type"},
      {"/format", "pbrt", "/format", "duorender-scene"},
      {"/version", 2, "/version", "unsupported version"},
      {"/extra", 1, "/extra", "unknown key"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(std::string(c.pointer) + " = " + c.value.dump());
    const fs::path p = variant(c.pointer, c.value);
    const std::string message = error_of(p);
    EXPECT_NE(message.find(p.string() + ": " + c.expected_path + ": "), std::string::npos) << message;
    EXPECT_NE(message.find(c.expected_words), std::string::npos) << message;
  }
}

TEST_F(SceneFile, NonFiniteNumbersAreRejected) {
  // Beyond float range: it would become an infinity in the flattened scene.
  std::string text = kValid;
  text.replace(text.find("\"irradiance\": [3,3,3]"), 21, "\"irradiance\": [3,1e39,3]");
  const std::string message = error_of(write(text));
  EXPECT_NE(message.find("/lights/0/irradiance/1: number is not finite"), std::string::npos) << message;

  // JSON has no NaN literal, and 1e999 overflows a double: both are invalid JSON.
  text = kValid;
  text.replace(text.find("\"irradiance\": [3,3,3]"), 21, "\"irradiance\": [3,1e999,3]");
  EXPECT_NE(error_of(write(text)).find("invalid JSON"), std::string::npos);

  text = kValid;
  text.replace(text.find("\"irradiance\": [3,3,3]"), 21, "\"irradiance\": [3,NaN,3]");
  EXPECT_NE(error_of(write(text)).find("invalid JSON"), std::string::npos);
}

TEST_F(SceneFile, MalformedJsonNamesLineAndColumn) {
  const fs::path p = write("{\n  \"format\": \"duorender-scene\",\n  \"version\": 1,,\n}");
  const std::string message = error_of(p);
  EXPECT_NE(message.find(p.string() + ": invalid JSON"), std::string::npos) << message;
  EXPECT_NE(message.find("line 3"), std::string::npos) << message;
}

TEST_F(SceneFile, MissingFileAndDirectoryAreClearErrors) {
  EXPECT_NE(error_of(dir / "nope.json").find("nope.json: no such file"), std::string::npos);
  EXPECT_NE(error_of(dir).find("not a regular file"), std::string::npos);
}

TEST_F(SceneFile, ObjMeshesResolveRelativeToTheSceneFile) {
  fs::create_directories(dir / "meshes");
  std::ofstream(dir / "meshes" / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";
  nlohmann::json doc = nlohmann::json::parse(kValid);
  doc["shapes"][1] = {{"type", "mesh"}, {"name", "tri"}, {"material", "white"}, {"obj", "meshes/tri.obj"}};
  Scene s = load_scene(write(doc.dump()));
  ASSERT_EQ(s.meshes[1].triangles.size(), 2u);
  EXPECT_NEAR(s.meshes[1].normals[0].z, 1.0f, 1e-6f);  // flat normal of a counter-clockwise face

  doc["shapes"][1]["obj"] = "meshes/missing.obj";
  const fs::path p = write(doc.dump());
  const std::string message = error_of(p);
  EXPECT_NE(message.find(p.string() + ": /shapes/1/obj: "), std::string::npos) << message;
  EXPECT_NE(message.find("missing.obj"), std::string::npos) << message;

  EXPECT_NE(message.find("missing.obj: OBJ: no such file"), std::string::npos) << message;

  // A directory where the mesh should be.
  doc["shapes"][1]["obj"] = "meshes";
  const std::string directory = error_of(write(doc.dump()));
  EXPECT_NE(directory.find("/shapes/1/obj: "), std::string::npos) << directory;
  EXPECT_NE(directory.find("meshes: OBJ: a directory, not a file"), std::string::npos) << directory;

  // An unreadable file (not testable as root, who reads everything).
  if (::geteuid() != 0) {
    std::ofstream(dir / "meshes" / "locked.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    fs::permissions(dir / "meshes" / "locked.obj", fs::perms::none);
    doc["shapes"][1]["obj"] = "meshes/locked.obj";
    const std::string locked = error_of(write(doc.dump()));
    EXPECT_NE(locked.find(p.string() + ": /shapes/1/obj: "), std::string::npos) << locked;
    fs::permissions(dir / "meshes" / "locked.obj", fs::perms::owner_all);
  }

  std::ofstream(dir / "meshes" / "bad.obj") << "v 0 0 0\nf 1 7 9\n";
  doc["shapes"][1]["obj"] = "meshes/bad.obj";
  EXPECT_NE(error_of(write(doc.dump())).find("/shapes/1/obj: "), std::string::npos);
}

// A `mesh` shape without `material` takes its OBJ's mtllib: one object per
// material, named <shape>.<material>, Kd diffuse, Ks + Ns Blinn-Phong (scaled
// to Kd + Ks ≤ 1), Ke an emitter; faces without usemtl <shape>.default; a
// texture map it cannot render (map_Ks; map_Kd without vt) is named in a warning.
TEST_F(SceneFile, ObjMeshesWithoutAMaterialTakeTheirMtllib) {
  write_test_png(dir / "red.png");
  std::ofstream(dir / "parts.mtl") << "newmtl red\nKd 0.8 0.1 0.1\nmap_Ks red.png\nmap_Kd red.png\n"
                                      "newmtl shiny\nKd 0.6 0.6 0.6\nKs 0.6 0.6 0.6\nNs 64\n"
                                      "newmtl glow\nKd 0 0 0\nKe 2 2 1\n";
  std::ofstream(dir / "parts.obj") << "mtllib parts.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                      "f 1 2 3\nusemtl red\nf 2 4 3\nusemtl shiny\nf 1 2 4\nusemtl glow\nf 1 4 3\n";
  nlohmann::json doc = nlohmann::json::parse(kValid);
  doc["shapes"] = nlohmann::json::array({{{"type", "mesh"}, {"name", "parts"}, {"obj", "parts.obj"}}});
  const Scene s = load_scene(write(doc.dump()));
  ASSERT_EQ(s.meshes.size(), 4u);
  std::map<std::string, const TriangleMesh*> by_name;
  for (const TriangleMesh& m : s.meshes) by_name[m.name] = &m;
  for (const char* part : {"parts.red", "parts.shiny", "parts.glow", "parts.default"}) {
    ASSERT_TRUE(by_name.count(part)) << part;
    EXPECT_EQ(by_name[part]->triangles.size(), 1u) << part;
  }
  for (std::size_t i = 0; i < s.meshes.size(); ++i) EXPECT_EQ(s.meshes[i].object_id, i + 1);
  const Material& red = s.materials[by_name["parts.red"]->material];
  EXPECT_EQ(red.type, MaterialType::Diffuse);
  EXPECT_NEAR(red.albedo.r, 0.8f, 1e-6f);
  const Material& shiny = s.materials[by_name["parts.shiny"]->material];
  EXPECT_EQ(shiny.type, MaterialType::Phong);
  EXPECT_NEAR(shiny.albedo.r + shiny.specular.r, 1.0f, 1e-6f) << "0.6 + 0.6 scaled to 1";
  EXPECT_NEAR(shiny.exponent, 64.0f, 1e-6f);
  EXPECT_EQ(s.materials[by_name["parts.glow"]->material].type, MaterialType::Emissive);
  EXPECT_NEAR(s.materials[by_name["parts.glow"]->material].radiance.r, 2.0f, 1e-6f);
  EXPECT_EQ(s.materials[by_name["parts.default"]->material].albedo, glm::vec3(1.0f));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("other texture maps"), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("map_Kd without vt texture coordinates"), std::string::npos) << s.warnings[0];
  EXPECT_FALSE(red.base_color_map) << "no vt: nothing to map by";

  std::ofstream(dir / "bare.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  doc["shapes"][0]["obj"] = "bare.obj";
  const std::string bare = error_of(write(doc.dump()));
  EXPECT_NE(bare.find("/shapes/0/material: missing field"), std::string::npos) << bare;
  std::ofstream(dir / "lost.obj") << "mtllib lost.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n";
  doc["shapes"][0]["obj"] = "lost.obj";
  const std::string lost = error_of(write(doc.dump()));
  EXPECT_NE(lost.find("/shapes/0/obj: "), std::string::npos) << lost;
  EXPECT_NE(lost.find("lost.mtl"), std::string::npos) << lost;
}

TEST_F(SceneFile, OverridesAddressLightsAndShapesByName) {
  const fs::path p = write(kValid);
  Scene s = load_scene(p, {{"camera.width", "32"},
                           {"lights.sun.direction", "[0,-2,0]"},
                           {"shapes.ball.transform.translate", "[0,3,0]"},
                           {"materials.white.albedo", "[0.5,0.5,0.5]"},
                           {"lights.0.irradiance", "[1,2,3]"}});
  EXPECT_EQ(s.camera.width, 32);
  EXPECT_NEAR(s.lights[0].direction.y, -1.0f, 1e-6f);
  EXPECT_NEAR(s.meshes[1].bounds().center().y, 3.0f, 1e-5f);
  EXPECT_FLOAT_EQ(s.materials[0].albedo.x, 0.5f);
  EXPECT_FLOAT_EQ(s.lights[0].irradiance.z, 3.0f);
}

TEST_F(SceneFile, BadOverridesAreErrors) {
  const fs::path p = write(kValid);
  EXPECT_NE(error_of(p, {{"lights.moon.direction", "[0,-1,0]"}}).find("nothing named 'moon'"), std::string::npos);
  EXPECT_NE(error_of(p, {{"camera.zoom", "2"}}).find("/camera/zoom: unknown key"), std::string::npos);
  EXPECT_NE(error_of(p, {{"camera.width", "wide"}}).find("/camera/width: expected an integer"), std::string::npos);
  EXPECT_NE(error_of(p, {{"lights.3.name", "x"}}).find("out of range"), std::string::npos);
  EXPECT_NE(error_of(p, {{"camera.width.x", "1"}}).find("'width' is not an object or array"), std::string::npos);
}

}  // namespace
}  // namespace duo

namespace duo {
namespace {

// Every bundled scene is valid and has geometry and a camera the backends
// accept: a scene file that stops loading (a renamed key, a typo) fails here
// rather than in a user's first command.
TEST(BundledScenes, EveryOneLoads) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(DUO_SCENES_DIR)) {
    if (entry.path().extension() != ".json") continue;
    ++scenes;
    Scene s;
    ASSERT_NO_THROW(s = load_scene(entry.path())) << entry.path();
    EXPECT_GT(s.triangle_count(), 0u) << entry.path();
    EXPECT_GT(s.camera.width, 0) << entry.path();
  }
  EXPECT_GE(scenes, 4) << "cornell-box, acne-grazing, ao-crevices, mirror-room";
}

}  // namespace
}  // namespace duo

namespace duo {
namespace {

// The scaling scene's sphere_grid: at least the triangles asked for and less
// than one more sphere's worth (1280), all on the floor plane's upper side;
// counts outside 10k … 10M name the JSON path.
TEST(SphereGrid, MakesTheTriangleCountAskedForWithinOneSphere) {
  const std::filesystem::path complex = std::filesystem::path(DUO_SCENES_DIR) / "complex.json";
  for (const long long n : {10000LL, 123456LL, 1000000LL}) {
    const Scene s = load_scene(complex, {{"shapes.spheres.triangles", std::to_string(n)}});
    const TriangleMesh& grid = s.meshes.at(1);
    EXPECT_GE((long long)grid.triangles.size(), n);
    EXPECT_LT((long long)grid.triangles.size(), n + 1280);
    EXPECT_GE(grid.bounds().min.y, -1e-5f);
  }
  for (const char* bad : {"9999", "10000001", "20000.5"}) {
    try {
      load_scene(complex, {{"shapes.spheres.triangles", bad}});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("/shapes/1/triangles"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace duo
