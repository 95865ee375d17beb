// --set KEY=VALUE on scene values: a dotted path into the scene document, where
// array elements (lights, shapes) are addressed by their "name" or by index.
#include <algorithm>

#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "common/util/settings.h"

namespace duo {
namespace {

std::vector<std::string> split_dots(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1)
    parts.push_back(key.substr(start, dot - start));
  parts.push_back(key.substr(start));
  return parts;
}

nlohmann::json& array_element(nlohmann::json& array, const std::string& part, const std::string& key) {
  const bool is_index = !part.empty() && std::all_of(part.begin(), part.end(), ::isdigit);
  if (is_index) {
    const std::size_t i = std::stoul(part);
    if (i >= array.size()) throw InputError("--set " + key + ": index " + part + " is out of range");
    return array[i];
  }
  for (nlohmann::json& element : array)
    if (element.is_object() && element.value("name", "") == part) return element;
  throw InputError("--set " + key + ": nothing named '" + part + "'");
}

}  // namespace

bool is_scene_key(const std::string& key) {
  const std::string first = key.substr(0, key.find('.'));
  return first == "camera" || first == "lights" || first == "materials" || first == "shapes" ||
         first == "environment";
}

void apply_overrides(nlohmann::json& document, const std::vector<SceneOverride>& overrides) {
  for (const SceneOverride& o : overrides) {
    if (!is_scene_key(o.key)) throw InputError("--set " + o.key + ": not a scene key");
    const std::vector<std::string> parts = split_dots(o.key);
    nlohmann::json* node = &document;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const std::string& part = parts[i];
      if (part.empty()) throw InputError("--set " + o.key + ": empty path segment");
      if (node->is_array()) {
        node = &array_element(*node, part, o.key);
      } else if (node->is_object()) {
        // The last segment may add a field the file leaves at its default; the
        // scene validation then rejects it if it is not a field at all.
        if (!node->contains(part) && i + 1 < parts.size())
          throw InputError("--set " + o.key + ": the scene has no '" + part + "'");
        node = &(*node)[part];
      } else {
        throw InputError("--set " + o.key + ": '" + parts[i - 1] + "' is not an object or array");
      }
    }
    *node = Settings::parse_value(o.value);
  }
}

}  // namespace duo
