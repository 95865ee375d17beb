#include "common/scene/gltf_import.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "common/image/texture_image.h"
#include "common/scene/shapes.h"
#include "common/util/error.h"
#include "common/util/regular_file.h"
#include "common/util/resource_limits.h"

namespace duo {
namespace {

// The luminous efficacy glTF's photometric light units are converted at:
// 683 lm/W, that of 555 nm light (the SI definition of the candela).
constexpr double kLumensPerWatt = 683.0;

class Reader {
 public:
  Reader(const tinygltf::Model& model, const std::filesystem::path& file) : model_(model), file_(file) {}

  [[noreturn]] void fail(const std::string& where, const std::string& why) const {
    throw InputError(located(where) + ": " + why);
  }
  // "FILE: JSON_PATH", as the errors name a place.
  std::string located(const std::string& json_path) const { return file_.string() + ": " + json_path; }

  // Accessor `index` as `components` floats per element (VEC3 positions and normals).
  std::vector<glm::vec3> vec3s(int index, const std::string& where) const {
    const tinygltf::Accessor& a = accessor(index, where);
    if (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
      fail(where, "expected a VEC3 accessor of floats");
    const auto [data, stride] = elements(a, sizeof(glm::vec3), where);  // before `count` sizes anything
    std::vector<glm::vec3> out(a.count);
    for (std::size_t i = 0; i < a.count; ++i) {
      std::memcpy(&out[i], data + i * stride, sizeof(glm::vec3));
      if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z))
        fail(where, "element " + std::to_string(i) + " is not finite");
    }
    return out;
  }

  // Accessor `index` as VEC2 texture coordinates: floats, or unsigned bytes or
  // shorts normalized to [0, 1] (glTF 2.0 §3.7.2.1, TEXCOORD_n).
  std::vector<glm::vec2> uvs(int index, const std::string& where) const {
    const tinygltf::Accessor& a = accessor(index, where);
    const int type = a.componentType;
    const std::size_t size = type == TINYGLTF_COMPONENT_TYPE_FLOAT                            ? 4
                             : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT && a.normalized ? 2
                             : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && a.normalized  ? 1
                                                                                              : 0;
    if (a.type != TINYGLTF_TYPE_VEC2 || size == 0)
      fail(where, "expected a VEC2 accessor of floats or normalized unsigned bytes or shorts");
    const auto [data, stride] = elements(a, 2 * size, where);
    std::vector<glm::vec2> out(a.count);
    for (std::size_t i = 0; i < a.count; ++i) {
      for (int c = 0; c < 2; ++c) {
        const unsigned char* at = data + i * stride + std::size_t(c) * size;
        if (size == 4) {
          std::memcpy(&out[i][c], at, 4);
        } else {
          std::uint16_t v = 0;
          std::memcpy(&v, at, size);
          out[i][c] = float(v) / (size == 1 ? 255.0f : 65535.0f);
        }
      }
      if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y))
        fail(where, "element " + std::to_string(i) + " is not finite");
    }
    return out;
  }

  // Accessor `index` as VEC4 floats (TANGENT: xyz and the handedness w).
  std::vector<glm::vec4> vec4s(int index, const std::string& where) const {
    const tinygltf::Accessor& a = accessor(index, where);
    if (a.type != TINYGLTF_TYPE_VEC4 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
      fail(where, "expected a VEC4 accessor of floats");
    const auto [data, stride] = elements(a, sizeof(glm::vec4), where);
    std::vector<glm::vec4> out(a.count);
    for (std::size_t i = 0; i < a.count; ++i) {
      std::memcpy(&out[i], data + i * stride, sizeof(glm::vec4));
      for (int c = 0; c < 4; ++c)
        if (!std::isfinite(out[i][c])) fail(where, "element " + std::to_string(i) + " is not finite");
    }
    return out;
  }

  // Elements of accessor `index`, 0 when there is none (read by vec3s or indices, it fails there).
  std::uint64_t count(int index) const {
    return index >= 0 && std::size_t(index) < model_.accessors.size() ? model_.accessors[std::size_t(index)].count : 0;
  }

  void require_triangles(const std::string& where, std::uint64_t triangles) const {
    duo::require_triangles(file_.string() + ": " + where, triangles);
  }

  std::vector<std::uint32_t> indices(int index, const std::string& where) const {
    const tinygltf::Accessor& a = accessor(index, where);
    const int type = a.componentType;
    const std::size_t size = type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                             : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                             : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                              : 0;
    if (a.type != TINYGLTF_TYPE_SCALAR || size == 0) fail(where, "indices must be unsigned byte, short or int scalars");
    const auto [data, stride] = elements(a, size, where);
    std::vector<std::uint32_t> out(a.count);
    for (std::size_t i = 0; i < a.count; ++i) {
      std::uint32_t v = 0;
      std::memcpy(&v, data + i * stride, size);  // little-endian, as glTF stores it
      out[i] = v;
    }
    return out;
  }

 private:
  const tinygltf::Accessor& accessor(int index, const std::string& where) const {
    if (index < 0 || std::size_t(index) >= model_.accessors.size()) fail(where, "accessor index out of range");
    const tinygltf::Accessor& a = model_.accessors[std::size_t(index)];
    if (a.sparse.isSparse) fail(where, "sparse accessors are not supported");
    return a;
  }

  // The first element's bytes and the stride between elements, range-checked.
  std::pair<const unsigned char*, std::size_t> elements(const tinygltf::Accessor& a, std::size_t element,
                                                        const std::string& where) const {
    if (a.bufferView < 0 || std::size_t(a.bufferView) >= model_.bufferViews.size())
      fail(where, "accessor without a valid bufferView");
    const tinygltf::BufferView& view = model_.bufferViews[std::size_t(a.bufferView)];
    if (view.buffer < 0 || std::size_t(view.buffer) >= model_.buffers.size()) fail(where, "bufferView without a buffer");
    const std::vector<unsigned char>& buffer = model_.buffers[std::size_t(view.buffer)].data;
    const std::size_t stride = view.byteStride ? view.byteStride : element;
    // Compared by subtraction and division: offsets and counts are the file's
    // own 64-bit numbers, and a sum or product of them can wrap.
    if (view.byteLength > buffer.size() || view.byteOffset > buffer.size() - view.byteLength)
      fail(where, "bufferView reaches past its buffer");
    if (a.count > 0 && (a.byteOffset > view.byteLength || element > view.byteLength - a.byteOffset ||
                        a.count - 1 > (view.byteLength - a.byteOffset - element) / stride))
      fail(where, "accessor reaches past its buffer");
    return {buffer.data() + view.byteOffset + a.byteOffset, stride};
  }

  const tinygltf::Model& model_;
  const std::filesystem::path& file_;
};

glm::mat4 local_transform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::dmat4 m;
    std::copy(node.matrix.begin(), node.matrix.end(), glm::value_ptr(m));  // column-major, as glTF
    return glm::mat4(m);
  }
  glm::mat4 m(1.0f);
  if (node.translation.size() == 3)
    m = glm::translate(m, glm::vec3(float(node.translation[0]), float(node.translation[1]), float(node.translation[2])));
  if (node.rotation.size() == 4)  // glTF: x, y, z, w
    m *= glm::mat4_cast(glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                                  float(node.rotation[2])));
  if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(float(node.scale[0]), float(node.scale[1]), float(node.scale[2])));
  return m;
}

// An index an extension gives as a JSON number: −1 for anything that is not a
// whole number in [0, 2^31) (tinygltf's GetNumberAsInt casts 1e30 to int, undefined).
int extension_index(const tinygltf::Value& v) {
  if (!v.IsNumber()) return -1;
  const double d = v.GetNumberAsDouble();
  return d >= 0.0 && d < 2147483648.0 && d == std::floor(d) ? int(d) : -1;
}

glm::vec3 rgb(const std::vector<double>& v, glm::vec3 fallback) {
  return v.size() >= 3 ? glm::vec3(float(v[0]), float(v[1]), float(v[2])) : fallback;
}

class Importer {
 public:
  Importer(const tinygltf::Model& model, const std::filesystem::path& file) : model_(model), read_(model, file) {}

  void node(int index, const glm::mat4& parent, int depth) {
    const std::string where = "/nodes/" + std::to_string(index);
    if (index < 0 || std::size_t(index) >= model_.nodes.size()) read_.fail(where, "node index out of range");
    if (depth > 64) read_.fail(where, "node tree deeper than 64");
    // glTF nodes form disjoint trees (a node has at most one parent). A node
    // reached again is a cycle, or a child listed twice: a chain of such nodes
    // would be walked, and its meshes copied, 2^depth times.
    if (!visited_.insert(index).second) read_.fail(where, "node reached twice (a cycle, or a node with two parents)");
    const tinygltf::Node& n = model_.nodes[std::size_t(index)];
    const glm::mat4 world = parent * local_transform(n);
    const std::string name = n.name.empty() ? "node" + std::to_string(index) : n.name;
    if (n.mesh >= 0) mesh(n.mesh, world, name);
    if (n.skin >= 0) unmodelled("skins");
    if (n.camera >= 0) camera(n.camera, world, where);
    if (const auto it = n.extensions.find("KHR_lights_punctual"); it != n.extensions.end() && it->second.Has("light"))
      light(extension_index(it->second.Get("light")), world, where);
    for (int child : n.children) node(child, world, depth + 1);
  }

  // What the file holds that the import leaves out, each with how often it was met.
  void unmodelled(const std::string& feature, int count = 1) {
    if (count > 0) unmodelled_[feature] += count;
  }
  std::vector<std::string> unmodelled_list() const {
    std::vector<std::string> out;
    for (const auto& [feature, count] : unmodelled_) out.push_back(feature + " (" + std::to_string(count) + ")");
    return out;
  }

  GltfImport result;

 private:
  void mesh(int index, const glm::mat4& world, const std::string& node_name) {
    if (std::size_t(index) >= model_.meshes.size()) read_.fail("/meshes/" + std::to_string(index), "out of range");
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
    const tinygltf::Mesh& m = model_.meshes[std::size_t(index)];
    for (std::size_t p = 0; p < m.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = m.primitives[p];
      const std::string where = "/meshes/" + std::to_string(index) + "/primitives/" + std::to_string(p);
      if (prim.mode != TINYGLTF_MODE_TRIANGLES) {  // points and lines are not surfaces
        unmodelled("points and lines");
        continue;
      }
      if (!prim.targets.empty()) unmodelled("morph targets");
      if (prim.attributes.count("COLOR_0")) unmodelled("vertex colours");
      const auto position = prim.attributes.find("POSITION");
      if (position == prim.attributes.end()) read_.fail(where, "no POSITION attribute");
      // DUO_MAX_TRIANGLES from the accessor counts, before the primitive is
      // read: the triangles of every primitive so far, instances included.
      triangles_ += read_.count(prim.indices >= 0 ? prim.indices : position->second) / 3;
      read_.require_triangles(where, triangles_);
      std::vector<glm::vec3> positions = read_.vec3s(position->second, where + "/attributes/POSITION");
      std::vector<glm::vec3> normals;
      if (const auto normal = prim.attributes.find("NORMAL"); normal != prim.attributes.end())
        normals = read_.vec3s(normal->second, where + "/attributes/NORMAL");
      if (!normals.empty() && normals.size() != positions.size()) read_.fail(where, "NORMAL and POSITION counts differ");
      const std::uint32_t material_index = material(prim.material);
      const Material& mat = result.materials[material_index];
      std::vector<glm::vec2> uvs;
      std::vector<glm::vec4> tangents;
      if (const auto uv = prim.attributes.find("TEXCOORD_0"); uv != prim.attributes.end() && mat.textured())
        uvs = read_.uvs(uv->second, where + "/attributes/TEXCOORD_0");
      if (mat.textured() && uvs.empty()) read_.fail(where, "textured material '" + mat.name + "' but no TEXCOORD_0");
      if (!uvs.empty() && uvs.size() != positions.size()) read_.fail(where, "TEXCOORD_0 and POSITION counts differ");
      // Tangents only with the file's normals: glTF asks for generated ones when normals are flat.
      if (const auto tangent = prim.attributes.find("TANGENT");
          tangent != prim.attributes.end() && mat.normal_map && !normals.empty())
        tangents = read_.vec4s(tangent->second, where + "/attributes/TANGENT");
      if (!tangents.empty() && tangents.size() != positions.size()) read_.fail(where, "TANGENT and POSITION counts differ");
      std::vector<std::uint32_t> index_list;
      if (prim.indices >= 0) {
        index_list = read_.indices(prim.indices, where + "/indices");
      } else {
        index_list.resize(positions.size());
        for (std::size_t i = 0; i < index_list.size(); ++i) index_list[i] = std::uint32_t(i);
      }
      if (index_list.size() % 3 != 0) read_.fail(where, "index count is not a multiple of 3");
      for (std::uint32_t i : index_list)
        if (i >= positions.size()) read_.fail(where + "/indices", "index " + std::to_string(i) + " out of range");

      TriangleMesh out;
      out.name = m.primitives.size() > 1 ? node_name + "." + std::to_string(p) : node_name;
      out.material = material_index;
      for (glm::vec3& q : positions) q = glm::vec3(world * glm::vec4(q, 1.0f));
      if (normals.empty()) {  // glTF asks for flat normals: one vertex per corner
        for (std::size_t t = 0; t < index_list.size(); t += 3) {
          const glm::vec3 a = positions[index_list[t]], b = positions[index_list[t + 1]], c = positions[index_list[t + 2]];
          const glm::vec3 n = glm::cross(b - a, c - a);
          const glm::vec3 unit = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 1, 0);
          const auto base = std::uint32_t(out.positions.size());
          for (glm::vec3 v : {a, b, c}) out.positions.push_back(v), out.normals.push_back(unit);
          if (!uvs.empty())
            for (std::size_t k = 0; k < 3; ++k) out.uvs.push_back(uvs[index_list[t + k]]);
          out.triangles.push_back({base, base + 1, base + 2});
        }
      } else {
        out.positions = std::move(positions);
        for (glm::vec3 n : normals) {
          const glm::vec3 w = normal_matrix * n;
          out.normals.push_back(glm::length(w) > 0.0f ? glm::normalize(w) : glm::vec3(0, 1, 0));
        }
        for (std::size_t t = 0; t < index_list.size(); t += 3)
          out.triangles.push_back({index_list[t], index_list[t + 1], index_list[t + 2]});
        out.uvs = std::move(uvs);
        out.tangents = std::move(tangents);
        transform_tangents(out.tangents, glm::mat3(world));
      }
      result.meshes.push_back(std::move(out));
    }
  }

  // Index into result.materials of glTF material `index` (−1: the default,
  // which is every default of the specification: white, metallic 1, roughness 1).
  std::uint32_t material(int index) {
    if (const auto it = materials_.find(index); it != materials_.end()) return it->second;
    Material m;
    m.type = MaterialType::MetallicRoughness;
    m.albedo = glm::vec3(1.0f);
    m.name = "default";
    if (index >= 0) {
      if (std::size_t(index) >= model_.materials.size()) read_.fail("/materials/" + std::to_string(index), "out of range");
      const tinygltf::Material& g = model_.materials[std::size_t(index)];
      m.name = g.name.empty() ? "material" + std::to_string(index) : g.name;
      glm::vec3 emission = rgb(g.emissiveFactor, glm::vec3(0.0f));
      if (const auto it = g.extensions.find("KHR_materials_emissive_strength");
          it != g.extensions.end() && it->second.Has("emissiveStrength")) {
        const double strength = it->second.Get("emissiveStrength").GetNumberAsDouble();
        if (!(std::isfinite(strength) && strength >= 0.0))
          read_.fail("/materials/" + std::to_string(index), "emissiveStrength must be a finite number >= 0");
        emission *= float(strength);
      }
      note_unmodelled(g);
      if (emission != glm::vec3(0.0f)) {  // an emitter: a light, reflecting nothing (common/scene/area_light.h)
        m.type = MaterialType::Emissive;
        m.albedo = glm::vec3(0.0f);
        m.radiance = glm::max(emission, glm::vec3(0.0f));
        m.emissive_map = texture_map(g.emissiveTexture, 1.0, "/materials/" + std::to_string(index) + "/emissiveTexture");
      } else {
        const tinygltf::PbrMetallicRoughness& pbr = g.pbrMetallicRoughness;
        const std::string at = "/materials/" + std::to_string(index);
        m.albedo = glm::clamp(rgb(pbr.baseColorFactor, glm::vec3(1.0f)), 0.0f, 1.0f);
        m.metallic = std::clamp(float(pbr.metallicFactor), 0.0f, 1.0f);
        m.roughness = std::clamp(float(pbr.roughnessFactor), 0.0f, 1.0f);
        m.base_color_map = texture_map(pbr.baseColorTexture, 1.0, at + "/pbrMetallicRoughness/baseColorTexture");
        m.metallic_roughness_map =
            texture_map(pbr.metallicRoughnessTexture, 1.0, at + "/pbrMetallicRoughness/metallicRoughnessTexture");
        m.normal_map = texture_map(g.normalTexture, g.normalTexture.scale, at + "/normalTexture");
        m.occlusion_map = texture_map(g.occlusionTexture, g.occlusionTexture.strength, at + "/occlusionTexture");
      }
    }
    result.materials.push_back(m);
    return materials_[index] = std::uint32_t(result.materials.size() - 1);
  }

  // The map a material's texture reference names (glTF 2.0 §3.9.x
  // textureInfo), its sampler and KHR_texture_transform; none for no reference
  // or one on a texture coordinate set other than TEXCOORD_0 (noted unmodelled).
  template <typename Info>
  TextureMap texture_map(const Info& info, double scale, const std::string& where) {
    TextureMap map;
    if (info.index < 0) return map;
    if (std::size_t(info.index) >= model_.textures.size()) read_.fail(where, "texture index out of range");
    int tex_coord = info.texCoord;
    if (const auto it = info.extensions.find("KHR_texture_transform"); it != info.extensions.end()) {
      map.transform = texture_transform(it->second, where + "/extensions/KHR_texture_transform");
      if (it->second.Has("texCoord")) tex_coord = extension_index(it->second.Get("texCoord"));
    }
    if (tex_coord < 0) read_.fail(where, "texCoord must be a whole number >= 0");
    if (tex_coord != 0) {
      unmodelled("textures on TEXCOORD_" + std::to_string(tex_coord));
      return {};
    }
    const tinygltf::Texture& texture = model_.textures[std::size_t(info.index)];
    if (texture.source < 0 || std::size_t(texture.source) >= model_.images.size())
      read_.fail("/textures/" + std::to_string(info.index), "no image source (or one out of range)");
    if (texture.sampler >= 0) {
      if (std::size_t(texture.sampler) >= model_.samplers.size())
        read_.fail("/textures/" + std::to_string(info.index), "sampler index out of range");
      map.sampler = sampler(model_.samplers[std::size_t(texture.sampler)]);
    }
    if (!std::isfinite(scale)) read_.fail(where, "scale or strength must be finite");
    map.scale = float(scale);
    map.image = image(texture.source);
    return map;
  }

  static TextureSampler sampler(const tinygltf::Sampler& g) {
    const auto wrap = [](int mode) {
      return mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE     ? TextureWrap::ClampToEdge
             : mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? TextureWrap::MirroredRepeat
                                                             : TextureWrap::Repeat;
    };
    TextureSampler s;  // an undefined filter is the implementation's choice: linear, trilinear
    s.wrap_s = wrap(g.wrapS);
    s.wrap_t = wrap(g.wrapT);
    s.mag_linear = g.magFilter != TINYGLTF_TEXTURE_FILTER_NEAREST;
    switch (g.minFilter) {
      case TINYGLTF_TEXTURE_FILTER_NEAREST: s.min_linear = false, s.mipmaps = false; break;
      case TINYGLTF_TEXTURE_FILTER_LINEAR: s.mipmaps = false; break;
      case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST: s.min_linear = false, s.mip_linear = false; break;
      case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: s.mip_linear = false; break;
      case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: s.min_linear = false; break;
      default: break;
    }
    return s;
  }

  TextureTransform texture_transform(const tinygltf::Value& v, const std::string& where) const {
    TextureTransform t;
    const auto pair = [&](const char* key, glm::vec2 fallback) {
      if (!v.Has(key)) return fallback;
      const tinygltf::Value& a = v.Get(key);
      if (!a.IsArray() || a.ArrayLen() != 2) read_.fail(where, std::string(key) + " must be an array of 2 numbers");
      const glm::vec2 out(float(a.Get(0).GetNumberAsDouble()), float(a.Get(1).GetNumberAsDouble()));
      if (!std::isfinite(out.x) || !std::isfinite(out.y)) read_.fail(where, std::string(key) + " must be finite");
      return out;
    };
    t.offset = pair("offset", glm::vec2(0.0f));
    t.scale = pair("scale", glm::vec2(1.0f));
    if (v.Has("rotation")) t.rotation = float(v.Get("rotation").GetNumberAsDouble());
    if (!std::isfinite(t.rotation)) read_.fail(where, "rotation must be finite");
    return t;
  }

  // Image `index` decoded once, however many maps read it.
  std::shared_ptr<const TextureImage> image(int index) {
    if (const auto it = images_.find(index); it != images_.end()) return it->second;
    const tinygltf::Image& g = model_.images[std::size_t(index)];
    const std::string name = read_.located("/images/" + std::to_string(index));
    if (g.image.empty()) read_.fail("/images/" + std::to_string(index), "no image data");
    auto decoded = std::make_shared<const TextureImage>(decode_texture(g.image, name));
    return images_[index] = decoded;
  }

  void light(int index, const glm::mat4& world, const std::string& where) {
    if (index < 0 || std::size_t(index) >= model_.lights.size()) read_.fail(where, "KHR_lights_punctual light out of range");
    const tinygltf::Light& g = model_.lights[std::size_t(index)];
    Light l;
    l.name = g.name.empty() ? "light" + std::to_string(index) : g.name;
    // KHR_lights_punctual's units are photometric; 683 lm/W converts them to
    // radiometric ones, as Blender's importer does.
    const glm::vec3 power = rgb(g.color, glm::vec3(1.0f)) * float(g.intensity / kLumensPerWatt);
    l.position = glm::vec3(world[3]);
    const glm::vec3 down = -glm::vec3(world[2]);  // the node's −Z
    l.direction = glm::length(down) > 0.0f ? glm::normalize(down) : glm::vec3(0, 0, -1);
    if (g.type == "directional") {
      l.type = LightType::Directional;
      l.irradiance = power;  // lux → W/m²
    } else if (g.type == "point" || g.type == "spot") {
      l.type = g.type == "spot" ? LightType::Spot : LightType::Point;
      l.intensity = power;  // cd → W/sr
      l.inner_deg = float(glm::degrees(g.spot.innerConeAngle));
      l.outer_deg = float(glm::degrees(g.spot.outerConeAngle));
      if (l.type == LightType::Spot && !(l.inner_deg >= 0.0f && l.inner_deg < l.outer_deg && l.outer_deg < 90.0f))
        read_.fail(where, "spot cone angles must satisfy 0 <= inner < outer < 90 degrees");
    } else {
      read_.fail(where, "unknown light type '" + g.type + "'");
    }
    result.lights.push_back(l);
  }

  void camera(int index, const glm::mat4& world, const std::string& where) {
    if (std::size_t(index) >= model_.cameras.size()) read_.fail(where, "camera index out of range");
    const tinygltf::Camera& g = model_.cameras[std::size_t(index)];
    if (g.type != "perspective") {
      unmodelled("orthographic cameras");
      return;
    }
    GltfCamera c;
    c.name = g.name.empty() ? "camera" + std::to_string(index) : g.name;
    c.position = glm::vec3(world[3]);
    const glm::vec3 forward = -glm::vec3(world[2]), up = glm::vec3(world[1]);  // the node's −Z and +Y
    if (!(glm::length(forward) > 0.0f) || !(glm::length(glm::cross(forward, up)) > 0.0f))
      read_.fail(where, "camera node's transform is degenerate");
    c.forward = glm::normalize(forward);
    c.up = glm::normalize(up);
    c.vfov_deg = float(glm::degrees(g.perspective.yfov));
    if (!(c.vfov_deg > 0.0f && c.vfov_deg < 180.0f))
      read_.fail("/cameras/" + std::to_string(index), "yfov must be in (0, π) radians");
    c.aspect = g.perspective.aspectRatio > 0.0 ? float(g.perspective.aspectRatio) : 0.0f;
    result.cameras.push_back(c);
  }

  // A material's parts the import does not render.
  void note_unmodelled(const tinygltf::Material& g) {
    const tinygltf::PbrMetallicRoughness& pbr = g.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4 && pbr.baseColorFactor[3] < 1.0) unmodelled("base colour alpha below 1");
    if (g.alphaMode != "OPAQUE" && !g.alphaMode.empty()) unmodelled("alpha modes " + g.alphaMode);
    for (const auto& [name, value] : g.extensions)
      if (name != "KHR_materials_emissive_strength") unmodelled("material extension " + name);
  }

  const tinygltf::Model& model_;
  Reader read_;
  std::map<std::string, int> unmodelled_;
  std::map<int, std::uint32_t> materials_;
  std::map<int, std::shared_ptr<const TextureImage>> images_;
  std::set<int> visited_;  // nodes walked so far
  std::uint64_t triangles_ = 0;  // in the primitives met so far
};

// tinygltf reads the files a glTF names (buffers, images) through these
// callbacks instead of its own, which opened a FIFO and blocked, and read a
// file of any size. Each is read as a regular file (regular_file.h), all of
// them counted together against the memory cap.
struct SideFiles {
  std::uint64_t held = 0;  // bytes read so far, the glTF file included
  std::string refusal;     // the first InputError: tinygltf makes a failed image read a warning
};

bool file_exists(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::exists(path, ec);  // a stat: what is no regular file is found, then refused by the read
}

std::string expand_file_path(const std::string& path, void*) { return path; }  // no wordexp (~, $VAR)

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* files) {
  auto& side = *static_cast<SideFiles*>(files);
  try {
    *out = read_regular_file(path, [&](std::uint64_t size) {
      require_memory(path + (side.held ? " (with the files read before it)" : ""), side.held + size);
    });
    side.held += out->size();
    return true;
  } catch (const InputError& e) {
    if (side.refusal.empty()) side.refusal = e.what();
    *err = e.what();
    return false;
  }
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  *err = "import_gltf writes nothing";
  return false;
}

// An image's file bytes are kept as they are: the importer decodes those a
// material reads (decode_texture, with its limits and errors), once each.
bool keep_image_undecoded(tinygltf::Image* image, int, std::string*, std::string*, int, int,
                          const unsigned char* bytes, int size, void*) {
  image->as_is = true;
  image->image.assign(bytes, bytes + std::max(size, 0));
  return true;
}

}  // namespace

GltfImport import_gltf(const std::filesystem::path& file) {
  // tinygltf takes the size as 32 bits. It checks a .glb header's declared
  // lengths against that size (the total within the file, each chunk within
  // the total), so only a file past 4 GiB, the most a .glb can declare, is
  // refused here, before it is read.
  std::error_code ec;
  if (const std::uintmax_t size = std::filesystem::file_size(file, ec);
      !ec && size > std::numeric_limits<std::uint32_t>::max())
    throw InputError(file.string() + ": larger than 4 GiB, the most a glTF file can be");
  SideFiles side;
  std::vector<unsigned char> bytes =
      read_regular_file(file, [&](std::uint64_t size) { require_memory(file.string(), size); });
  side.held = bytes.size();
  if (bytes.empty()) throw InputError(file.string() + ": an empty file");
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&file_exists, &expand_file_path, &read_whole_file, &write_whole_file, &side});
  loader.SetImageLoader(&keep_image_undecoded, nullptr);
  tinygltf::Model model;
  std::string error, warning;
  const std::string ext = file.extension().string(), base_dir = file.parent_path().string();
  const auto size = unsigned(bytes.size());
  const bool ok = ext == ".glb" || ext == ".GLB"
                      ? loader.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(), size, base_dir)
                      : loader.LoadASCIIFromString(&model, &error, &warning, reinterpret_cast<const char*>(bytes.data()),
                                                   size, base_dir);
  if (!side.refusal.empty()) throw InputError(file.string() + ": " + side.refusal);
  if (!ok) throw InputError(file.string() + ": not a readable glTF 2.0 file: " + (error.empty() ? warning : error));
  bytes = {};  // the buffers hold what is needed now
  Importer importer(model, file);
  const glm::mat4 identity(1.0f);
  if (model.defaultScene >= 0 && std::size_t(model.defaultScene) < model.scenes.size()) {
    for (int root : model.scenes[std::size_t(model.defaultScene)].nodes) importer.node(root, identity, 0);
  } else if (!model.scenes.empty()) {
    for (int root : model.scenes.front().nodes) importer.node(root, identity, 0);
  } else {  // no scene: every node no other node lists as a child is a root
    std::vector<bool> child(model.nodes.size(), false);
    for (const tinygltf::Node& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && std::size_t(c) < child.size()) child[std::size_t(c)] = true;
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
      if (!child[i]) importer.node(int(i), identity, 0);
  }
  if (importer.result.meshes.empty()) throw InputError(file.string() + ": no triangle primitives");
  importer.unmodelled("animations", int(model.animations.size()));
  for (const std::string& extension : model.extensionsUsed)
    if (extension != "KHR_lights_punctual" && extension != "KHR_materials_emissive_strength" &&
        extension != "KHR_texture_transform")
      importer.unmodelled("extension " + extension);
  importer.result.unmodelled = importer.unmodelled_list();
  return std::move(importer.result);
}

}  // namespace duo
