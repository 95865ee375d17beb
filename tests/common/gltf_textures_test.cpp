// A textured glTF 2.0 asset, written by the test: a quad with TEXCOORD_0 and
// TANGENT on a node turned 90° about +y, a material with base-colour,
// metallic-roughness, normal and occlusion textures, a sampler and
// KHR_texture_transform, its image a PNG beside the file; a second primitive
// without TANGENT; and the errors of bad texture references.
#include <cstring>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/report/base64.h"
#include "common/report/png_codec.h"
#include "common/scene/scene_loader.h"
#include "common/scene/texture_lookup.h"
#include "common/util/error.h"
#include "tests/support/temp_dir.h"

namespace duo {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Bytes of floats, for the buffer.
template <std::size_t N>
void append(std::vector<std::uint8_t>& buffer, const float (&values)[N]) {
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(values);
  buffer.insert(buffer.end(), bytes, bytes + sizeof values);
}

Json textured_asset() {
  const float positions[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const float normals[12] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const float uvs[8] = {0, 1, 1, 1, 1, 0, 0, 0};
  const float tangents[16] = {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1};
  std::vector<std::uint8_t> buffer;
  append(buffer, positions), append(buffer, normals), append(buffer, uvs), append(buffer, tangents);
  const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  const auto* index_bytes = reinterpret_cast<const std::uint8_t*>(indices);
  buffer.insert(buffer.end(), index_bytes, index_bytes + sizeof indices);
  const auto view = [](int offset, int length) { return Json{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}}; };
  const auto accessor = [](int view_index, int component, const char* type, int count) {
    return Json{{"bufferView", view_index}, {"componentType", component}, {"type", type}, {"count", count}};
  };
  Json position = accessor(0, 5126, "VEC3", 4);
  position["min"] = {0, 0, 0}, position["max"] = {1, 1, 0};
  const Json attributes = {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}, {"TANGENT", 3}};
  Json without_tangents = attributes;
  without_tangents.erase("TANGENT");
  return Json{
      {"asset", {{"version", "2.0"}}},
      {"extensionsUsed", {"KHR_texture_transform"}},
      {"buffers", {{{"byteLength", buffer.size()},
                    {"uri", "data:application/octet-stream;base64," + base64_encode(buffer)}}}},
      {"bufferViews", {view(0, 48), view(48, 48), view(96, 32), view(128, 64), view(192, 12)}},
      {"accessors", {position, accessor(1, 5126, "VEC3", 4), accessor(2, 5126, "VEC2", 4), accessor(3, 5126, "VEC4", 4),
                     accessor(4, 5123, "SCALAR", 6)}},
      {"images", {{{"uri", "tex.png"}}}},
      {"samplers", {{{"magFilter", 9728}, {"minFilter", 9986}, {"wrapS", 33071}, {"wrapT", 33648}}}},
      {"textures", {{{"source", 0}, {"sampler", 0}}, {{"source", 0}}}},
      {"materials",
       {{{"name", "painted"},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {0.5, 1, 1, 1}},
           {"baseColorTexture",
            {{"index", 0},
             {"extensions", {{"KHR_texture_transform", {{"offset", {0.5, 0}}, {"scale", {2, 1}}, {"rotation", 0}}}}}}},
           {"metallicRoughnessTexture", {{"index", 1}}}}},
         {"normalTexture", {{"index", 1}, {"scale", 0.5}}},
         {"occlusionTexture", {{"index", 1}, {"strength", 0.25}}}}}},
      {"meshes", {{{"primitives", {{{"attributes", attributes}, {"indices", 4}, {"material", 0}},
                                   {{"attributes", without_tangents}, {"indices", 4}, {"material", 0}}}}}}},
      {"nodes", {{{"name", "board"}, {"mesh", 0}, {"rotation", {0, std::sqrt(0.5), 0, std::sqrt(0.5)}}}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"scene", 0}};
}

class GltfTextures : public test::TempDirTest {
 protected:
  // The asset as tex.gltf beside its 2 × 2 PNG (red, green / blue, white), in a scene.
  fs::path write(const Json& asset) {
    const Rgb8Image image{2, 2, {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255}};
    const std::vector<std::uint8_t> png = encode_png(image);
    std::ofstream(dir / "tex.png", std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    std::ofstream(dir / "tex.gltf") << asset.dump();
    std::ofstream(dir / "scene.json") << R"({"format": "duorender-scene", "version": 1,
      "camera": {"position": [5, 0, 0], "look_at": [0, 0, 0], "vfov_deg": 45, "width": 32, "height": 32},
      "shapes": [{"type": "gltf", "name": "prop", "file": "tex.gltf"}]})";
    return dir / "scene.json";
  }
  std::string error(const Json& asset) {
    try {
      load_scene(write(asset));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(GltfTextures, MapsSamplersTransformsUvsAndTangentsArrive) {
  const Scene scene = load_scene(write(textured_asset()));
  ASSERT_EQ(scene.meshes.size(), 2u);
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
  const TriangleMesh& mesh = scene.meshes[0];
  const Material& m = scene.materials[mesh.material];
  ASSERT_TRUE(m.base_color_map && m.metallic_roughness_map && m.normal_map && m.occlusion_map);
  EXPECT_EQ(m.base_color_map.image, m.normal_map.image) << "one image, decoded once";
  EXPECT_EQ(m.base_color_map.image->texel(1, 0), glm::u8vec4(0, 255, 0, 255));
  const TextureSampler& s = m.base_color_map.sampler;
  EXPECT_EQ(s.wrap_s, TextureWrap::ClampToEdge);
  EXPECT_EQ(s.wrap_t, TextureWrap::MirroredRepeat);
  EXPECT_FALSE(s.mag_linear);
  EXPECT_FALSE(s.min_linear) << "NEAREST_MIPMAP_LINEAR";
  EXPECT_TRUE(s.mipmaps && s.mip_linear);
  EXPECT_TRUE(m.metallic_roughness_map.sampler.mag_linear) << "no sampler: linear";
  EXPECT_EQ(m.base_color_map.transform.offset, glm::vec2(0.5f, 0.0f));
  EXPECT_EQ(m.base_color_map.transform.scale, glm::vec2(2.0f, 1.0f));
  EXPECT_FLOAT_EQ(m.normal_map.scale, 0.5f);
  EXPECT_FLOAT_EQ(m.occlusion_map.scale, 0.25f);
  ASSERT_EQ(mesh.uvs.size(), 4u);
  EXPECT_EQ(mesh.uvs[2], glm::vec2(1.0f, 0.0f));
  // The file's tangent +x turned 90° about +y is −z, its handedness kept.
  ASSERT_EQ(mesh.tangents.size(), 4u);
  EXPECT_NEAR(mesh.tangents[0].z, -1.0f, 1e-6f);
  EXPECT_EQ(mesh.tangents[0].w, 1.0f);
  // The primitive without TANGENT gets generated ones: along ∂p/∂u, +x turned to −z, and the same handedness.
  const TriangleMesh& generated = scene.meshes[1];
  ASSERT_EQ(generated.tangents.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(glm::length(glm::vec3(generated.tangents[i]) - glm::vec3(mesh.tangents[i])), 0.0f, 1e-6f);
    EXPECT_EQ(generated.tangents[i].w, mesh.tangents[i].w);
  }
  // Base colour at uv (0.1, 0.9): (0.7, 0.9) after the transform, nearest: the
  // bottom-right texel (white) times the factor (0.5, 1, 1).
  const SurfaceMaterial at = surface_material(m, {0.1f, 0.9f});
  EXPECT_FLOAT_EQ(at.albedo.r, 0.5f);
  EXPECT_FLOAT_EQ(at.albedo.g, 1.0f);
}

// An emitter's emissiveTexture: its light's radiance is the factor times the
// map's mean over the quad (the 2 × 2 texels' mean, 0.5 per channel, for a
// repeating bilinear map; 2e-2: the centroid rule on a bilinear, not linear, map).
TEST_F(GltfTextures, EmissiveTexturesScaleTheEmitterAndItsLight) {
  Json asset = textured_asset();
  asset["materials"][0]["emissiveFactor"] = {4, 4, 4};
  asset["materials"][0]["emissiveTexture"] = {{"index", 1}};
  const Scene scene = load_scene(write(asset));
  const Material& m = scene.materials[scene.meshes[0].material];
  ASSERT_EQ(m.type, MaterialType::Emissive);
  ASSERT_TRUE(m.emissive_map);
  EXPECT_FLOAT_EQ(surface_material(m, {0.25f, 0.25f}).radiance.r, 4.0f) << "the red texel's centre";
  EXPECT_FLOAT_EQ(surface_material(m, {0.25f, 0.25f}).radiance.g, 0.0f);
  ASSERT_EQ(scene.lights.size(), 2u) << "both primitives emit";
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(scene.lights[0].radiance[c], 2.0f, 2e-2f) << c;
}

TEST_F(GltfTextures, OtherTextureCoordinateSetsAreNamedNotRendered) {
  Json asset = textured_asset();
  asset["materials"][0]["normalTexture"]["texCoord"] = 1;
  const Scene scene = load_scene(write(asset));
  EXPECT_FALSE(scene.materials[scene.meshes[0].material].normal_map);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("textures on TEXCOORD_1 (1)"), std::string::npos) << scene.warnings[0];
}

TEST_F(GltfTextures, BadReferencesNameTheFileAndThePlace) {
  Json asset = textured_asset();
  asset["materials"][0]["normalTexture"]["index"] = 7;
  std::string e = error(asset);
  EXPECT_NE(e.find("tex.gltf: /materials/0/normalTexture: texture index out of range"), std::string::npos) << e;
  asset = textured_asset();
  asset["meshes"][0]["primitives"][0]["attributes"].erase("TEXCOORD_0");
  e = error(asset);
  EXPECT_NE(e.find("/meshes/0/primitives/0: textured material 'painted' but no TEXCOORD_0"), std::string::npos) << e;
  asset = textured_asset();
  write(asset);
  std::ofstream(dir / "tex.png") << "not a png";
  try {
    load_scene(dir / "scene.json");
    ADD_FAILURE() << "an unreadable image loaded";
  } catch (const InputError& x) {
    e = x.what();
    EXPECT_NE(e.find("tex.gltf: /images/0: not a readable PNG or JPEG image"), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace duo
