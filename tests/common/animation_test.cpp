// The scene format's animation: tracks parsed and checked, their values
// between keys (linear; a transform's rotation by slerp), and load_scene's
// frames posed by them with --set applied after.
#include <cmath>
#include <fstream>

#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/scene/animation.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

using Json = nlohmann::json;

Json scene_with(const Json& animation) {
  Json d = Json::parse(R"({"format": "duorender-scene", "version": 1,
    "camera": {"position": [0, 2, 6], "look_at": [0, 0, 0], "vfov_deg": 45, "width": 32, "height": 24},
    "materials": {"grey": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]}},
    "shapes": [{"type": "box", "name": "crate", "material": "grey", "size": [1, 1, 1],
                "transform": {"translate": [0, 0.5, 0], "rotate_deg": 0, "axis": [0, 1, 0]}}],
    "lights": [{"type": "directional", "name": "sun", "elevation_deg": 30, "irradiance": [2, 2, 2]}]})");
  d["animation"] = animation;
  return d;
}

const Json kTracks = {{"fps", 4},
                      {"duration_s", 2},
                      {"tracks",
                       {{"lights.sun.elevation_deg", {{0, 20}, {2, 4}}},
                        {"camera.position", {{0.5, {0, 2, 6}}, {1.5, {0, 2, 2}}}},
                        {"shapes.crate.transform",
                         {{0, {{"translate", {0, 0.5, 0}}, {"rotate_deg", 0}, {"axis", {0, 1, 0}}}},
                          {2, {{"translate", {4, 0.5, 0}}, {"rotate_deg", 90}, {"axis", {0, 1, 0}}}}}}}}};

std::string value_of(const std::vector<SceneOverride>& overrides, const std::string& key) {
  for (const SceneOverride& o : overrides)
    if (o.key == key) return o.value;
  return "";
}

TEST(Animation, FramesAndValuesBetweenKeys) {
  const Animation a = parse_animation(scene_with(kTracks), "anim.json");
  EXPECT_EQ(a.frames(), 8) << "2 s at 4 fps, frame f at f / 4 s";
  // Frame 4, t = 1 s: halfway on the sun and the crate, halfway on the camera (its keys 0.5 and 1.5 s).
  const std::vector<SceneOverride> at1 = frame_overrides(a, 4);
  EXPECT_DOUBLE_EQ(Json::parse(value_of(at1, "lights.sun.elevation_deg")).get<double>(), 12.0);
  EXPECT_DOUBLE_EQ(Json::parse(value_of(at1, "camera.position"))[2].get<double>(), 4.0);
  const Json t = Json::parse(value_of(at1, "shapes.crate.transform"));
  EXPECT_DOUBLE_EQ(t["translate"][0].get<double>(), 2.0);
  EXPECT_NEAR(t["rotate_deg"].get<double>(), 45.0, 1e-9) << "slerp: half of 0 to 90 degrees";
  EXPECT_NEAR(t["axis"][1].get<double>(), 1.0, 1e-12);
  // Before its first key a track holds its first value.
  EXPECT_DOUBLE_EQ(Json::parse(value_of(frame_overrides(a, 0), "camera.position"))[2].get<double>(), 6.0);
  // Slerp, not a lerp of angles and axes: halfway from 90° about +x to 90°
  // about +y is 2·acos(√(2/3)) = 70.53° about (1, 1, 0)/√2 (a lerp would say 90°).
  const Json turn = {{"fps", 1}, {"duration_s", 2},
                     {"tracks", {{"shapes.crate.transform",
                                  {{0, {{"rotate_deg", 90}, {"axis", {1, 0, 0}}}},
                                   {2, {{"rotate_deg", 90}, {"axis", {0, 1, 0}}}}}}}}};
  const Json half = Json::parse(frame_overrides(parse_animation(scene_with(turn), "a"), 1)[0].value);
  EXPECT_NEAR(half["rotate_deg"].get<double>(), glm::degrees(2.0 * std::acos(std::sqrt(2.0 / 3.0))), 1e-9);
  EXPECT_NEAR(half["axis"][0].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(half["axis"][1].get<double>(), std::sqrt(0.5), 1e-12);
}

TEST(Animation, BadTracksNameTheFileAndThePlace) {
  const auto error = [](const Json& animation) {
    try {
      parse_animation(scene_with(animation), "anim.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Json a = kTracks;
  a["fps"] = 0;
  EXPECT_NE(error(a).find("anim.json: /animation/fps: expected a finite number > 0"), std::string::npos) << error(a);
  a = kTracks;
  a["tracks"]["lights.sun.elevation_deg"] = {{1, 20}, {0.5, 4}};
  EXPECT_NE(error(a).find("/animation/tracks/lights.sun.elevation_deg/1/0: times must increase"), std::string::npos)
      << error(a);
  a = kTracks;
  a["tracks"]["camera.position"] = {{0, {0, 2, 6}}, {1, 3}};
  EXPECT_NE(error(a).find("/animation/tracks/camera.position/1/1: a different shape"), std::string::npos) << error(a);
  a = kTracks;
  a["tracks"]["shadow.bias"] = {{0, 1}};
  EXPECT_NE(error(a).find("/animation/tracks/shadow.bias: not a scene path"), std::string::npos) << error(a);
  a = kTracks;
  a["tracks"]["lights.sun.elevation_deg"] = {{3, 20}};
  EXPECT_NE(error(a).find("time outside [0, duration_s]"), std::string::npos) << error(a);
}

class AnimatedScene : public test::TempDirTest {};

TEST_F(AnimatedScene, FramesArePosedByTheTracksAndSetWins) {
  std::ofstream(dir / "anim.json") << scene_with(kTracks).dump();
  EXPECT_EQ(scene_frame_count(dir / "anim.json"), 8);
  const Scene first = load_scene(dir / "anim.json", {}, 0), middle = load_scene(dir / "anim.json", {}, 4);
  EXPECT_NEAR(first.camera.position.z, 6.0f, 1e-6f);
  EXPECT_NEAR(middle.camera.position.z, 4.0f, 1e-6f);
  // The crate moved 2 along x by frame 4: its bounds' centre with it.
  EXPECT_NEAR(middle.meshes[0].bounds().center().x - first.meshes[0].bounds().center().x, 2.0f, 1e-5f);
  // The sun at 12° (frame 4): its direction's y is −sin 12°.
  EXPECT_NEAR(middle.lights[0].direction.y, -std::sin(glm::radians(12.0f)), 1e-6f);
  const Scene fixed = load_scene(dir / "anim.json", {{"lights.sun.elevation_deg", "30"}}, 4);
  EXPECT_NEAR(fixed.lights[0].direction.y, -0.5f, 1e-6f) << "--set after the tracks";
  EXPECT_THROW(load_scene(dir / "anim.json", {}, 8), InputError);
  // Unposed (frame −1): the file's own values.
  EXPECT_NEAR(load_scene(dir / "anim.json").camera.position.z, 6.0f, 1e-6f);
}

}  // namespace
}  // namespace duo
