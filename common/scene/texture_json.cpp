#include "common/scene/texture_json.h"

#include "common/util/error.h"

namespace duo {
namespace {

std::shared_ptr<const TextureImage> texture_file(JsonObject& o, const std::string& key,
                                                 const std::filesystem::path& scene_dir, TextureFiles& files) {
  try {
    return read_texture_once(scene_dir / o.string(key), files);
  } catch (const InputError& e) {
    o.fail(key, e.what());
  }
}

}  // namespace

TextureMap parse_texture_map(JsonObject& o, const std::string& key, const std::filesystem::path& scene_dir,
                             TextureFiles& files) {
  TextureMap map;
  if (!o.has(key)) return map;
  if (o.value()[key].is_string()) {
    map.image = texture_file(o, key, scene_dir, files);
    return map;
  }
  JsonObject m = o.object(key);
  map.image = texture_file(m, "file", scene_dir, files);
  if (m.has("wrap")) {
    const std::string wrap = m.string("wrap");
    if (wrap == "repeat") map.sampler.wrap_s = TextureWrap::Repeat;
    else if (wrap == "clamp") map.sampler.wrap_s = TextureWrap::ClampToEdge;
    else if (wrap == "mirror") map.sampler.wrap_s = TextureWrap::MirroredRepeat;
    else m.fail("wrap", "expected repeat, clamp or mirror");
    map.sampler.wrap_t = map.sampler.wrap_s;
  }
  if (m.has("filter")) {
    const std::string filter = m.string("filter");
    if (filter != "linear" && filter != "nearest") m.fail("filter", "expected linear or nearest");
    map.sampler.mag_linear = map.sampler.min_linear = filter == "linear";
  }
  if (m.has("mipmaps")) {
    const std::string mipmaps = m.string("mipmaps");
    if (mipmaps != "linear" && mipmaps != "nearest" && mipmaps != "none")
      m.fail("mipmaps", "expected linear, nearest or none");
    map.sampler.mipmaps = mipmaps != "none";
    map.sampler.mip_linear = mipmaps == "linear";
  }
  if (m.has("transform")) {
    JsonObject t = m.object("transform");
    const auto pair = [&](const char* name, glm::vec2 fallback) {
      if (!t.has(name)) return fallback;
      const nlohmann::json& v = t.required(name);
      if (!v.is_array() || v.size() != 2) t.fail(name, "expected [u, v]");
      return glm::vec2(json_number(v[0], t.child_path(name) + "/0", t.file()),
                       json_number(v[1], t.child_path(name) + "/1", t.file()));
    };
    map.transform.offset = pair("offset", glm::vec2(0.0f));
    map.transform.scale = pair("scale", glm::vec2(1.0f));
    map.transform.rotation = t.number("rotation", 0.0f);
    t.reject_unknown_keys();
  }
  map.scale = m.number("scale", 1.0f);
  m.reject_unknown_keys();
  return map;
}

}  // namespace duo
