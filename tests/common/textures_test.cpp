// Texture maps on the CPU: GL's wrap and filter rules on constructed images
// whose lookups are known, KHR_texture_transform, the sRGB decode, generated
// tangents, the normal-map formula, and the scene format's and OBJ's maps.
#include <cmath>
#include <fstream>
#include <tuple>

#include <gtest/gtest.h>

#include "common/image/texture_image.h"
#include "common/report/png_codec.h"
#include "common/scene/scene_loader.h"
#include "common/scene/shapes.h"
#include "common/scene/tangents.h"
#include "common/scene/texture_lookup.h"
#include "common/shading/shading.h"
#include "common/util/error.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

namespace fs = std::filesystem;

// A width × 1 image whose texel x has red = 10·x (so a lookup's red says which texels it read).
TextureMap ramp(int width, TextureWrap wrap, bool linear = true) {
  auto image = std::make_shared<TextureImage>();
  image->width = width, image->height = 1;
  for (int x = 0; x < width; ++x) image->rgba.insert(image->rgba.end(), {std::uint8_t(10 * x), 0, 0, 255});
  TextureMap map;
  map.image = image;
  map.sampler.wrap_s = map.sampler.wrap_t = wrap;
  map.sampler.mag_linear = linear;
  return map;
}

float red(const TextureMap& map, float u) { return 255.0f * texture_lookup(map, {u, 0.5f}, false).r; }

TEST(TextureLookup, WrapModesFollowGl) {
  // GL 4.5 §8.14.2 on a 4-texel axis.
  EXPECT_EQ(wrap_texel(-1, 4, TextureWrap::Repeat), 3);
  EXPECT_EQ(wrap_texel(5, 4, TextureWrap::Repeat), 1);
  EXPECT_EQ(wrap_texel(-3, 4, TextureWrap::ClampToEdge), 0);
  EXPECT_EQ(wrap_texel(9, 4, TextureWrap::ClampToEdge), 3);
  // Mirrored: …, 1, 0 | 0, 1, 2, 3 | 3, 2, 1, 0 | 0, …
  const int mirrored[] = {3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0};
  for (int i = -4; i <= 8; ++i) EXPECT_EQ(wrap_texel(i, 4, TextureWrap::MirroredRepeat), mirrored[i + 4]) << i;
}

TEST(TextureLookup, BilinearReadsTexelCentresExactlyAndMeansBetweenThem) {
  const TextureMap map = ramp(4, TextureWrap::Repeat);
  for (int x = 0; x < 4; ++x) EXPECT_FLOAT_EQ(red(map, (x + 0.5f) / 4.0f), 10.0f * x) << x;
  EXPECT_NEAR(red(map, 0.25f), 5.0f, 1e-4f) << "between texels 0 and 1";
  EXPECT_NEAR(red(map, 0.0f), 15.0f, 1e-4f) << "repeat: the edge is between texels 3 and 0";
  EXPECT_NEAR(red(ramp(4, TextureWrap::ClampToEdge), 0.0f), 0.0f, 1e-4f) << "clamp: texel 0 alone";
  EXPECT_NEAR(red(ramp(4, TextureWrap::MirroredRepeat), 1.0f), 30.0f, 1e-4f) << "mirror: texel 3 twice";
  EXPECT_NEAR(red(map, 2.0f + 0.25f), 5.0f, 1e-3f) << "two periods on";
  EXPECT_NEAR(red(map, -1.0f + 0.25f), 5.0f, 1e-3f) << "a period back";
}

TEST(TextureLookup, NearestReadsTheTexelTheCoordinateFallsIn) {
  const TextureMap map = ramp(4, TextureWrap::Repeat, false);
  EXPECT_FLOAT_EQ(red(map, 0.26f), 10.0f);
  EXPECT_FLOAT_EQ(red(map, 0.24f), 0.0f);
  EXPECT_FLOAT_EQ(red(map, -0.01f), 30.0f);
}

TEST(TextureLookup, TransformOffsetsRotatesAndScalesAsTheExtensionStates) {
  TextureTransform t;
  t.offset = {0.25f, 0.5f}, t.scale = {2.0f, 3.0f}, t.rotation = float(M_PI / 2);
  // KHR_texture_transform: T·R·S with R = [cos sin; −sin cos]: (1, 0) → S (2, 0) → R (0, −2) → T (0.25, −1.5).
  const glm::vec3 moved = t.matrix() * glm::vec3(1.0f, 0.0f, 1.0f);
  EXPECT_NEAR(moved.x, 0.25f, 1e-6f);
  EXPECT_NEAR(moved.y, -1.5f, 1e-6f);
  TextureMap map = ramp(4, TextureWrap::Repeat);
  map.transform.offset = {0.25f, 0.0f};
  EXPECT_FLOAT_EQ(red(map, 0.125f), 10.0f) << "u 0.125 + 0.25 is texel 1's centre";
}

TEST(TextureLookup, SrgbIsDecodedPerTexelBeforeFiltering) {
  auto image = std::make_shared<TextureImage>();
  image->width = 2, image->height = 1;
  image->rgba = {0, 0, 0, 0, 255, 188, 255, 255};
  TextureMap map;
  map.image = image;
  map.sampler.wrap_s = TextureWrap::ClampToEdge;
  const glm::vec4 mid = texture_lookup(map, {0.5f, 0.5f}, true);
  EXPECT_NEAR(mid.r, 0.5f, 1e-6f) << "the mean of linear 0 and 1, not of the encodings";
  EXPECT_NEAR(2.0f * mid.g, std::pow((188 / 255.0f + 0.055f) / 1.055f, 2.4f), 1e-6f);
  EXPECT_NEAR(mid.a, 0.5f, 1e-6f) << "alpha is linear";
}

TEST(Tangents, AQuadsTangentRunsAlongUAndItsBitangentUpTheImage) {
  // Counter-clockwise from +z, c0 bottom left: u runs along +x, v (down the image) along −y.
  TriangleMesh quad = make_quad({glm::vec3(0, 0, 0), glm::vec3(2, 0, 0), glm::vec3(2, 1, 0), glm::vec3(0, 1, 0)});
  generate_tangents(quad);
  ASSERT_EQ(quad.tangents.size(), 4u);
  for (const glm::vec4 t : quad.tangents) {
    EXPECT_NEAR(t.x, 1.0f, 1e-6f);
    EXPECT_NEAR(std::abs(t.y) + std::abs(t.z), 0.0f, 1e-6f);
    const glm::vec3 bitangent = t.w * glm::cross(quad.normals[0], glm::vec3(t));
    EXPECT_NEAR(bitangent.y, 1.0f, 1e-6f) << "up the image: +y";
  }
  // Mirrored in u, the handedness turns.
  for (glm::vec2& uv : quad.uvs) uv.x = 1.0f - uv.x;
  generate_tangents(quad);
  for (const glm::vec4 t : quad.tangents) {
    EXPECT_NEAR(t.x, -1.0f, 1e-6f);
    EXPECT_NEAR((t.w * glm::cross(quad.normals[0], glm::vec3(t))).y, 1.0f, 1e-6f);
  }
}

TEST(Tangents, AMirroringTransformTurnsTheHandedness) {
  std::vector<glm::vec4> tangents = {glm::vec4(1, 0, 0, 1)};
  transform_tangents(tangents, glm::mat3(glm::vec3(-2, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)));
  EXPECT_EQ(tangents[0], glm::vec4(-1, 0, 0, -1));
}

TEST(NormalMap, FlatTexelsKeepTheNormalAndTiltedOnesLeanAlongTheFrame) {
  const glm::vec3 n(0, 0, 1);
  const glm::vec4 tangent(1, 0, 0, 1);  // bitangent n × t = +y
  const glm::vec3 flat = shading::normal_from_map(n, tangent, glm::vec3(0.5f, 0.5f, 1.0f), 1.0f);
  EXPECT_NEAR(glm::length(flat - n), 0.0f, 1e-6f);
  // Texel (1, 0.5, 0.5): tangent-space (1, 0, 0): the normal lies along t.
  EXPECT_NEAR(shading::normal_from_map(n, tangent, glm::vec3(1.0f, 0.5f, 0.5f), 1.0f).x, 1.0f, 1e-6f);
  // (0.75, 0.5, 1): (0.5, 0, 1) → 45°·atan(0.5), halved x with scale 0.5.
  const glm::vec3 lean = shading::normal_from_map(n, tangent, glm::vec3(0.75f, 0.5f, 1.0f), 0.5f);
  EXPECT_NEAR(lean.x / lean.z, 0.25f, 1e-6f);
  // w = −1 turns the bitangent: green tilts towards −y.
  EXPECT_LT(shading::normal_from_map(n, glm::vec4(1, 0, 0, -1), glm::vec3(0.5f, 1.0f, 1.0f), 1.0f).y, 0.0f);
  EXPECT_FLOAT_EQ(shading::occlusion_from_map(0.2f, 0.5f), 0.6f);
}

// A PNG whose header declares width × height, its data a token: a
// decompression bomb's first bytes (CRC-32 of ISO 3309, as PNG checks it).
std::vector<std::uint8_t> png_declaring(std::uint32_t width, std::uint32_t height) {
  std::vector<std::uint8_t> png = encode_png(Rgb8Image{1, 1, {1, 2, 3}});
  const auto put = [&](std::size_t at, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) png[at + std::size_t(k)] = std::uint8_t(v >> (24 - 8 * k));
  };
  put(16, width), put(20, height);  // IHDR's data starts at byte 16
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 12; i < 29; ++i) {  // "IHDR" and its 13 bytes
    crc ^= png[i];
    for (int b = 0; b < 8; ++b) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  put(29, ~crc);
  return png;
}

TEST(TextureImages, DeclaredSizesAreCheckedBeforeAnyTexelIsRead) {
  try {
    decode_texture(png_declaring(100000, 100000), "vast.png");
    ADD_FAILURE() << "a 100000² texture decoded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vast.png: 100000 x 100000 texels, above the largest texture side 16384"),
              std::string::npos)
        << e.what();
  }
  try {
    decode_texture(std::vector<std::uint8_t>{'n', 'o'}, "junk");
    ADD_FAILURE() << "two bytes decoded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("junk: not a readable PNG or JPEG image"), std::string::npos) << e.what();
  }
}

class TexturedScene : public test::TempDirTest {
 protected:
  // A 2 × 2 PNG: red, green / blue, white (top row first).
  void write_png(const fs::path& path) {
    Rgb8Image image{2, 2, {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255}};
    const std::vector<std::uint8_t> bytes = encode_png(image);
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  }
  fs::path write_scene(const std::string& material, const std::string& shape = "quad") {
    const fs::path path = dir / "scene.json";
    std::ofstream(path) << R"({"format": "duorender-scene", "version": 1,
      "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "vfov_deg": 45, "width": 32, "height": 32},
      "materials": {"m": )" + material + R"(},
      "shapes": [)" + (shape == "quad" ? std::string(R"({"type": "quad", "name": "q", "material": "m",
         "corners": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]})")
                                       : shape) + "]}";
    return path;
  }
};

TEST_F(TexturedScene, MapsReadTheirFilesWithSamplerAndTransform) {
  write_png(dir / "tex.png");
  const Scene scene = load_scene(write_scene(R"({"type": "metallic_roughness",
      "base_color_map": {"file": "tex.png", "wrap": "clamp", "filter": "nearest", "mipmaps": "none",
                         "transform": {"offset": [0.5, 0], "scale": [2, 1], "rotation": 0}},
      "normal_map": {"file": "tex.png", "scale": 0.5}, "metallic_roughness_map": "tex.png"})"));
  const Material& m = scene.materials.at(0);
  ASSERT_TRUE(m.base_color_map && m.normal_map && m.metallic_roughness_map);
  EXPECT_FALSE(m.occlusion_map);
  EXPECT_EQ(m.base_color_map.image, m.normal_map.image) << "one file, decoded once";
  EXPECT_EQ(m.base_color_map.image->texel(0, 1), glm::u8vec4(0, 0, 255, 255)) << "row 1 is the bottom row";
  EXPECT_EQ(m.base_color_map.sampler.wrap_t, TextureWrap::ClampToEdge);
  EXPECT_FALSE(m.base_color_map.sampler.mag_linear);
  EXPECT_FALSE(m.base_color_map.sampler.mipmaps);
  EXPECT_EQ(m.base_color_map.transform.scale, glm::vec2(2.0f, 1.0f));
  EXPECT_FLOAT_EQ(m.normal_map.scale, 0.5f);
  ASSERT_EQ(scene.meshes.at(0).tangents.size(), 4u) << "a normal map's mesh gets tangents";
  // uv (0.1, 0.9) → (0.7, 0.9): the bottom-right texel, white, sRGB 1 → 1.
  const SurfaceMaterial at = surface_material(m, {0.1f, 0.9f});
  EXPECT_FLOAT_EQ(at.albedo.b, 1.0f);
  // The metallic-roughness map, linear and repeating, at texel centres: red
  // has g = b = 0, green roughness 1, blue metallic 1 (factors 1).
  for (const auto& [uv, metallic, roughness] :
       {std::tuple{glm::vec2(0.25f, 0.25f), 0.0f, 0.0f}, std::tuple{glm::vec2(0.75f, 0.25f), 0.0f, 1.0f},
        std::tuple{glm::vec2(0.25f, 0.75f), 1.0f, 0.0f}}) {
    const SurfaceMaterial mr = surface_material(m, uv);
    EXPECT_FLOAT_EQ(mr.metallic, metallic) << uv.x << ", " << uv.y;
    EXPECT_FLOAT_EQ(mr.roughness, roughness) << uv.x << ", " << uv.y;
  }
}

TEST_F(TexturedScene, BadMapsAreErrorsNamingTheFileAndThePlace) {
  write_png(dir / "tex.png");
  std::ofstream(dir / "junk.png") << "not an image";
  const auto message = [&](const std::string& material, const std::string& shape = "quad") {
    try {
      load_scene(write_scene(material, shape));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string m = message(R"({"type": "diffuse", "albedo": [1, 1, 1], "base_color_map": "missing.png"})");
  EXPECT_NE(m.find("/materials/m/base_color_map"), std::string::npos) << m;
  EXPECT_NE(m.find("missing.png"), std::string::npos) << m;
  m = message(R"({"type": "diffuse", "albedo": [1, 1, 1], "base_color_map": "junk.png"})");
  EXPECT_NE(m.find("junk.png: not a readable PNG or JPEG image"), std::string::npos) << m;
  m = message(R"({"type": "diffuse", "albedo": [1, 1, 1], "base_color_map": {"file": "tex.png", "wrap": "tile"}})");
  EXPECT_NE(m.find("/materials/m/base_color_map/wrap: expected repeat, clamp or mirror"), std::string::npos) << m;
  m = message(R"({"type": "mirror", "reflectance": [1, 1, 1], "base_color_map": "tex.png"})");
  EXPECT_NE(m.find("base_color_map"), std::string::npos) << "a mirror has no base colour: " << m;
  m = message(R"({"type": "diffuse", "albedo": [1, 1, 1], "base_color_map": "tex.png"})",
              R"({"type": "sphere", "name": "ball", "material": "m", "radius": 1})");
  EXPECT_NE(m.find("shape 'ball' has no texture coordinates"), std::string::npos) << m;
}

// OBJ's map_Kd: the file beside the MTL, vt's v flipped (OBJ's v runs up the image).
TEST_F(TexturedScene, ObjMapKdIsTheBaseColourMap) {
  write_png(dir / "tex.png");
  std::ofstream(dir / "tile.mtl") << "newmtl tile\nKd 1 1 1\nmap_Kd -s 2 2 1 tex.png\n";
  std::ofstream(dir / "tile.obj") << "mtllib tile.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 0.25\n"
                                     "usemtl tile\nf 1/1 2/2 3/3\n";
  const Scene scene = load_scene(write_scene(R"({"type": "diffuse", "albedo": [1, 1, 1]})",
                                             R"({"type": "mesh", "name": "tile", "obj": "tile.obj"})"));
  const TriangleMesh& mesh = scene.meshes.at(0);
  const Material& m = scene.materials[mesh.material];
  ASSERT_TRUE(m.base_color_map) << m.name;
  EXPECT_EQ(m.base_color_map.image->width, 2);
  ASSERT_EQ(mesh.uvs.size(), 3u);
  EXPECT_EQ(mesh.uvs[2], glm::vec2(1.0f, 0.75f)) << "vt (1, 0.25) with v flipped";
  // -s 2 2: MTL's v' = 2v becomes 2v + (1 − 2) in the flipped frame, so the
  // lookup still lands where MTL's would: MTL (u, v) = (0.125, 0.125) →
  // (0.25, 0.25), the centre of the bottom-left texel (blue); duorender's
  // (0.125, 0.875) must read the same.
  EXPECT_FLOAT_EQ(surface_material(m, {0.125f, 0.875f}).albedo.b, 1.0f);
  EXPECT_FLOAT_EQ(surface_material(m, {0.125f, 0.875f}).albedo.r, 0.0f);
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
}

}  // namespace
}  // namespace duo
