// --set KEY=VALUE on scene values: a dotted path into the scene document, where
// array elements (lights, shapes) are addressed by their "name" or by index.
// "scene.<key>" is the top-level <key> (scene.offset is offset).
#include <algorithm>
#include <cmath>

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
    // Compared as text first: an index of any length is refused, never parsed past its type.
    if (part.size() > 9 || std::stoul(part) >= array.size())
      throw InputError("--set " + key + ": index " + part + " is out of range (the array has " +
                       std::to_string(array.size()) + " elements)");
    return array[std::stoul(part)];
  }
  for (nlohmann::json& element : array)
    if (element.is_object() && element.value("name", "") == part) return element;
  throw InputError("--set " + key + ": nothing named '" + part + "'");
}

// A directional light's direction is either `direction` or `elevation_deg` +
// `azimuth_deg` (scenes/README.md). Overriding one form replaces the other, so
// --set lights.sun.elevation_deg=2 works whichever form the file uses: a
// `direction` the file gives is replaced by its own azimuth (when it has a
// horizontal part) and the new elevation; --set lights.sun.direction=[...] drops
// the angles. Malformed values are left for the scene validation to report.
void replace_other_direction_form(nlohmann::json& light, const std::string& field) {
  if (!light.is_object() || light.value("type", "") != "directional") return;
  if (field == "direction") {
    light.erase("elevation_deg");
    light.erase("azimuth_deg");
  } else if ((field == "elevation_deg" || field == "azimuth_deg") && light.contains("direction")) {
    const nlohmann::json& d = light["direction"];
    const bool numeric = d.is_array() && d.size() == 3 && d[0].is_number() && d[1].is_number() && d[2].is_number();
    if (!numeric) return;
    const double x = d[0].get<double>(), y = d[1].get<double>(), z = d[2].get<double>();
    // Towards the light is −direction: elevation above the xz plane, azimuth from +x towards +z.
    const double horizontal = std::hypot(x, z);
    if (!light.contains("azimuth_deg") && horizontal > 0)
      light["azimuth_deg"] = std::atan2(-z, -x) * 180.0 / M_PI;
    if (!light.contains("elevation_deg") && std::hypot(horizontal, y) > 0)
      light["elevation_deg"] = std::atan2(-y, horizontal) * 180.0 / M_PI;
    light.erase("direction");
  }
}

}  // namespace

bool is_scene_key(const std::string& key) {
  const std::string path = key.rfind("scene.", 0) == 0 ? key.substr(6) : key;
  const std::string first = path.substr(0, path.find('.'));
  return first == "camera" || first == "lights" || first == "materials" || first == "shapes" ||
         first == "environment" || first == "offset";
}

std::string overridden_light(const SceneOverride& o) {
  const std::vector<std::string> parts = split_dots(o.key.rfind("scene.", 0) == 0 ? o.key.substr(6) : o.key);
  return parts.size() >= 3 && parts[0] == "lights" ? parts[1] : "";
}

std::vector<SceneOverride> apply_overrides(nlohmann::json& document, const std::vector<SceneOverride>& overrides) {
  std::vector<SceneOverride> deferred;
  for (const SceneOverride& o : overrides) {
    if (!is_scene_key(o.key)) throw InputError("--set " + o.key + ": not a scene key");
    const std::vector<std::string> parts = split_dots(o.key.rfind("scene.", 0) == 0 ? o.key.substr(6) : o.key);
    // A light by a name the file does not hold may be a glTF shape's: left to parse_scene.
    const std::string light = parts.size() >= 3 && parts[0] == "lights" ? parts[1] : "";
    if (!light.empty() && !std::all_of(light.begin(), light.end(), ::isdigit)) {
      const nlohmann::json* lights = document.is_object() && document.contains("lights") ? &document["lights"] : nullptr;
      const bool held = lights && lights->is_array() &&
                        std::any_of(lights->begin(), lights->end(), [&](const nlohmann::json& l) {
                          return l.is_object() && l.value("name", "") == light;
                        });
      if (!held) {
        deferred.push_back(o);
        continue;
      }
    }
    nlohmann::json* node = &document;
    nlohmann::json* parent = nullptr;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const std::string& part = parts[i];
      if (part.empty()) throw InputError("--set " + o.key + ": empty path segment");
      parent = node;
      if (node->is_array()) {
        node = &array_element(*node, part, o.key);
      } else if (node->is_object()) {
        // The last segment may add a field the file leaves at its default; the
        // scene validation then rejects it if it is not a field at all.
        // A scene without a camera of its own takes a glTF shape's; its size
        // may still be set (camera.width), which makes a camera object for it.
        const bool glTF_camera_size = i == 0 && part == "camera" && parts.size() == 2 &&
                                      (parts[1] == "width" || parts[1] == "height");
        if (!node->contains(part) && i + 1 < parts.size() && !glTF_camera_size)
          throw InputError("--set " + o.key + ": the scene has no '" + part + "'");
        if (glTF_camera_size && !node->contains(part)) (*node)[part] = nlohmann::json::object();
        node = &(*node)[part];
      } else {
        throw InputError("--set " + o.key + ": '" + parts[i - 1] + "' is not an object or array");
      }
    }
    *node = Settings::parse_value(o.value);
    if (parts.size() == 3 && parts[0] == "lights" && parent) replace_other_direction_form(*parent, parts[2]);
  }
  return deferred;
}

}  // namespace duo
