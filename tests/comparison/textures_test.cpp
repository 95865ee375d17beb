// Texture maps in both backends. Magnified (a texel over many pixels), the
// rasterizer's GL sampler and the ray tracer's lookup
// (common/scene/texture_lookup.h) read the same texels with the same bilinear
// weights, so their albedo, normals and shading agree to the GL filter's
// precision. Minified, they differ by design, and that difference is the
// artefact: the ray tracer at aa = 8 point-samples 64 strata per pixel (the
// reference), and the rasterizer's mip chain approaches it the better the
// closer its footprint is to the pixel's: anisotropic filtering beats
// isotropic trilinear, which beats no mipmaps (aliasing).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include <gtest/gtest.h>

#include "common/scene/area_light.h"
#include "common/scene/shapes.h"
#include "common/scene/tangents.h"
#include "render_both.h"
#include "tests/support/scene_builders.h"

namespace duo {
namespace {

// n × n texels of a deterministic pattern: every channel varies, neighbours differ.
std::shared_ptr<TextureImage> pattern(int n) {
  auto image = std::make_shared<TextureImage>();
  image->width = image->height = n;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      image->rgba.insert(image->rgba.end(), {std::uint8_t((37 * x + 91 * y) % 256), std::uint8_t((73 * x * y + 29) % 256),
                                             std::uint8_t((151 * x + 17 * y * y) % 256), 255});
  return image;
}

// A tangent-space normal map of the pattern's x and y, z kept towards the
// surface's front (b ≥ 160: z ≥ 0.25), as a real one is.
std::shared_ptr<TextureImage> normal_pattern(int n) {
  auto image = pattern(n);
  for (std::size_t t = 2; t < image->rgba.size(); t += 4) image->rgba[t] = std::uint8_t(160 + image->rgba[t] % 96);
  return image;
}

// 8 × 8 squares of 1 and 0 over an n² image: the checker whose mean is 0.5.
std::shared_ptr<TextureImage> checker(int n) {
  auto image = std::make_shared<TextureImage>();
  image->width = image->height = n;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const auto v = std::uint8_t(((x * 8 / n) + (y * 8 / n)) % 2 ? 0 : 255);
      image->rgba.insert(image->rgba.end(), {v, v, v, 255});
    }
  return image;
}

// A unit-square quad facing the camera from 1.2 away, filling the frame: an
// 8 × 8 texture spread over 96 × 96 pixels, 12 to a texel.
Scene magnified(const Material& material) {
  Scene scene;
  scene.source = "magnified_texture";
  scene.camera = test::camera({0.5f, 0.5f, 1.2f}, {0.5f, 0.5f, 0.0f}, 96, 96, 2.0f * float(glm::degrees(std::atan(0.5f / 1.2f))));
  test::add_mesh(scene, make_quad({glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 1, 0), glm::vec3(0, 1, 0)}),
                 test::add_material(scene, material), "board");
  add_missing_tangents(scene);
  scene.lights.push_back(test::directional("sun", {-0.3f, -0.4f, -1.0f}, glm::vec3(2.0f)));
  scene.environment.radiance = glm::vec3(0.3f);
  return scene;
}

// Over the pixels both see the quad: the largest and the mean |raster − trace| of a channel group.
struct Difference {
  double max = 0.0, mean = 0.0;
};
Difference difference(const Image& raster, const Image& trace, const std::vector<std::string>& channels) {
  Difference d;
  long count = 0;
  const int id = trace.channel("objectid");
  for (int y = 0; y < trace.height(); ++y)
    for (int x = 0; x < trace.width(); ++x) {
      if (trace.at(x, y, id) != 1.0f || raster.at(x, y, raster.channel("objectid")) != 1.0f) continue;
      for (const std::string& c : channels) {
        const double e = std::abs(double(raster.at(x, y, raster.channel(c))) - trace.at(x, y, trace.channel(c)));
        if (e > d.max && std::getenv("DUO_TEST_VERBOSE"))
          std::printf("%s at (%d, %d): raster %.4f, trace %.4f\n", c.c_str(), x, y,
                      raster.at(x, y, raster.channel(c)), trace.at(x, y, trace.channel(c)));
        d.max = std::max(d.max, e);
        d.mean += e;
        ++count;
      }
    }
  d.mean /= double(std::max(1L, count));
  return d;
}

// Both backends' renders of `scene`, their difference in `channels`.
Difference raster_against_trace(const Scene& scene, const std::vector<std::string>& channels) {
  return difference(test::render_raster(scene).image, test::render_raytrace(scene).image, channels);
}

// Base colour, sRGB, bilinear. Bounds 4e-3 on the largest albedo difference
// and 5e-4 on the mean: GL's bilinear weights are fixed point on llvmpipe (a
// weight off by up to 1/512 of a texel step, up to 0.5 here) and it decodes
// sRGB by its own table; measured 1.1e-3 largest, 3.0e-4 mean.
TEST(Textures, MagnifiedBaseColourAgreesTexelForTexel) {
  Material m = test::diffuse(glm::vec3(1.0f));
  m.base_color_map.image = pattern(8);
  const Difference d = raster_against_trace(magnified(m), {"albedo.R", "albedo.G", "albedo.B"});
  std::printf("base colour: largest %.2e, mean %.2e\n", d.max, d.mean);
  EXPECT_LT(d.max, 4e-3);
  EXPECT_LT(d.mean, 5e-4);
}

// An emissive map: the emitter's pixels are its radiance times the map in
// both (the rasterizer through the G-buffer, the ray tracers through
// material_at). Bounds as the base colour's, the same sRGB lookups; measured
// 1.1e-3 largest, 3.0e-4 mean.
TEST(Textures, MagnifiedEmissiveMapAgreesTexelForTexel) {
  Material m = test::emissive(glm::vec3(1.0f));
  m.emissive_map.image = pattern(8);
  Scene scene = magnified(m);
  add_emitter_lights(scene);
  const Difference d = raster_against_trace(scene, {"R", "G", "B"});
  std::printf("emission: largest %.2e, mean %.2e\n", d.max, d.mean);
  EXPECT_LT(d.max, 4e-3);
  EXPECT_LT(d.mean, 5e-4);
}

// Normal and metallic-roughness maps under a sun and a constant environment,
// where the split-sum is Whitted's DFG ambient exactly: normals and the
// beauty agree. Bounds: llvmpipe filters 8-bit linear texels in 8-bit fixed
// point, so a filtered texel is off by up to 1/255, twice that in the map's
// x and y (2·texel − 1): 2e-2 on a unit normal (1.1°). The beauty's largest
// 0.1 is 5 % of its peak (1.9, the sun's highlight on the smoothest texels),
// where the GGX lobe's slope turns that normal difference into radiance; its
// mean 3e-3 is 1 % of the mean radiance. Measured: normals 1.3e-2 largest,
// beauty 6.0e-2 largest, 1.4e-3 mean.
TEST(Textures, MagnifiedNormalAndMetallicRoughnessMapsShadeAlike) {
  Material m = test::metallic_roughness(glm::vec3(0.95f, 0.64f, 0.54f), 1.0f, 1.0f);
  m.normal_map.image = normal_pattern(8);
  m.normal_map.scale = 0.6f;
  m.metallic_roughness_map.image = pattern(8);
  const Scene scene = magnified(m);
  const RenderResult raster = test::render_raster(scene);
  const RenderResult trace = test::render_raytrace(scene);
  const Difference normals = difference(raster.image, trace.image, {"normal.X", "normal.Y", "normal.Z"});
  const Difference beauty = difference(raster.image, trace.image, {"R", "G", "B"});
  std::printf("normals: largest %.2e; beauty: largest %.2e, mean %.2e\n", normals.max, beauty.max, beauty.mean);
  EXPECT_LT(normals.max, 2e-2);
  EXPECT_LT(beauty.max, 0.1);
  EXPECT_LT(beauty.mean, 3e-3);
  // And the maps do something: without them the beauty is far off.
  Scene plain = scene;
  plain.materials[0].normal_map = {};
  plain.materials[0].metallic_roughness_map = {};
  const double unmapped = difference(test::render_raster(plain).image, trace.image, {"R", "G", "B"}).mean;
  std::printf("the same without maps: mean %.2e\n", unmapped);
  EXPECT_GT(unmapped, 20 * beauty.mean);
}

// A checker floor receding from a camera 0.5 above it: the far rows squeeze
// many texels into a pixel, and foreshorten them 10:1 and more.
Scene receding_floor(const TextureSampler& sampler) {
  Scene scene;
  scene.source = "receding_floor";
  scene.camera = test::camera({0, 0.5f, 4}, {0, 0.2f, -10}, 128, 64, 40.0f);
  Material m = test::diffuse(glm::vec3(1.0f));
  m.base_color_map.image = checker(256);
  m.base_color_map.sampler = sampler;
  m.base_color_map.transform.scale = glm::vec2(40.0f);  // 40 repeats over the 200-wide floor: squares of 0.625
  test::add_mesh(scene, test::ground({0, 0, 0}, 100.0f), test::add_material(scene, m), "floor");
  scene.environment.radiance = glm::vec3(0.5f);
  return scene;
}

// Mean |albedo.R − reference| over the floor pixels of the upper half of the
// floor (the distance, where minification is strong).
double far_error(const Image& test, const Image& reference) {
  double sum = 0.0;
  long count = 0;
  const int id = reference.channel("objectid"), r = reference.channel("albedo.R");
  for (int y = 0; y < reference.height(); ++y) {
    for (int x = 0; x < reference.width(); ++x) {
      if (reference.at(x, y, id) != 1.0f) continue;
      if (y > reference.height() / 2 + 8) continue;  // the near floor below the horizon band
      sum += std::abs(double(test.at(x, y, test.channel("albedo.R"))) - reference.at(x, y, r));
      ++count;
    }
  }
  return sum / double(std::max(1L, count));
}

// Bounds: each filter's error must fall below the cruder one's by at least a
// quarter, so an unmipmapped (aliasing) lookup, isotropic trilinear (the grey
// of over-blur) and 16× anisotropic stay in that order. Measured on
// llvmpipe: none 0.409, trilinear 0.112, anisotropic 0.075; the ray tracer
// at aa = 1 (one point per pixel, aliased as "none") 0.409.
TEST(Textures, MinificationErrorFallsWithTheFiltersFootprint) {
  TextureSampler none;
  none.mipmaps = false;
  const TextureSampler trilinear;
  const RenderResult reference = test::render_raytrace(receding_floor(trilinear), {{"aa", 8}});
  const double unfiltered = far_error(test::render_raster(receding_floor(none)).image, reference.image);
  const double isotropic =
      far_error(test::render_raster(receding_floor(trilinear), {{"texture.anisotropy", 1}}).image, reference.image);
  const double anisotropic = far_error(test::render_raster(receding_floor(trilinear)).image, reference.image);
  const double point_sampled = far_error(test::render_raytrace(receding_floor(trilinear)).image, reference.image);
  std::printf("far-floor albedo error: none %.3f, trilinear %.3f, anisotropic %.3f; ray tracer at aa 1 %.3f\n",
              unfiltered, isotropic, anisotropic, point_sampled);
  EXPECT_LT(isotropic, 0.75 * unfiltered);
  EXPECT_LT(anisotropic, 0.75 * isotropic);
  EXPECT_GT(point_sampled, isotropic) << "one point per pixel aliases";
}

}  // namespace
}  // namespace duo
