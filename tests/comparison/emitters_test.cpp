// One rule for emitters (issue 18, scenes/README.md): every emitter is a
// light in every backend that models lights, and an emitter reflects nothing.
// So the backends differ only in how they integrate the same light: the path
// tracer at max_depth 1 is the Whitted integrator's direct lighting, and a
// glTF emitter shows its radiance, albedo 0, and lights the floor in all four.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "common/metrics/beauty_metrics.h"
#include "common/metrics/comparison.h"
#include "common/metrics/metric.h"
#include "common/scene/area_light.h"
#include "render_both.h"
#include "tests/support/scene_builders.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

double relmse_of(const Image& reference, const Image& test) {
  const PixelMask all;
  return relmse({reference, test, all}).value;
}

// The Cornell box with its area light, the environment off: every light path
// of one reflection, which both integrators estimate without bias (Whitted:
// light_samples points on the light per camera sample; the path tracer: one
// NEE sample and one BSDF sample, MIS-weighted). At 256 samples per pixel in
// both, 128², the relMSE (tev's, common/metrics/relmse.cpp) between them is
// their noise (different seeds). Bound (issue 18): < 0.01. Measured when
// written: 9e-5. Before, the path tracer was also lit by an emissive marker
// quad that the others ignored (relMSE 0.11, as the issue measured it).
class Emitters : public test::TempDirTest {};

TEST_F(Emitters, CornellBoxPathTracerAtDepthOneIsTheRayTracer) {
  Scene scene = test::bundled_scene("cornell-box");
  scene.environment.radiance = glm::vec3(0.0f);
  scene.camera.width = scene.camera.height = 128;
  const Image whitted =
      test::render_raytrace(scene, {{"spp", 256}, {"raytrace.light_samples", 1}}).image;
  Settings settings;
  settings.set("spp", 256);
  settings.set("pathtrace.max_depth", 1);
  settings.set("seed", 1);  // samples independent of Whitted's (seed 0): the difference is their noise
  const Image path = raytrace::render(scene, settings, {.integrator = "pathtrace", .progress = false}).image;
  const double error = relmse_of(whitted, path);
  std::printf("cornell-box, environment off: relMSE(raytrace, pathtrace max_depth 1) = %.5f\n", error);
  RecordProperty("relmse", std::to_string(error));
  EXPECT_LT(error, 0.01);
}

// The reference-noise floor (comparison.h: ReferenceNoise) is the right size:
// two path-traced images of different seeds at the same spp differ by both
// noises, so their grey MSE is twice the floor the reference's variance
// channel gives. Cornell box at 64², 16 spp. Bound: within 10 % of 2 × floor
// (4096 pixels: the MSE's own sampling spread is ~3 %). Measured when
// written: 0.964.
TEST_F(Emitters, TwoPathTracedImagesDifferByTwiceTheReferenceNoiseFloor) {
  Scene scene = test::bundled_scene("cornell-box");
  scene.camera.width = scene.camera.height = 64;
  const auto path = [&](int seed) {
    Settings s;
    s.set("spp", 16);
    s.set("seed", seed);
    return raytrace::render(scene, s, {.integrator = "pathtrace", .progress = false}).image;
  };
  const Comparison c = compare_images(path(0), path(1));
  ASSERT_TRUE(c.reference_noise.has_value());
  const double ratio = c.reference_noise->grey_mse / (2.0 * c.reference_noise->mse_floor);
  std::printf("path tracer against itself (seeds 0, 1): grey MSE / (2 × floor) = %.3f\n", ratio);
  EXPECT_NEAR(ratio, 1.0, 0.1);
}

// The asset: Blender 3.4's glTF export (tests/assets/make_emitter_gltf.py) of
// a 4 × 4 floor (albedo 0.7) and an emissive cylinder (radius 0.3, height 1,
// emissiveFactor (1, 0.8, 0.5)) standing on it, seen from above at 45°, with
// no environment: the floor's light is the emitter's alone.
Scene gltf_emitter_scene(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "emitter.json";
  std::ofstream(path) << R"({"format": "duorender-scene", "version": 1,
    "camera": {"position": [0, 3, 3], "look_at": [0, 0.3, 0], "vfov_deg": 50, "width": 96, "height": 96},
    "materials": {},
    "shapes": [{"type": "gltf", "name": "asset", "file": ")"
                      << (std::filesystem::path(DUO_SOURCE_DIR) / "tests/assets/emissive-cylinder.glb").string()
                      << R"("}],
    "environment": {"type": "constant", "radiance": [0, 0, 0]}})";
  return load_scene(path);
}

enum class Part { Background, Emitter, Floor, Unsure };

// Which part pixel (x, y) sees, from its depth: the cylinder's side or cap
// (within 1 % of its radius or height), the floor plane, or neither surely.
Part part_of(const Scene& scene, const Image& image, int x, int y) {
  if (image.at(x, y, image.channel("objectid")) == 0.0f) return Part::Background;
  const glm::vec3 p = scene.camera.position + image.at(x, y, image.channel("depth")) *
                                                   primary_ray_direction(scene.camera, float(x) + 0.5f, float(y) + 0.5f);
  const float r = std::hypot(p.x, p.z);
  if ((std::fabs(r - 0.3f) < 0.003f && p.y > 0.01f && p.y < 0.99f) || (std::fabs(p.y - 1.0f) < 0.01f && r < 0.29f))
    return Part::Emitter;
  if (std::fabs(p.y) < 1e-3f && r > 0.31f) return Part::Floor;
  return Part::Unsure;
}

TEST_F(Emitters, GltfEmitterIsALightInEveryBackendAndReflectsNothing) {
  const Scene scene = gltf_emitter_scene(dir);
  // The cylinder is the scene's only light: an area light named after its
  // part, two-sided and not flat (the rasterizer's point stand-in).
  ASSERT_EQ(scene.lights.size(), 1u);
  const Light& lamp = scene.lights[0];
  EXPECT_EQ(lamp.name, "asset_lamp") << "after its part, asset.lamp";
  EXPECT_EQ(lamp.type, LightType::Area);
  EXPECT_FALSE(lamp.flat);
  EXPECT_TRUE(lamp.two_sided);
  const glm::vec3 radiance(1.0f, 0.8f, 0.5f);
  EXPECT_NEAR(glm::distance(lamp.radiance, radiance), 0.0f, 1e-6f);

  Settings path_settings;
  path_settings.set("spp", 512);
  path_settings.set("pathtrace.max_depth", 1);
  path_settings.set("seed", 1);
  Settings ao_settings;
  ao_settings.set("spp", 16);
  const std::vector<std::pair<std::string, Image>> images = {
      {"raster", test::render_raster(scene).image},
      {"raytrace", test::render_raytrace(scene, {{"spp", 64}}).image},
      {"pathtrace", raytrace::render(scene, path_settings, {.integrator = "pathtrace", .progress = false}).image},
      {"ao", raytrace::render(scene, ao_settings, {.integrator = "ao", .progress = false}).image}};
  std::map<std::string, double> floor_mean;
  for (const auto& [backend, image] : images) {
    SCOPED_TRACE(backend);
    EXPECT_TRUE(image.has_channel("visibility.asset_lamp"));
    int emitter = 0, wrong = 0, floor = 0;
    double floor_sum = 0.0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const Part part = part_of(scene, image, x, y);
        const glm::vec3 albedo(image.at(x, y, image.channel("albedo.R")), image.at(x, y, image.channel("albedo.G")),
                               image.at(x, y, image.channel("albedo.B")));
        const glm::vec3 beauty(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
        if (part == Part::Emitter) {
          ++emitter;
          // Exact in every backend but AO (whose beauty is the occlusion):
          // the radiance is copied, nothing is reflected (before, the path
          // tracer averaged 1.79× it: its albedo was glTF's default 1).
          const bool right = albedo == glm::vec3(0.0f) && (backend == "ao" || glm::distance(beauty, radiance) < 1e-5f);
          wrong += right ? 0 : 1;
        } else if (part == Part::Floor) {
          ++floor;
          floor_sum += (double(beauty.r) + beauty.g + beauty.b) / 3.0;
        }
      }
    EXPECT_GT(emitter, 300);
    EXPECT_GT(floor, 3000);
    EXPECT_EQ(wrong, 0) << "of " << emitter << " emitter pixels";
    floor_mean[backend] = floor_sum / std::max(floor, 1);
  }
  // The floor is lit by the emitter alone. Whitted and the path tracer at
  // max_depth 1 estimate the same direct light
  // without bias: their floor means agree within 2 % (~4000 pixels × 1024 light
  // samples for Whitted, 512 for the path tracer: a noise of ~0.5 % each;
  // measured when written: 0.4 % apart, and equal to 4 digits at 8× the
  // samples). The rasterizer's stand-in, a point of intensity L·A/4 at the
  // centroid, errs where the cylinder is near: its floor mean is within 25 %
  // of Whitted's (measured: 17 % high).
  std::printf("floor mean: raster %.4f, raytrace %.4f, pathtrace %.4f\n", floor_mean["raster"],
              floor_mean["raytrace"], floor_mean["pathtrace"]);
  EXPECT_GT(floor_mean["raytrace"], 0.01);
  EXPECT_NEAR(floor_mean["pathtrace"] / floor_mean["raytrace"], 1.0, 0.02);
  EXPECT_NEAR(floor_mean["raster"] / floor_mean["raytrace"], 1.0, 0.25);
}

// A one-sided area light shows its radiance from its front only, a two-sided
// one from both, in every backend (the rasterizer's G-buffer reads the side
// as the ray tracers' area_hit does). Exact: the radiance is copied or 0.
TEST_F(Emitters, AOneSidedLightIsDarkFromBehindInEveryBackend) {
  for (bool two_sided : {false, true})
    for (float side : {1.0f, -1.0f}) {
      Scene scene;
      scene.camera = test::camera({0, 0, 3 * side}, {0, 0, 0}, 16, 16, 30.0f);
      Light panel;
      panel.name = "panel";
      panel.type = LightType::Area;
      panel.corners = {glm::vec3(-1, -1, 0), glm::vec3(1, -1, 0), glm::vec3(1, 1, 0), glm::vec3(-1, 1, 0)};  // faces +z
      panel.radiance = glm::vec3(3, 2, 1);
      panel.two_sided = two_sided;
      scene.lights.push_back(panel);
      add_emitter_lights(scene);
      const glm::vec3 expected = two_sided || side > 0 ? panel.radiance : glm::vec3(0.0f);
      Settings path;
      path.set("spp", 4);
      for (const Image& image : {test::render_raster(scene).image, test::render_raytrace(scene).image,
                                 raytrace::render(scene, path, {.integrator = "pathtrace", .progress = false}).image})
        EXPECT_EQ(glm::vec3(image.at(8, 8, 0), image.at(8, 8, 1), image.at(8, 8, 2)), expected)
            << image.metadata.at("backend") << (two_sided ? ", two-sided" : ", one-sided") << ", seen from "
            << (side > 0 ? "the front" : "behind");
    }
}

}  // namespace
}  // namespace duo
