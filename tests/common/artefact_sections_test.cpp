// The AO and reflection sections and the masks by material and by image, on
// hand-made images whose answers can be counted.
#include <filesystem>
#include <functional>

#include <gtest/gtest.h>
#include <unistd.h>

#include "common/image/image_io.h"
#include "common/metrics/comparison.h"
#include "common/render/scene_description.h"
#include "common/util/error.h"

namespace duo {
namespace {

Material diffuse(const std::string& name, float albedo) {
  Material m;
  m.name = name;
  m.albedo = glm::vec3(albedo);
  return m;
}

// 10×1, beauty 0.5, object id 1 on pixels 0–4 and 2 on 5–9, and the given ao.
Image with_ao(const std::vector<float>& ao) {
  Image img(10, 1, {"R", "G", "B", "objectid", "ao"});
  for (int x = 0; x < 10; ++x) {
    for (int c = 0; c < 3; ++c) img.at(x, 0, c) = 0.5f;
    img.at(x, 0, 3) = x < 5 ? 1.0f : 2.0f;
    img.at(x, 0, 4) = ao[x];
  }
  return img;
}

TEST(AoSection, BiasHaloAndMissingOcclusion) {
  const Image ref = with_ao(std::vector<float>(10, 0.8f));
  std::vector<float> ao(10, 0.8f);
  ao[0] = 0.6f;  // darker by 0.2: a halo
  ao[1] = 0.75f; // darker by 0.05: within the 0.1 threshold
  ao[2] = 1.0f;  // brighter by 0.2: occlusion missing
  const Comparison c = compare_images(ref, with_ao(ao));
  ASSERT_TRUE(c.ao.has_value());
  EXPECT_EQ(c.ao->pixels, 10u);
  EXPECT_NEAR(c.ao->bias, (-0.2 - 0.05 + 0.2) / 10, 1e-6);
  EXPECT_NEAR(c.ao->rmse, std::sqrt((0.04 + 0.0025 + 0.04) / 10), 1e-6);
  EXPECT_DOUBLE_EQ(c.ao->over_occlusion_rate, 0.1);
  EXPECT_DOUBLE_EQ(c.ao->missing_occlusion_rate, 0.1);
  EXPECT_FALSE(c.ao->halo_rate.has_value());  // no depth channel: no halo band
  EXPECT_FALSE(compare_images(Image(10, 1, {"R", "G", "B"}), Image(10, 1, {"R", "G", "B"})).ao.has_value());
}

// 40×20: a near card (depth 2) over x in [15, 25) in front of a far wall
// (depth 10). The halo band is the wall within 8 px of the card: x in [7, 15)
// and [25, 33), 16 columns of 20 rows. A test darker than the reference by
// 0.3 on the band is all halo; darker by 0.3 everywhere but the band is
// over-occlusion with no halo.
Image card_over_wall(const std::function<float(int)>& ao) {
  Image img(40, 20, {"R", "G", "B", "depth", "objectid", "ao"});
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 40; ++x) {
      const bool card = x >= 15 && x < 25;
      img.at(x, y, img.channel("depth")) = card ? 2.0f : 10.0f;
      img.at(x, y, img.channel("objectid")) = card ? 2.0f : 1.0f;
      img.at(x, y, img.channel("ao")) = ao(x);
    }
  return img;
}

TEST(AoSection, HaloesAreOverOcclusionNextToNearerSurfaces) {
  const auto in_band = [](int x) { return (x >= 7 && x < 15) || (x >= 25 && x < 33); };
  const Image ref = card_over_wall([](int) { return 0.9f; });
  const CompareOptions all{.mask = MaskSpec::parse("all")};
  const Comparison halo = compare_images(ref, card_over_wall([&](int x) { return in_band(x) ? 0.6f : 0.9f; }), all);
  ASSERT_TRUE(halo.ao.has_value());
  EXPECT_EQ(halo.ao->halo_band_pixels, 16u * 20u);
  EXPECT_DOUBLE_EQ(*halo.ao->halo_rate, 1.0);
  EXPECT_DOUBLE_EQ(halo.ao->over_occlusion_rate, 16.0 / 40.0);
  const Comparison dark = compare_images(ref, card_over_wall([&](int x) { return in_band(x) ? 0.9f : 0.6f; }), all);
  EXPECT_DOUBLE_EQ(*dark.ao->halo_rate, 0.0);
  EXPECT_DOUBLE_EQ(dark.ao->over_occlusion_rate, 24.0 / 40.0);
}

// A reference whose pixels' means have variance 0.01: a test off by 0.1
// everywhere scores MSE 0.01, all of it explainable by the reference's noise
// (corrected 0: within the floor); off by 0.3, MSE 0.09, corrected 0.08.
TEST(ReferenceNoiseSection, TheVarianceChannelGivesTheFloorAndTheCorrectedMse) {
  const auto make = [](float value, bool variance) {
    Image img(8, 8, variance ? std::vector<std::string>{"R", "G", "B", "variance"} : std::vector<std::string>{"R", "G", "B"});
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        for (int c = 0; c < 3; ++c) img.at(x, y, c) = value;
        if (variance) img.at(x, y, 3) = 0.01f;
      }
    return img;
  };
  const Image reference = make(0.5f, true);
  const Comparison close = compare_images(reference, make(0.6f, false));
  ASSERT_TRUE(close.reference_noise.has_value());
  EXPECT_NEAR(close.reference_noise->mse_floor, 0.01, 1e-7);
  EXPECT_NEAR(close.reference_noise->noise_corrected_mse, 0.0, 1e-6);
  EXPECT_TRUE(close.reference_noise->within_floor);
  const Comparison far = compare_images(reference, make(0.8f, false));
  EXPECT_NEAR(far.reference_noise->noise_corrected_mse, 0.08, 1e-6);
  EXPECT_FALSE(far.reference_noise->within_floor);
  EXPECT_FALSE(compare_images(make(0.5f, false), make(0.6f, false)).reference_noise.has_value());
}

TEST(ReflectionSection, OnlyReflectivePixelsCount) {
  auto make = [](float value_on_mirror) {
    Image img(16, 16, {"R", "G", "B", "reflection.R", "reflection.G", "reflection.B"});
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 4; ++x)  // a 4-pixel-wide mirror strip
        for (int c = 3; c < 6; ++c) img.at(x, y, c) = value_on_mirror;
    return img;
  };
  const Comparison same = compare_images(make(0.5f), make(0.5f));
  ASSERT_TRUE(same.reflection.has_value());
  EXPECT_EQ(same.reflection->pixels, 64u);
  EXPECT_EQ(same.reflection->rmse, 0.0);
  EXPECT_EQ(same.reflection->flip, 0.0);
  const Comparison off = compare_images(make(0.5f), make(0.7f));
  EXPECT_NEAR(off.reflection->rmse, double(0.7f) - double(0.5f), 1e-6);  // over the strip only
  EXPECT_GT(off.reflection->flip, 0.0);
}

TEST(Masks, ByMaterialNeedsTheSceneDescriptionAndSelectsItsObjects) {
  Scene scene;
  scene.materials = {diffuse("red", 0.5f), diffuse("blue", 0.2f)};
  for (std::uint32_t id : {1u, 2u}) {
    TriangleMesh m;
    m.name = "object" + std::to_string(id);
    m.object_id = id;
    m.material = id - 1;
    scene.meshes.push_back(m);
  }
  Image ref = with_ao(std::vector<float>(10, 1.0f)), test = ref;
  EXPECT_THROW(compare_images(ref, test, {MaskSpec::parse("material=blue")}), InputError);  // no description
  describe_scene(scene, ref);
  EXPECT_EQ(compare_images(ref, test, {MaskSpec::parse("material=blue")}).mask.pixels_compared, 5u);
  EXPECT_THROW(compare_images(ref, test, {MaskSpec::parse("material=green")}), InputError);
}

TEST(MaterialsSection, EachMaterialsErrorIsOverItsOwnPixels) {
  // Three objects, two sharing material "metal": the test is off by 0.1 on
  // object 1 (metal) and 0.3 on object 2 (glass), exact on object 3 (metal).
  // So metal's mae is 0.1 over its 6 pixels' 3 off (0.05), rmse √(3·0.01/6),
  // glass's 0.3; and every number stays within the mask.
  Scene scene;
  scene.materials = {diffuse("metal", 0.5f), diffuse("glass", 0.2f)};
  for (std::uint32_t id : {1u, 2u, 3u}) {
    TriangleMesh m;
    m.name = "object" + std::to_string(id);
    m.object_id = id;
    m.material = id == 2 ? 1 : 0;
    scene.meshes.push_back(m);
  }
  Image ref(9, 1, {"R", "G", "B", "objectid"});
  for (int x = 0; x < 9; ++x) {
    for (int c = 0; c < 3; ++c) ref.at(x, 0, c) = 0.5f;
    ref.at(x, 0, 3) = float(x / 3 + 1);
  }
  Image test = ref;
  for (int x = 0; x < 6; ++x)
    for (int c = 0; c < 3; ++c) test.at(x, 0, c) += x < 3 ? 0.1f : 0.3f;
  EXPECT_TRUE(compare_images(ref, test).materials.empty()) << "no scene description, no breakdown";
  describe_scene(scene, ref);
  const Comparison c = compare_images(ref, test);
  ASSERT_EQ(c.materials.size(), 2u);
  auto value = [](const MaterialError& m, const std::string& name) {
    for (const auto& [key, v] : m.metrics)
      if (key == name) return v;
    return -1.0;
  };
  const MaterialError& glass = c.materials[0].material == "glass" ? c.materials[0] : c.materials[1];
  const MaterialError& metal = c.materials[0].material == "metal" ? c.materials[0] : c.materials[1];
  EXPECT_EQ(metal.pixels, 6u);
  EXPECT_EQ(glass.pixels, 3u);
  EXPECT_NEAR(value(metal, "mae"), 0.05, 1e-6);
  EXPECT_NEAR(value(metal, "rmse"), std::sqrt(3 * 0.01 / 6), 1e-6);
  EXPECT_NEAR(value(glass, "mae"), 0.3, 1e-6);
  EXPECT_GT(value(glass, "flip"), value(metal, "flip"));
  const Comparison only_metal = compare_images(ref, test, {MaskSpec::parse("material=metal")});
  ASSERT_EQ(only_metal.materials.size(), 1u) << "a material outside the mask has no pixels to report";
}

TEST(Masks, FromAnImage) {
  const auto path = std::filesystem::temp_directory_path() / ("duo_mask_" + std::to_string(::getpid()) + ".exr");
  Image mask(10, 1, {"Y"});
  mask.at(3, 0, 0) = mask.at(4, 0, 0) = 1.0f;
  write_image(mask, path);
  const Image img = with_ao(std::vector<float>(10, 1.0f));
  EXPECT_EQ(compare_images(img, img, {MaskSpec::parse(path.string())}).mask.pixels_compared, 2u);
  std::filesystem::remove(path);
  EXPECT_THROW(compare_images(img, img, {MaskSpec::parse(path.string())}), InputError);  // now missing
}

}  // namespace
}  // namespace duo
