// The rasterizer on glTF metallic-roughness materials: the shared direct term
// and the split-sum's ambient (raster/ibl/), against the shared formulas, and
// the prefiltered environment (raster/ibl/prefiltered_environment.h) against
// environments whose answers are known in closed form.
#include <cmath>

#include <gtest/gtest.h>

#include "common/scene/environment.h"
#include "common/shading/dfg_table.h"
#include "common/shading/shading.h"
#include "raster/ibl/prefiltered_environment.h"
#include "raster/raster_renderer.h"
#include "tests/support/scene_builders.h"
#include "tests/support/test_output.h"
#include "test_scenes.h"

namespace duo::raster {
namespace {

Environment gradient_environment(float a, float b) {  // L(d) = a + b·d.y, as an equirect map
  Environment e;
  e.type = EnvironmentType::Equirect;
  auto map = std::make_shared<Image>(256, 128, std::vector<std::string>{"R", "G", "B"});
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 256; ++x) {
      const float v = (float(y) + 0.5f) / 128.0f;  // v = acos(d.y)/π
      for (int c = 0; c < 3; ++c) map->at(x, y, c) = a + b * std::cos(v * float(M_PI));
    }
  e.equirect = map;
  return e;
}

// The irradiance of L(d) = a + b·d.y is exactly band-limited: E(n)/π = a + (2/3)·b·n.y
// (the clamped cosine's convolution, Ramamoorthi & Hanrahan 2001: Â₀ = π, Â₁ = 2π/3).
// Bound 2e-4: the map's rows are constant over their band of y and the cube
// resamples them (measured 2.5e-5).
TEST(PrefilteredEnvironment, Sh9IrradianceOfAGradientIsExact) {
  const float a = 0.5f, b = 0.4f;
  const std::array<glm::vec3, 9> sh = irradiance_sh9(environment_to_cube(gradient_environment(a, b), 64, 4));
  for (const glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::normalize(glm::vec3(1, 0.3f, -0.5f)),
                            glm::vec3(1, 0, 0)}) {
    glm::vec3 c[9];
    for (int k = 0; k < 9; ++k) c[k] = sh[std::size_t(k)];
    EXPECT_NEAR(shading::sh9_radiance(c, n).x, a + (2.0f / 3.0f) * b * n.y, 2e-4f) << n.x << " " << n.y << " " << n.z;
  }
}

// A constant environment prefilters to itself at every roughness: the weights
// are normalized. Bound: float rounding.
TEST(PrefilteredEnvironment, AConstantEnvironmentPrefiltersToItself) {
  Environment constant;
  constant.radiance = glm::vec3(0.3f, 0.6f, 0.9f);
  const PrefilteredEnvironment p = prefilter_environment(constant, 16);
  ASSERT_EQ(p.levels.size(), 3u) << "16, 8, 4 texels per face";
  for (const CubeImage& level : p.levels)
    for (const auto& face : level.faces)
      for (const glm::vec3 t : face)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(t[c], constant.radiance[c], 1e-5f);
}

// Prefiltering blurs: a bright patch's peak falls with roughness and its
// light spreads (the level's solid-angle-weighted energy stays within 10 % of
// the source's: the lobe's normalization over a texel grid is not exact).
TEST(PrefilteredEnvironment, RougherLevelsSpreadABrightPatch) {
  Environment patch;
  patch.type = EnvironmentType::Equirect;
  auto map = std::make_shared<Image>(64, 32, std::vector<std::string>{"R", "G", "B"});
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 3; ++c) map->at(x, y, c) = (y >= 6 && y < 9 && x >= 30 && x < 34) ? 50.0f : 0.1f;
  patch.equirect = map;
  const PrefilteredEnvironment p = prefilter_environment(patch, 32);
  float previous = 1e30f;
  const double energy = cube_energy(p.levels[0]).x;
  for (const CubeImage& level : p.levels) {
    float peak = 0.0f;
    for (const auto& face : level.faces)
      for (const glm::vec3 t : face) peak = std::max(peak, t.x);
    EXPECT_LT(peak, previous);
    previous = peak;
    EXPECT_NEAR(cube_energy(level).x, energy, 0.1 * energy);
  }
}

Scene metal_ground(const Environment& environment) {
  Scene scene;
  scene.camera = test::camera({0, 4, 0}, {0, 0, 0}, 96, 96, 60.0f, {0, 0, -1});
  test::add_mesh(scene, test::ground(glm::vec3(0), 2.0f),
                 test::add_material(scene, test::metallic_roughness({0.9f, 0.6f, 0.3f}, 0.7f, 0.45f)), "ground");
  scene.lights.push_back(test::point("bulb", {0.6f, 1.5f, -0.3f}, glm::vec3(4.0f)));
  scene.environment = environment;
  return scene;
}

// Under a constant environment L both techniques give L_spec = L_diff = L
// (split_sum's SH9 of a constant is the constant to 1e-6), so every ground
// pixel is metallic_roughness_direct + metallic_roughness_ambient with the
// table at (n·wo, roughness), as the ray tracer computes it. Bound 1e-4
// relative: the table read through the GPU's bilinear filter against
// DfgTable::lookup, and float rounding in the highlight (measured: the
// largest error is above 1e-5 and below 1e-4).
TEST(RasterMetallicRoughness, PlaneMatchesSharedFormulaUnderAConstantEnvironment) {
  Environment constant;
  constant.radiance = glm::vec3(0.05f, 0.1f, 0.2f);
  const Scene scene = metal_ground(constant);
  const Material& m = scene.materials[0];
  const shading::LightParams params = shading::light_params(scene.lights[0]);
  for (const char* technique : {"split_sum", "mean"}) {
    Settings settings;
    settings.set("ibl.technique", technique);
    const RenderResult r = render(scene, settings);
    EXPECT_NE(r.image.metadata.at("raster.ibl").find(technique), std::string::npos);
    int covered = 0, wrong = 0;
    std::string first;
    for (int y = 0; y < r.image.height(); ++y)
      for (int x = 0; x < r.image.width(); ++x) {
        const std::optional<glm::vec3> p = test::pixel_position(scene, r.image, x, y);
        if (!p) continue;
        ++covered;
        const glm::vec3 wo = glm::normalize(scene.camera.position - *p), n(0, 1, 0);
        const glm::vec3 dfg = shading::DfgTable::get().lookup(glm::dot(n, wo), m.roughness);
        const glm::vec3 e =
            shading::metallic_roughness_direct(m.albedo, m.metallic, m.roughness, n, wo,
                                               shading::sample_light(params, *p), 1.0f) +
            shading::metallic_roughness_ambient(m.albedo, m.metallic, dfg, constant.radiance, constant.radiance);
        for (int c = 0; c < 3; ++c)
          if (std::abs(r.image.at(x, y, c) - e[c]) > 1e-4f * e[c] && wrong++ == 0)
            first = std::to_string(x) + "," + std::to_string(y) + ": " + std::to_string(r.image.at(x, y, c)) +
                    " vs " + std::to_string(e[c]);
      }
    EXPECT_EQ(wrong, 0) << technique << " first: " << first;
    EXPECT_GT(covered, 96 * 96 / 2);
    test::save_if_failed(r.image, std::string("metallic_roughness_") + technique);
  }
}

// Under a gradient sky the split-sum's diffuse part follows the SH9
// irradiance, so a white rough dielectric floor (n = +y) is brighter than the
// mean-radiance technique makes it: E/π = a + (2/3)·b for the up-facing
// floor against the mean a.
TEST(RasterMetallicRoughness, SplitSumLightsByTheEnvironmentNotItsMean) {
  Scene scene = metal_ground(gradient_environment(0.5f, 0.4f));
  scene.lights.clear();
  scene.materials[0] = test::metallic_roughness(glm::vec3(1.0f), 0.0f, 1.0f);
  double sum[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    Settings settings;
    settings.set("ibl.technique", k == 0 ? "split_sum" : "mean");
    const RenderResult r = render(scene, settings);
    for (int y = 40; y < 56; ++y)
      for (int x = 40; x < 56; ++x) sum[k] += r.image.at(x, y, 0);
  }
  EXPECT_GT(sum[0], sum[1] * 1.2) << "the up-facing floor sees the brighter half of the sky";
}

}  // namespace
}  // namespace duo::raster
