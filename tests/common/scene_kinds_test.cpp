// The scene format's light, material and environment kinds (area lights,
// sized lights, phong materials, equirect and sky environments): they load,
// area lights become emissive geometry after the shapes, and bad input names
// the file and JSON path.
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "tests/support/temp_dir.h"

#include "common/image/image_io.h"
#include "common/render/scene_description.h"
#include "common/scene/area_light.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"

namespace duo {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const char* kBase = R"({
  "format": "duorender-scene", "version": 1,
  "camera": {"position": [0,1,5], "look_at": [0,0,0], "vfov_deg": 45, "width": 32, "height": 32},
  "materials": {"white": {"type": "diffuse", "albedo": [0.8,0.8,0.8]},
                "shiny": {"type": "phong", "albedo": [0.5,0.4,0.3], "specular": [0.4,0.4,0.4], "exponent": 64}},
  "shapes": [
    {"type": "quad", "name": "floor", "material": "white", "corners": [[-5,0,-5],[-5,0,5],[5,0,5],[5,0,-5]]},
    {"type": "sphere", "name": "ball", "material": "shiny", "subdivisions": 1}],
  "lights": [
    {"type": "area", "name": "panel", "corners": [[-1,3,-1],[1,3,-1],[1,3,1],[-1,3,1]], "radiance": [4,4,4]},
    {"type": "directional", "name": "sun", "direction": [0,-1,0], "irradiance": [1,1,1], "angular_radius_deg": 0.27},
    {"type": "point", "name": "bulb", "position": [0,2,0], "intensity": [1,1,1], "radius": 0.1},
    {"type": "spot", "name": "spot", "position": [0,2,0], "direction": [0,-1,0], "intensity": [1,1,1],
     "inner_deg": 10, "outer_deg": 20, "radius": 0.05}],
  "environment": {"type": "sky", "sun_direction": [0,1,1]} })";

class SceneKinds : public test::TempDirTest {
 protected:

  fs::path write(const Json& doc) {
    fs::path p = dir / "scene.json";
    std::ofstream(p) << doc.dump();
    return p;
  }
  std::string error_of(const Json& doc) {
    try {
      load_scene(write(doc));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  void expect_error(Json doc, const std::string& path, const std::string& words) {
    const std::string message = error_of(doc);
    EXPECT_NE(message.find((dir / "scene.json").string() + ": " + path + ": "), std::string::npos) << message;
    EXPECT_NE(message.find(words), std::string::npos) << message;
  }
};

TEST_F(SceneKinds, EveryKindLoads) {
  const Scene s = load_scene(write(Json::parse(kBase)));
  ASSERT_EQ(s.lights.size(), 4u);
  const Light& panel = s.lights[0];
  EXPECT_EQ(panel.type, LightType::Area);
  EXPECT_FALSE(panel.two_sided);
  EXPECT_FLOAT_EQ(panel.radiance.x, 4.0f);
  EXPECT_FLOAT_EQ(panel.area, 4.0f);
  EXPECT_TRUE(panel.flat);
  EXPECT_NEAR(glm::distance(panel.position, glm::vec3(0, 3, 0)), 0.0f, 1e-6f);
  // Corners wound counter-clockwise seen from below: the panel faces −y.
  EXPECT_NEAR(glm::distance(panel.direction, glm::vec3(0, -1, 0)), 0.0f, 1e-6f);
  EXPECT_EQ(panel.mesh, 2);  // after the floor and the ball
  EXPECT_FLOAT_EQ(s.lights[1].angular_radius_deg, 0.27f);
  EXPECT_FLOAT_EQ(s.lights[2].radius, 0.1f);
  EXPECT_FLOAT_EQ(s.lights[3].radius, 0.05f);

  const Material& shiny = s.materials[s.meshes[1].material];
  EXPECT_EQ(shiny.type, MaterialType::Phong);
  EXPECT_FLOAT_EQ(shiny.specular.y, 0.4f);
  EXPECT_FLOAT_EQ(shiny.exponent, 64.0f);

  EXPECT_EQ(s.environment.type, EnvironmentType::Sky);
  EXPECT_NEAR(glm::length(s.environment.sun_direction), 1.0f, 1e-6f);
}

TEST_F(SceneKinds, AreaLightsBecomeEmissiveMeshesAfterTheShapes) {
  Json doc = Json::parse(kBase);
  doc["lights"].push_back(
      {{"type", "area"}, {"name", "back"}, {"corners", {{-1, 0, -4}, {1, 0, -4}, {1, 2, -4}, {-1, 2, -4}}},
       {"radiance", {1, 2, 3}}, {"two_sided", true}});
  const Scene s = load_scene(write(doc));
  ASSERT_EQ(s.meshes.size(), 4u);  // floor, ball, then the two area lights in light order
  for (std::size_t i = 0; i < s.meshes.size(); ++i) EXPECT_EQ(s.meshes[i].object_id, i + 1);
  EXPECT_EQ(s.meshes[2].name, "light.panel");
  EXPECT_EQ(s.meshes[3].name, "light.back");
  EXPECT_TRUE(s.lights[4].two_sided);
  ASSERT_EQ(s.materials.size(), 4u);
  const Material& emitter = s.materials[s.meshes[3].material];
  EXPECT_EQ(emitter.name, "light.back");
  EXPECT_EQ(emitter.type, MaterialType::Emissive);
  EXPECT_EQ(emitter.radiance, glm::vec3(1, 2, 3));
  EXPECT_EQ(s.meshes[3].triangles.size(), 2u);
  EXPECT_NEAR(s.meshes[3].normals[0].z, 1.0f, 1e-6f);
  EXPECT_EQ(s.lights[4].mesh, 3);
  EXPECT_EQ(s.meshes[3].area_light, 4);
}

// Every emitter is a light: an emissive shape becomes a two-sided area light
// named after it, summarised from its mesh, after the scene file's lights.
TEST_F(SceneKinds, EmissiveShapesBecomeAreaLights) {
  Json doc = Json::parse(kBase);
  doc["materials"]["glow"] = {{"type", "emissive"}, {"radiance", {2, 3, 4}}};
  doc["shapes"].push_back({{"type", "box"}, {"name", "lamp"}, {"material", "glow"}, {"size", {2, 1, 1}},
                           {"transform", {{"translate", {0, 5, 0}}}}});
  doc["shapes"].push_back({{"type", "quad"}, {"name", "card"}, {"material", "glow"},
                           {"corners", {{0, 0, 0}, {0, 0, 3}, {3, 0, 3}, {3, 0, 0}}}});
  const Scene s = load_scene(write(doc));
  ASSERT_EQ(s.lights.size(), 6u);
  const Light& lamp = s.lights[4];
  EXPECT_EQ(lamp.name, "lamp");
  EXPECT_EQ(lamp.type, LightType::Area);
  EXPECT_TRUE(lamp.two_sided);
  EXPECT_FALSE(lamp.flat);
  EXPECT_EQ(lamp.radiance, glm::vec3(2, 3, 4));
  EXPECT_FLOAT_EQ(lamp.area, 2 * (2 + 2 + 1));
  EXPECT_NEAR(glm::distance(lamp.position, glm::vec3(0, 5, 0)), 0.0f, 1e-5f);
  EXPECT_EQ(s.meshes[std::size_t(lamp.mesh)].name, "lamp");
  EXPECT_EQ(s.meshes[std::size_t(lamp.mesh)].area_light, 4);
  const Light& card = s.lights[5];
  EXPECT_TRUE(card.flat);
  EXPECT_FLOAT_EQ(card.area, 9.0f);
  EXPECT_NEAR(std::fabs(card.direction.y), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(card.position, glm::vec3(1.5f, 0, 1.5f)), 0.0f, 1e-5f);
  // A light of that name already: refused, naming the shape.
  doc["lights"][0]["name"] = "lamp";
  EXPECT_NE(error_of(doc).find("emissive shape 'lamp'"), std::string::npos) << error_of(doc);
}

// What compare reads back of a render's lights: an area light's summary, so
// the shadow metrics judge facing pixels from the same stand-in.
TEST_F(SceneKinds, AnAreaLightsSummaryRoundTripsThroughTheImageMetadata) {
  const Scene s = load_scene(write(Json::parse(kBase)));
  Image image(1, 1, {"R", "G", "B"});
  describe_scene(s, image);
  const std::optional<SceneDescription> d = read_scene_description(image);
  ASSERT_TRUE(d.has_value());
  ASSERT_EQ(d->lights.size(), s.lights.size());
  const Light& panel = d->lights[0];
  EXPECT_EQ(panel.type, LightType::Area);
  EXPECT_EQ(panel.position, s.lights[0].position);
  EXPECT_EQ(panel.direction, s.lights[0].direction);
  EXPECT_EQ(panel.radiance, s.lights[0].radiance);
  EXPECT_EQ(panel.area, s.lights[0].area);
  EXPECT_EQ(panel.flat, s.lights[0].flat);
  EXPECT_EQ(panel.two_sided, s.lights[0].two_sided);
}

TEST_F(SceneKinds, BadInputNamesFileAndJsonPath) {
  const Json base = Json::parse(kBase);
  auto with = [&](const std::string& pointer, const Json& value) {
    Json doc = base;
    doc[Json::json_pointer(pointer)] = value;
    return doc;
  };
  expect_error(with("/lights/0/corners", {{0, 3, 0}, {1, 3, 0}, {2, 3, 0}, {3, 3, 0}}), "/lights/0/corners",
               "zero area");
  expect_error(with("/lights/0/corners", {{0, 3, 0}}), "/lights/0/corners", "4 points");
  expect_error(with("/lights/0/radiance", {1, -1, 1}), "/lights/0/radiance", ">= 0");
  expect_error(with("/lights/0/two_sided", 1), "/lights/0/two_sided", "true or false");
  expect_error(with("/lights/0/intensity", {1, 1, 1}), "/lights/0/intensity", "unknown key");
  expect_error(with("/lights/1/angular_radius_deg", 10), "/lights/1/angular_radius_deg", "[0, 10)");
  expect_error(with("/lights/1/angular_radius_deg", -1), "/lights/1/angular_radius_deg", "[0, 10)");
  expect_error(with("/lights/1/radius", 1), "/lights/1/radius", "unknown key");
  expect_error(with("/lights/2/radius", -0.5), "/lights/2/radius", ">= 0");
  expect_error(with("/lights/3/radius", -0.5), "/lights/3/radius", ">= 0");
  expect_error(with("/materials/shiny/exponent", 0), "/materials/shiny/exponent", "> 0");
  expect_error(with("/materials/shiny/specular", {0.6, 0.4, 0.4}), "/materials/shiny/specular",
               "albedo + specular must be <= 1");
  expect_error(with("/materials/shiny/specular", {1.2, 0, 0}), "/materials/shiny/specular", "[0, 1]");
  expect_error(with("/materials/shiny/reflectance", {1, 1, 1}), "/materials/shiny/reflectance", "unknown key");
  expect_error(with("/environment", {{"type", "sky"}}), "/environment/sun_direction", "missing field");
  expect_error(with("/environment/sun_direction", {0, 0, 0}), "/environment/sun_direction", "zero length");
  expect_error(with("/environment", {{"type", "equirect"}, {"file", "missing.exr"}}), "/environment/file",
               "missing.exr");
  expect_error(with("/environment", {{"type", "equirect"}, {"file", "map.png"}}), "/environment/file",
               ".exr or .hdr");
}

TEST_F(SceneKinds, EquirectMapLoadsRelativeToTheScene) {
  Image map(8, 4, {"R", "G", "B"});
  for (float& v : map.data()) v = 0.5f;
  fs::create_directories(dir / "maps");
  write_image(map, dir / "maps" / "sky.exr");
  Json doc = Json::parse(kBase);
  doc["environment"] = {{"type", "equirect"}, {"file", "maps/sky.exr"}, {"rotation_deg", 90}, {"scale", 2}};
  const Scene s = load_scene(write(doc));
  EXPECT_EQ(s.environment.type, EnvironmentType::Equirect);
  ASSERT_TRUE(s.environment.equirect);
  EXPECT_EQ(s.environment.equirect->width(), 8);
  EXPECT_FLOAT_EQ(s.environment.rotation_deg, 90.0f);
  EXPECT_FLOAT_EQ(s.environment.scale, 2.0f);

  doc["environment"]["scale"] = -1;
  expect_error(doc, "/environment/scale", ">= 0");
  doc["environment"]["scale"] = 1;
  doc["environment"]["tint"] = 1;
  expect_error(doc, "/environment/tint", "unknown key");
}

}  // namespace
}  // namespace duo
