// Scene parameters (scenes/README.md): a directional light's elevation_deg +
// azimuth_deg, the top-level offset, and reaching both with --set.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const char* kBase = R"({
  "format": "duorender-scene", "version": 1,
  "camera": {"position": [0,1,5], "look_at": [0,0,0], "vfov_deg": 45, "width": 64, "height": 48},
  "materials": {"white": {"type": "diffuse", "albedo": [0.8,0.8,0.8]}},
  "shapes": [
    {"type": "quad", "name": "floor", "material": "white", "corners": [[-5,0,-5],[-5,0,5],[5,0,5],[5,0,-5]]},
    {"type": "sphere", "name": "ball", "material": "white", "subdivisions": 1, "transform": {"translate": [0,1,0]}}],
  "lights": [
    {"type": "directional", "name": "sun", "elevation_deg": 5, "azimuth_deg": 30, "irradiance": [3,3,3]},
    {"type": "point", "name": "bulb", "position": [1,2,3], "intensity": [1,1,1]},
    {"type": "spot", "name": "spot", "position": [0,4,0], "direction": [0,-1,0], "intensity": [1,1,1], "inner_deg": 10, "outer_deg": 20},
    {"type": "area", "name": "panel", "corners": [[-1,3,-1],[1,3,-1],[1,3,1],[-1,3,1]], "radiance": [1,1,1]}],
  "environment": {"type": "constant", "radiance": [0.1,0.1,0.12]} })";

class SceneParameters : public test::TempDirTest {
 protected:
  fs::path write(const Json& doc) {
    fs::path p = dir / "scene.json";
    std::ofstream(p) << doc.dump();
    return p;
  }
  std::string error_of(const Json& doc, const std::vector<SceneOverride>& overrides = {}) {
    try {
      load_scene(write(doc), overrides);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  void expect_error(const Json& doc, const std::string& path, const std::string& words,
                    const std::vector<SceneOverride>& overrides = {}) {
    const std::string message = error_of(doc, overrides);
    EXPECT_NE(message.find((dir / "scene.json").string() + ": " + path + ": "), std::string::npos) << message;
    EXPECT_NE(message.find(words), std::string::npos) << message;
  }
  static Json base() { return Json::parse(kBase); }
};

glm::vec3 travel(float elevation_deg, float azimuth_deg) {
  const float e = glm::radians(elevation_deg), a = glm::radians(azimuth_deg);
  return -glm::vec3(std::cos(e) * std::cos(a), std::sin(e), std::cos(e) * std::sin(a));
}

void expect_near(glm::vec3 a, glm::vec3 b, float tolerance = 1e-6f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST_F(SceneParameters, ElevationAndAzimuthGiveTheDirection) {
  // 5° up at azimuth 30°: the direction acne-grazing used to spell out.
  expect_near(load_scene(write(base())).lights[0].direction, {-0.86273f, -0.08716f, -0.49810f}, 1e-5f);
  Json doc = base();
  doc["lights"][0] = {{"type", "directional"}, {"name", "sun"}, {"elevation_deg", 90}, {"irradiance", {1, 1, 1}}};
  expect_near(load_scene(write(doc)).lights[0].direction, {0, -1, 0});
  doc["lights"][0]["elevation_deg"] = 0;  // azimuth defaults to 0: light from +x, travelling along −x
  expect_near(load_scene(write(doc)).lights[0].direction, {-1, 0, 0});
  doc["lights"][0]["azimuth_deg"] = 90;  // from +z
  expect_near(load_scene(write(doc)).lights[0].direction, {0, 0, -1});
  doc["lights"][0]["elevation_deg"] = 2;
  doc["lights"][0]["azimuth_deg"] = -135;
  const glm::vec3 d = load_scene(write(doc)).lights[0].direction;
  expect_near(d, travel(2, -135));
  EXPECT_NEAR(glm::length(d), 1.0f, 1e-6f);
}

TEST_F(SceneParameters, BadAnglesAreErrorsNamingThePath) {
  Json doc = base();
  doc["lights"][0]["direction"] = {0, -1, 0};
  expect_error(doc, "/lights/0/elevation_deg", "either direction or elevation_deg");
  doc = base();
  doc["lights"][0].erase("elevation_deg");
  doc["lights"][0]["direction"] = {0, -1, 0};
  expect_error(doc, "/lights/0/azimuth_deg", "either direction or elevation_deg");
  doc = base();
  doc["lights"][0].erase("elevation_deg");
  expect_error(doc, "/lights/0/elevation_deg", "missing");
  doc = base();
  doc["lights"][0]["elevation_deg"] = 91;
  expect_error(doc, "/lights/0/elevation_deg", "[-90, 90]");
  doc["lights"][0]["elevation_deg"] = "low";
  expect_error(doc, "/lights/0/elevation_deg", "");
  doc = base();
  doc["lights"][0]["azimuth_deg"] = 1000;
  expect_error(doc, "/lights/0/azimuth_deg", "[-360, 360]");
  doc = base();  // spot lights keep their direction: the angles are not one of their fields
  doc["lights"][2]["elevation_deg"] = 5;
  expect_error(doc, "/lights/2/elevation_deg", "unknown key");
}

TEST_F(SceneParameters, OffsetMovesEveryPositionAndTheCameraByExactlyTheOffset) {
  const Scene plain = load_scene(write(base()));
  const glm::dvec3 offset(1e5, -2.5, 1e6 + 0.25);
  Json doc = base();
  doc["offset"] = {offset.x, offset.y, offset.z};
  const Scene moved = load_scene(write(doc));
  const auto shifted = [&](glm::vec3 p) { return glm::vec3(glm::dvec3(p) + offset); };
  ASSERT_EQ(moved.meshes.size(), plain.meshes.size());
  ASSERT_EQ(moved.meshes.size(), 3u) << "floor, ball and the area light's quad";
  for (std::size_t m = 0; m < plain.meshes.size(); ++m) {
    ASSERT_EQ(moved.meshes[m].positions.size(), plain.meshes[m].positions.size());
    for (std::size_t i = 0; i < plain.meshes[m].positions.size(); ++i)
      EXPECT_EQ(moved.meshes[m].positions[i], shifted(plain.meshes[m].positions[i])) << m << " " << i;
    EXPECT_EQ(moved.meshes[m].normals, plain.meshes[m].normals);
  }
  EXPECT_EQ(moved.camera.position, shifted(plain.camera.position));
  EXPECT_EQ(moved.camera.look_at, shifted(plain.camera.look_at));
  EXPECT_EQ(moved.camera.up, plain.camera.up);
  EXPECT_EQ(moved.lights[0].direction, plain.lights[0].direction);
  EXPECT_EQ(moved.lights[1].position, shifted(plain.lights[1].position));
  EXPECT_EQ(moved.lights[2].position, shifted(plain.lights[2].position));
  EXPECT_EQ(moved.lights[2].direction, plain.lights[2].direction);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(moved.lights[3].corners[c], shifted(plain.lights[3].corners[c]));
  EXPECT_EQ(moved.meshes[2].positions.front(), moved.lights[3].corners[0]) << "the area quad stays on its light";

  doc["offset"] = 1e4;  // one number: all three axes
  const Scene uniform = load_scene(write(doc));
  EXPECT_EQ(uniform.camera.position, glm::vec3(1e4f, 1e4f + 1, 1e4f + 5));
}

TEST_F(SceneParameters, BadOffsetsAreErrorsNamingThePath) {
  Json doc = base();
  doc["offset"] = {1, 2};
  expect_error(doc, "/offset", "a number or [x, y, z]");
  doc["offset"] = "far";
  expect_error(doc, "/offset", "a number or [x, y, z]");
  doc["offset"] = {1, "x", 3};
  expect_error(doc, "/offset/1", "expected a number");
  doc["offset"] = {0, 0, 1e12};
  expect_error(doc, "/offset/2", "within");
  doc["offset"] = 0;
  expect_error(doc, "/offset", "", {{"offset", "1e10"}});
}

TEST_F(SceneParameters, OverridesReachTheParameters) {
  Json doc = base();
  Scene s = load_scene(write(doc), {{"lights.sun.elevation_deg", "2"}, {"scene.offset", "1e6"}});
  expect_near(s.lights[0].direction, travel(2, 30));
  EXPECT_EQ(s.lights[1].position, glm::vec3(1e6f + 1, 1e6f + 2, 1e6f + 3));
  s = load_scene(write(doc), {{"offset", "[1,2,3]"}});
  EXPECT_EQ(s.lights[1].position, glm::vec3(2, 4, 6));
  // A whole direction replaces the angles…
  s = load_scene(write(doc), {{"lights.sun.direction", "[0,-1,0]"}});
  expect_near(s.lights[0].direction, {0, -1, 0});
  // …and an angle on a light given by direction keeps that direction's bearing (or elevation).
  doc["lights"][0] = {{"type", "directional"}, {"name", "sun"}, {"direction", {-1, -1, 0}}, {"irradiance", {1, 1, 1}}};
  s = load_scene(write(doc), {{"lights.sun.elevation_deg", "10"}});
  expect_near(s.lights[0].direction, travel(10, 0));
  s = load_scene(write(doc), {{"lights.0.azimuth_deg", "90"}});
  expect_near(s.lights[0].direction, travel(45, 90));
  EXPECT_TRUE(is_scene_key("scene.offset"));
  EXPECT_TRUE(is_scene_key("offset"));
  EXPECT_FALSE(is_scene_key("scene.shadow.bias"));
}

TEST_F(SceneParameters, FarFromOriginIsAcneGrazingMovedByItsOffset) {
  const Scene near = load_scene(fs::path(DUO_SCENES_DIR) / "acne-grazing.json");
  const Scene far = load_scene(fs::path(DUO_SCENES_DIR) / "far-from-origin.json");
  ASSERT_EQ(far.meshes.size(), near.meshes.size());
  for (std::size_t m = 0; m < near.meshes.size(); ++m)
    for (std::size_t i = 0; i < near.meshes[m].positions.size(); ++i)
      ASSERT_EQ(far.meshes[m].positions[i], glm::vec3(glm::dvec3(near.meshes[m].positions[i]) + 1e5));
  EXPECT_EQ(far.camera.position, glm::vec3(1e5f, 1e5f + 6, 1e5f + 14));
  EXPECT_EQ(far.lights[0].direction, near.lights[0].direction);
  const Scene farther = load_scene(fs::path(DUO_SCENES_DIR) / "far-from-origin.json", {{"offset", "1e6"}});
  EXPECT_EQ(farther.camera.look_at, glm::vec3(1e6f));
  const Scene low = load_scene(fs::path(DUO_SCENES_DIR) / "acne-grazing.json", {{"lights.sun.elevation_deg", "2"}});
  expect_near(low.lights[0].direction, travel(2, 30));
}

}  // namespace
}  // namespace duo
