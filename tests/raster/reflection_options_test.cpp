// reflection.* settings: defaults, and every bad value an InputError naming its key.
#include <gtest/gtest.h>

#include "common/util/error.h"
#include "raster/raster_renderer.h"
#include "raster/reflection/reflection_options.h"
#include "tests/support/scene_builders.h"

namespace duo::raster {
namespace {

std::string read_error(const std::vector<std::pair<std::string, nlohmann::json>>& values) {
  Settings s;
  for (const auto& [k, v] : values) s.set(k, v);
  try {
    ReflectionOptions::read(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReflectionOptions, DefaultIsTheAnalyticEnvironment) {
  Settings s;
  const ReflectionOptions o = ReflectionOptions::read(s);
  EXPECT_EQ(o.technique->name, "environment");
  EXPECT_EQ(o.to_string(), "environment");
}

TEST(ReflectionOptions, BadValuesNameTheirKey) {
  EXPECT_NE(read_error({{"reflection.technique", "ssr"}}).find("reflection.technique"), std::string::npos);
  for (int bad : {8, 4096})
    EXPECT_NE(read_error({{"reflection.technique", "cube_dynamic"}, {"reflection.resolution", bad}})
                  .find("reflection.resolution"), std::string::npos);
  EXPECT_NE(read_error({{"reflection.technique", "cube_static"}, {"reflection.cube_samples", 0}})
                .find("reflection.cube_samples"), std::string::npos);
  EXPECT_NE(read_error({{"reflection.technique", "cube_dynamic"}, {"reflection.probe", {1, 2}}})
                .find("reflection.probe"), std::string::npos);
  EXPECT_NE(read_error({{"reflection.technique", "cube_dynamic"}, {"reflection.parallax", true},
                        {"reflection.proxy_box", {0, 0, 0, 1, -1, 1}}})
                .find("reflection.proxy_box"), std::string::npos);
  EXPECT_NE(read_error({{"reflection.technique", "cube_dynamic"}, {"reflection.proxy_box", {0, 0, 0, 1, 1, 1}}})
                .find("reflection.proxy_box"), std::string::npos);  // without parallax
  EXPECT_NE(read_error({{"reflection.resolution", 64}}).find("reflection.resolution"), std::string::npos);  // unused
  EXPECT_NE(read_error({{"reflection.technique", "planar"}, {"reflection.parallax", true}}).find("reflection.parallax"),
            std::string::npos);
}

// Planar without a planar mirror is an error of the setting, before any drawing.
TEST(ReflectionOptions, PlanarNeedsAPlanarMirror) {
  Scene scene;
  test::add_mesh(scene, make_sphere(1.0f, 1), test::add_material(scene, test::mirror(glm::vec3(0.9f))), "ball");
  scene.camera = test::camera({0, 0, 4}, {0, 0, 0}, 16, 16);
  Settings s;
  s.set("reflection.technique", "planar");
  try {
    render(scene, s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reflection.technique=planar"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace duo::raster
