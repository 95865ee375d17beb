#include "common/scene/obj_materials.h"

#include <algorithm>
#include <sstream>

#include <glm/glm.hpp>

#include "common/util/error.h"
#include "common/util/regular_file.h"
#include "common/util/resource_limits.h"

namespace duo {

bool RegularMtlReader::operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                                  std::map<std::string, int>* index, std::string* warning, std::string* error) {
  const std::filesystem::path path = dir_ / name;
  try {
    const std::vector<unsigned char> bytes =
        read_regular_file(path, [&](std::uint64_t size) { require_memory(path.string(), size); });
    std::istringstream text(std::string(bytes.begin(), bytes.end()));
    tinyobj::LoadMtl(index, materials, &text, warning, error);
    return true;
  } catch (const InputError& e) {
    if (refusal_.empty()) refusal_ = std::string("mtllib ") + e.what();
    if (error) *error += refusal_ + "\n";
    return false;
  }
}

namespace {

// map_Kd as the base-colour map: its file beside the MTL (read once per
// file), -clamp as clamp-to-edge, -o and -s as the transform. MTL's v points
// up the image, duorender's down (uv imported as (u, 1 − v)), so the lookup
// v' = s·v + o in MTL's frame is s·v + (1 − s − o) in duorender's.
TextureMap obj_texture_map(const std::string& file, const tinyobj::texture_option_t& options,
                           const std::filesystem::path& dir, TextureFiles& files) {
  TextureMap map;
  map.image = read_texture_once(dir / file, files);
  if (options.clamp) map.sampler.wrap_s = map.sampler.wrap_t = TextureWrap::ClampToEdge;
  map.transform.scale = glm::vec2(options.scale[0], options.scale[1]);
  map.transform.offset = glm::vec2(options.origin_offset[0], 1.0f - options.scale[1] - options.origin_offset[1]);
  return map;
}

}  // namespace

Material obj_material(const tinyobj::material_t& m, const std::filesystem::path& dir, TextureFiles& files,
                      std::set<std::string>& unmodelled) {
  const auto rgb = [](const tinyobj::real_t* v) { return glm::clamp(glm::vec3(v[0], v[1], v[2]), 0.0f, 1.0f); };
  Material out;
  out.name = m.name;
  const glm::vec3 emission = glm::max(glm::vec3(m.emission[0], m.emission[1], m.emission[2]), glm::vec3(0.0f));
  const glm::vec3 diffuse = rgb(m.diffuse), specular = rgb(m.specular);
  if (emission != glm::vec3(0.0f)) {
    out.type = MaterialType::Emissive;
    out.radiance = emission;
  } else if (specular != glm::vec3(0.0f)) {
    out.type = MaterialType::Phong;
    const glm::vec3 sum = diffuse + specular;
    const float scale = std::max({sum.x, sum.y, sum.z}) > 1.0f ? 1.0f / std::max({sum.x, sum.y, sum.z}) : 1.0f;
    if (scale < 1.0f) unmodelled.insert("Kd + Ks above 1 (scaled down)");
    out.albedo = diffuse * scale;
    out.specular = specular * scale;
    out.exponent = m.shininess > 0.0f ? float(m.shininess) : 1.0f;
  } else {
    out.albedo = diffuse;
  }
  if (!m.diffuse_texname.empty() && out.type != MaterialType::Emissive)
    out.base_color_map = obj_texture_map(m.diffuse_texname, m.diffuse_texopt, dir, files);
  for (const std::string* map : {&m.specular_texname, &m.specular_highlight_texname, &m.bump_texname,
                                 &m.displacement_texname, &m.alpha_texname, &m.emissive_texname, &m.normal_texname,
                                 &m.ambient_texname})
    if (!map->empty()) unmodelled.insert("other texture maps");
  if (m.dissolve < 1.0f) unmodelled.insert("transparency (d below 1)");
  return out;
}

}  // namespace duo
