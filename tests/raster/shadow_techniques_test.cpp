// The shadow techniques of raster/shadow/shadow_options.h rendered: every
// depth format with and without reversed-Z, caster culling, each bias method
// alone at grazing light, the slope-bias clamp on both of its paths, the
// filters' fractional visibility and PCSS's penumbra against the light's
// size. Scenes are small (64²–160²) so the suite stays quick on llvmpipe.
// Each bound says why it is what it is and what was measured when written
// (llvmpipe, Mesa 22.3.6).
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <filesystem>

#include "common/scene/scene_loader.h"
#include "common/scene/shapes.h"
#include "common/util/error.h"
#include "raster/raster_renderer.h"
#include "raster/shadow/shadow_options.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

using test::SettingList;

// Pixels of `image` whose visibility.<light> lies strictly between 0 and 1.
int fractional_pixels(const Image& image, const std::string& light) {
  const int c = image.channel("visibility." + light);
  int count = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const float v = image.at(x, y, c);
      count += v > 0.0f && v < 1.0f;
    }
  return count;
}

// Lights from the upper left (−x) over test::box_over_plane: its shadow falls on the ground at +x.
const Light kSun = test::directional("sun", {1.0f, -1.0f, 0.2f}, glm::vec3(3.0f));
const Light kSpot = test::spot("spot", {-2.5f, 6.0f, 0.3f}, {3, -6, -0.3f}, glm::vec3(50.0f), 35.0f, 50.0f);
const Light kBulb = test::point("bulb", {-2.5f, 5.0f, 0.3f}, glm::vec3(50.0f));

// With the default settings spelled out the frame is the same: the defaults
// are the configuration the renderer had before the techniques were added
// (checked bit for bit against renders made before the change, by hand).
TEST(RasterShadowTechniques, DefaultsAreTheLegacyConfiguration) {
  for (const Light& light : {kSun, kBulb}) {
    const Scene scene = test::box_over_plane(light, 64);
    const RenderResult implicit = test::render_raster(scene, {});
    const RenderResult explicit_ = test::render_raster(scene, {{"shadow.bias", "slope"},
                                                       {"shadow.polygon_offset_factor", 2},
                                                       {"shadow.polygon_offset_units", 4},
                                                       {"shadow.filter", "hard"},
                                                       {"shadow.depth_format", "unorm24"},
                                                       {"shadow.reversed_z", false},
                                                       {"shadow.cull", "none"},
                                                       {"shadow.resolution", 2048}});
    EXPECT_EQ(implicit.image.data(), explicit_.image.data()) << light.name;
    EXPECT_EQ(implicit.image.metadata.at("raster.shadow"), explicit_.image.metadata.at("raster.shadow"));
  }
}

// Each depth format, standard and reversed, for an orthographic, a
// perspective and a cube map: the box's shadow agrees with the exact ray
// cast away from edges (no acne, no leak), and a lone lit plane stays
// entirely lit. 1024² maps; the comparison's edge band is fitted to them.
TEST(RasterShadowTechniques, EveryDepthFormatAndReversedZRendersClean) {
  constexpr int kResolution = 1024;
  for (const char* format : {"unorm16", "unorm24", "float32"})
    for (bool reversed : {false, true})
      for (const Light& light : {kSun, kSpot, kBulb}) {
        const std::string name = std::string(format) + (reversed ? " reversed " : " standard ") + light.name;
        SCOPED_TRACE(name);
        const SettingList settings = {{"shadow.depth_format", format},
                                      {"shadow.reversed_z", reversed},
                                      {"shadow.resolution", kResolution}};
        const Scene scene = test::box_over_plane(light, 96);
        const RenderResult r = test::render_raster(scene, settings);
        const test::VisibilityComparison c = test::compare_visibility(scene, r.image, 0, 1, kResolution);
        SCOPED_TRACE(c.to_string());
        // The box's shadow is ~2 units² of ground: ~100 judged pixels at 96²
        // (measured 106–160); fewer would mean the map lost its caster.
        EXPECT_GE(c.occluded, 80);
        EXPECT_EQ(c.wrongly_shadowed, 0);
        EXPECT_EQ(c.wrongly_lit, 0);
        test::save_if_failed(r.image, "depth_format_" + name);

        Scene plane = scene;
        plane.meshes.pop_back();  // the box: nothing left to cast but the ground itself
        const RenderResult lit = test::render_raster(plane, settings);
        const int v = lit.image.channel("visibility." + light.name);
        const int id = lit.image.channel("objectid");
        int ground = 0, shadowed = 0;
        for (int y = 0; y < lit.image.height(); ++y)
          for (int x = 0; x < lit.image.width(); ++x) {
            if (lit.image.at(x, y, id) != 1.0f) continue;
            // Outside a spot's cone the visibility is 0 by definition (no light arrives).
            if (light.type == LightType::Spot) {
              const auto p = test::pixel_position(plane, lit.image, x, y);
              const glm::vec3 to_p = glm::normalize(*p - light.position);
              if (glm::dot(to_p, glm::normalize(light.direction)) <= std::cos(glm::radians(light.outer_deg))) continue;
            }
            ++ground;
            shadowed += lit.image.at(x, y, v) != 1.0f;
          }
        EXPECT_GT(ground, 96 * 96 / 4);
        EXPECT_EQ(shadowed, 0) << "of " << ground << " lit ground pixels";
        test::save_if_failed(lit.image, "depth_format_plane_" + name);
      }
}

// A point light 1.3 mm under the Cornell box's ceiling: its cube's near
// plane is a thousandth of its far, so most receivers lie deep in the
// perspective's far end, where reversed float32 depth has to be built
// without cancellation (a standard projection remapped by (w − z)/2 loses
// ~13 bits there and shadowed 43 % of the box). Every format and both depth
// conventions must render it clean away from edges. Measured (64², 1024²
// cube faces): 0 wrongly shadowed or lit of 1850 judged pixels for every
// combination.
TEST(RasterShadowTechniques, PointLightUnderTheCeilingIsCleanInEveryDepthFormat) {
  Scene scene = test::spot_lit_cornell_box(load_scene(std::filesystem::path(DUO_SOURCE_DIR) / "scenes/cornell-box.json"));
  scene.camera.width = scene.camera.height = 64;
  const Light spot = scene.lights.at(0);
  scene.lights = {test::point(spot.name, spot.position, spot.intensity)};
  for (const char* format : {"unorm16", "unorm24", "float32"})
    for (bool reversed : {false, true}) {
      const std::string name = std::string(format) + (reversed ? " reversed" : " standard");
      const RenderResult r = test::render_raster(
          scene, {{"shadow.depth_format", format}, {"shadow.reversed_z", reversed}, {"shadow.resolution", 1024}});
      const test::VisibilityComparison c = test::compare_visibility(scene, r.image, 0, 1, 1024);
      std::printf("[cornell point] %-17s %s\n", name.c_str(), c.to_string().c_str());
      EXPECT_GT(c.compared, 64 * 64 / 3) << name;
      EXPECT_EQ(c.wrongly_shadowed, 0) << name << ": " << c.to_string();
      EXPECT_EQ(c.wrongly_lit, 0) << name << ": " << c.to_string();
      test::save_if_failed(r.image, "cornell_point_" + name);
    }
}

// A closed box lit at 80° from its top face's normal, without bias: the top
// face compares its depth with its own rasterised depth and shadows itself
// (acne) about half the time. Culling front faces stores the box's far side
// instead, a box-height behind the top, so the top is clean; culling back
// faces keeps the top in the map and changes nothing.
TEST(RasterShadowTechniques, FrontFaceCullingRemovesAcneOnAClosedBoxAtGrazingLight) {
  Scene scene;
  scene.source = "grazing_box";
  scene.camera = test::camera({0, 10, 0.01f}, {0, 0, 0}, 96, 96, 30.0f, {0, 0, -1});
  test::add_mesh(scene, make_box(glm::vec3(3.0f)), test::add_material(scene, test::diffuse(glm::vec3(0.7f))), "box");
  const float theta = glm::radians(80.0f);
  scene.lights.push_back(test::directional("sun", {std::sin(theta), -std::cos(theta), 0.1f}, glm::vec3(3.0f)));
  scene.environment.radiance = glm::vec3(0.1f);

  auto top_face_shadowed = [&](const char* cull) {
    const RenderResult r = test::render_raster(scene, {{"shadow.bias", "none"}, {"shadow.cull", cull}, {"shadow.resolution", 512}});
    const int v = r.image.channel("visibility.sun"), ny = r.image.channel("normal.Y");
    int top = 0, shadowed = 0;
    for (int y = 0; y < r.image.height(); ++y)
      for (int x = 0; x < r.image.width(); ++x)
        if (r.image.at(x, y, ny) > 0.99f) {
          ++top;
          shadowed += r.image.at(x, y, v) < 0.5f;
        }
    EXPECT_GT(top, 96 * 96 / 4) << cull;  // the camera sees the top face over most of the frame
    std::printf("[grazing box] cull %-5s: %d of %d top-face pixels shadowed\n", cull, shadowed, top);
    return double(shadowed) / double(top);
  };
  // Measured: none 48.6 %, back 48.6 %, front 0 %.
  EXPECT_GT(top_face_shadowed("none"), 0.25);
  EXPECT_GT(top_face_shadowed("back"), 0.25);
  EXPECT_EQ(top_face_shadowed("front"), 0.0);
}

// A ground lit at 80° from its normal: with no bias about half of it
// shadows itself; each method alone brings the acne down by more than 50×,
// and so do combinations. The constant bias must exceed the depth a texel
// spans across half its width, ½·tan 80° ≈ 2.8 texels, so it gets 4 (its
// default of 1 texel covers light up to ½·tan θ = 1, θ ≈ 63°; at 80° it
// leaves 1.4 % acne). Measured (96², 1024² map, 4558 judged pixels): none
// 2298 wrongly shadowed (50.4 %), receiver_plane alone 15 (0.33 %: its epsilon
// is only 2 depth steps), every other method and combination 0.
TEST(RasterShadowTechniques, EachBiasMethodAloneRemovesGrazingAcne) {
  constexpr int kResolution = 1024;
  const float theta = glm::radians(80.0f);
  const Scene scene = test::box_over_plane(test::directional("sun", {std::sin(theta), -std::cos(theta), 0.1f},
                                                             glm::vec3(3.0f)), 96);
  auto acne = [&](const SettingList& settings, const char* label) {
    SettingList all = settings;
    all.emplace_back("shadow.resolution", kResolution);
    const RenderResult r = test::render_raster(scene, all);
    const test::VisibilityComparison c = test::compare_visibility(scene, r.image, 0, 1, kResolution);
    std::printf("[grazing plane] %-28s %s\n", label, c.to_string().c_str());
    EXPECT_GT(c.compared, 96 * 96 / 3) << label;
    return double(c.wrongly_shadowed) / double(c.compared);
  };
  const double none = acne({{"shadow.bias", "none"}}, "none");
  EXPECT_GT(none, 0.25);
  EXPECT_LT(acne({{"shadow.bias", "constant"}, {"shadow.constant_bias", "4 texels"}}, "constant 4 texels"), none / 50);
  for (const char* method : {"slope", "normal_offset", "receiver_plane", "slope+normal_offset", "slope+receiver_plane",
                             "constant+slope+normal_offset+receiver_plane"})
    EXPECT_LT(acne({{"shadow.bias", method}}, method), none / 50) << method;
}

// The slope bias grows like tan θ: a factor of 400 pushes the stored depth
// of every surface the light sees at a slant far behind it, and the box
// (resting on the ground, light 70° from the vertical) detaches from its
// shadow: the ground right at its base is lit (peter-panning). The clamp
// caps the offset: at 0.003 of the depth range it still covers the ground's
// own depth slope (no acne) and removes the leak; at 0.0003 it is below that
// slope and the ground self-shadows, which shows it binds. Both paths, GL's
// glPolygonOffsetClamp and the fragment shader's, must give that. Measured
// (160², 512² map, 12782 judged pixels): unclamped 19 leak; clamp 0.003:
// 0 and 0; clamp 0.0003: 4690 wrongly shadowed (36.7 %) on both paths.
TEST(RasterShadowTechniques, SlopeBiasClampStopsPeterPanningOnBothPaths) {
  Scene scene = test::box_over_plane(test::directional("sun", {1.0f, -0.35f, 0.1f}, glm::vec3(3.0f)), 160);
  scene.meshes[1] = test::translated(make_box(glm::vec3(1.0f)), {0, 0.5f, 0});  // resting on the ground
  scene.meshes[1].object_id = 2;
  scene.meshes[1].material = 1;
  auto judge = [&](const SettingList& settings, const char* label, Image* out = nullptr) {
    SettingList all = settings;
    all.emplace_back("shadow.resolution", 512);
    all.emplace_back("shadow.polygon_offset_factor", 400);
    const RenderResult r = test::render_raster(scene, all);
    const test::VisibilityComparison c = test::compare_visibility(scene, r.image, 0, 1, 512);
    std::printf("[clamp] %-28s %s\n", label, c.to_string().c_str());
    if (out) *out = r.image;
    return c;
  };
  EXPECT_GT(judge({}, "unclamped").wrongly_lit, 5);
  for (bool in_shader : {false, true}) {
    SCOPED_TRACE(in_shader ? "in shader" : "glPolygonOffsetClamp");
    const test::VisibilityComparison fitting =
        judge({{"shadow.slope_bias_clamp", 3e-3}, {"shadow.slope_bias_in_shader", in_shader}}, "clamp 0.003");
    EXPECT_EQ(fitting.wrongly_lit, 0);
    EXPECT_EQ(fitting.wrongly_shadowed, 0);
    const test::VisibilityComparison tight =
        judge({{"shadow.slope_bias_clamp", 3e-4}, {"shadow.slope_bias_in_shader", in_shader}}, "clamp 0.0003");
    EXPECT_GT(tight.wrongly_shadowed, tight.compared / 5);
  }
  // The two paths compute the same offset up to rounding (for float32 the
  // shader takes the depth step from the fragment's depth, GL from the
  // primitive's): they may disagree at a few pixels only, under 0.5 %.
  Image gl_path, shader_path;
  judge({{"shadow.slope_bias_clamp", 3e-4}}, "clamp 0.0003 (GL)", &gl_path);
  judge({{"shadow.slope_bias_clamp", 3e-4}, {"shadow.slope_bias_in_shader", true}}, "clamp 0.0003 (shader)",
        &shader_path);
  const int v = gl_path.channel("visibility.sun");
  int differ = 0;
  for (int y = 0; y < gl_path.height(); ++y)
    for (int x = 0; x < gl_path.width(); ++x) differ += gl_path.at(x, y, v) != shader_path.at(x, y, v);
  std::printf("[clamp] GL and shader paths differ at %d pixels\n", differ);
  EXPECT_LT(differ, 160 * 160 / 200);
}

// Hard shadows are 0 or 1; every filtering technique gives fractional
// visibility along the box's shadow edge, and agrees with the hard ray cast
// away from edges. A 256² map (texel ≈ 0.04 units, a third of a pixel at
// 96²) makes the filters' few-texel footprints span a pixel or more.
// Measured fractional pixels: hard 0, pcf 3×3 100, poisson 581 (its taps
// reach 2.5 texels, beyond the depth slope the default bias covers on the
// far, grazing ground, where a few taps of a lit pixel self-shadow: 335 of
// them above 0.98), pcss (sphere light of radius 0.2) 112. Bound: over 50.
TEST(RasterShadowTechniques, FiltersGiveFractionalVisibilityAtShadowEdgesHardDoesNot) {
  Light bulb = kBulb;
  bulb.radius = 0.2f;
  const Scene scene = test::box_over_plane(bulb, 96);
  auto fractional = [&](const SettingList& settings, const char* label) {
    const RenderResult r = test::render_raster(scene, settings);
    const test::VisibilityComparison c = test::compare_visibility(scene, r.image, 0, 2, 256);
    const int n = fractional_pixels(r.image, "bulb");
    std::printf("[filters] %-8s %d fractional pixels; %s\n", label, n, c.to_string().c_str());
    // Away from edges the filter agrees with the hard ray cast (PCSS's wider
    // penumbra reaches past the comparison's edge band: judged by count only).
    if (std::string(label) != "pcss") {
      EXPECT_EQ(c.wrongly_shadowed + c.wrongly_lit, 0) << label;
    }
    return n;
  };
  EXPECT_EQ(fractional({{"shadow.resolution", 256}}, "hard"), 0);
  EXPECT_GT(fractional({{"shadow.resolution", 256}, {"shadow.filter", "pcf"}}, "pcf"), 50);
  EXPECT_GT(fractional({{"shadow.resolution", 256}, {"shadow.filter", "poisson"}}, "poisson"), 50);
  EXPECT_GT(fractional({{"shadow.resolution", 256}, {"shadow.filter", "pcss"}}, "pcss"), 50);
}

// PCSS: the penumbra widens with the light's size. Sphere lights of radius
// 0.05, 0.2 and 0.5 over the box (its top 3 units under the light, the
// ground 5: penumbra width 2R·(5 − 3)/3 = 0.07, 0.27, 0.67 units, 0.6, 2.4
// and 6 pixels at 128²); the count of fractional pixels must grow each time
// by more than 1.5× (measured 40, 164, 989), and the same for a directional
// light's angular radius 1°, 3°, 6° (measured 41, 210, 2071).
TEST(RasterShadowTechniques, PcssPenumbraGrowsWithTheLightSize) {
  auto penumbra = [](Light light, float size) {
    (light.type == LightType::Directional ? light.angular_radius_deg : light.radius) = size;
    const Scene scene = test::box_over_plane(light, 128);
    const RenderResult r = test::render_raster(scene, {{"shadow.filter", "pcss"}, {"shadow.resolution", 1024}});
    const int n = fractional_pixels(r.image, light.name);
    std::printf("[pcss] %s size %g: %d fractional pixels\n", light.name.c_str(), size, n);
    return n;
  };
  Light bulb = kBulb;
  int previous = penumbra(bulb, 0.05f);
  for (float radius : {0.2f, 0.5f}) {
    const int n = penumbra(bulb, radius);
    EXPECT_GT(n, previous * 3 / 2) << "radius " << radius;
    previous = n;
  }
  previous = penumbra(kSun, 1.0f);
  for (float degrees : {3.0f, 6.0f}) {
    const int n = penumbra(kSun, degrees);
    EXPECT_GT(n, previous * 3 / 2) << "angular radius " << degrees;
    previous = n;
  }
}

TEST(RasterShadowTechniques, ConfigurationIsRecordedInTheMetadata) {
  const Scene scene = test::box_over_plane(kSun, 32);
  const RenderResult r = test::render_raster(scene, {{"shadow.preset", "godot"}, {"shadow.resolution", 256}});
  Settings settings;
  settings.set("shadow.preset", "godot");
  settings.set("shadow.resolution", 256);
  EXPECT_EQ(r.image.metadata.at("raster.shadow"), ShadowOptions::read(settings).to_string());
  EXPECT_NE(r.image.metadata.at("raster.shadow_preset").find("Godot"), std::string::npos);
  EXPECT_EQ(test::render_raster(scene, {}).image.metadata.count("raster.shadow_preset"), 0u);
  std::vector<std::string> names;
  for (const PassTime& p : r.passes) names.push_back(p.name);
  // Godot's PARALLEL_4_SPLITS: four cascades, one timed shadow pass each.
  EXPECT_EQ(names, (std::vector<std::string>{"gbuffer", "shadow.sun.c0", "shadow.sun.c1", "shadow.sun.c2",
                                             "shadow.sun.c3", "lighting_setup", "lighting", "readback"}));
}

// Every preset renders (with cube and 2D maps), and the maps' memory is
// checked before anything is allocated: eight point lights at 8192² would
// need 8 × 6 × 8192² × 4 B = 12 GiB.
TEST(RasterShadowTechniques, PresetsRenderAndOversizedMapsAreRefused) {
  Scene scene = test::box_over_plane(kSun, 32);
  scene.lights.push_back(kBulb);
  for (const char* preset : {"filament", "unity-urp", "unity-hdrp", "godot", "unreal"})
    EXPECT_NO_THROW(test::render_raster(scene, {{"shadow.preset", preset}, {"shadow.resolution", 256}})) << preset;
  // falcor filters with EVSM, which has no cube maps: the sun alone renders,
  // the bulb is refused by name.
  EXPECT_NO_THROW(test::render_raster(test::box_over_plane(kSun, 32), {{"shadow.preset", "falcor"}, {"shadow.resolution", 256}}));
  EXPECT_THROW(test::render_raster(scene, {{"shadow.preset", "falcor"}, {"shadow.resolution", 256}}), InputError);

  Scene many = test::box_over_plane(kBulb, 16);
  for (int i = 1; i < 8; ++i) {
    Light l = kBulb;
    l.name = "bulb" + std::to_string(i);
    many.lights.push_back(l);
  }
  try {
    test::render_raster(many, {{"shadow.resolution", 8192}});
    FAIL() << "12 GiB of shadow maps should be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shadow.resolution=8192"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("budget"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace duo::raster
