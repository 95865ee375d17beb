#include "common/render/scene_description.h"

#include <nlohmann/json.hpp>

#include "common/util/error.h"

namespace duo {
namespace {

using Json = nlohmann::json;

Json json_vec3(glm::vec3 v) { return Json::array({v.x, v.y, v.z}); }
glm::vec3 read_vec3(const Json& j) { return {j.at(0).get<float>(), j.at(1).get<float>(), j.at(2).get<float>()}; }

}  // namespace

void describe_scene(const Scene& scene, Image& image) {
  const Camera& c = scene.camera;
  image.metadata["camera"] = Json{{"position", json_vec3(c.position)}, {"look_at", json_vec3(c.look_at)}, {"up", json_vec3(c.up)},
                                  {"vfov_deg", c.vfov_deg}, {"width", c.width}, {"height", c.height}}
                                 .dump();
  Json lights = Json::array();
  for (const Light& l : scene.lights) {
    Json light = {{"name", l.name}, {"type", light_type_name(l.type)}, {"position", json_vec3(l.position)},
                  {"direction", json_vec3(l.direction)}, {"irradiance", json_vec3(l.irradiance)},
                  {"intensity", json_vec3(l.intensity)}, {"inner_deg", l.inner_deg}, {"outer_deg", l.outer_deg}};
    if (l.type == LightType::Area)  // the summary light_params evaluates (common/scene/area_light.h)
      light.update({{"radiance", json_vec3(l.radiance)}, {"area", l.area}, {"flat", l.flat}, {"two_sided", l.two_sided}});
    lights.push_back(light);
  }
  image.metadata["lights"] = lights.dump();
  Json objects = Json::object();
  for (const TriangleMesh& m : scene.meshes)
    objects[std::to_string(m.object_id)] = {{"name", m.name}, {"material", scene.materials.at(m.material).name}};
  image.metadata["objects"] = objects.dump();
}

std::optional<SceneDescription> read_scene_description(const Image& image) {
  auto camera = image.metadata.find("camera"), lights = image.metadata.find("lights"),
       objects = image.metadata.find("objects");
  if (camera == image.metadata.end() || lights == image.metadata.end() || objects == image.metadata.end())
    return std::nullopt;
  try {
    SceneDescription d;
    const Json c = Json::parse(camera->second);
    d.camera = {read_vec3(c.at("position")), read_vec3(c.at("look_at")), read_vec3(c.at("up")), c.at("vfov_deg").get<float>(),
                c.at("width").get<int>(), c.at("height").get<int>()};
    for (const Json& l : Json::parse(lights->second)) {
      const std::string type = l.at("type").get<std::string>();
      const LightType kind = type == "directional" ? LightType::Directional
                             : type == "spot"      ? LightType::Spot
                             : type == "area" && l.contains("area") ? LightType::Area
                                                                    : LightType::Point;  // older files: an area light's centre
      Light light{l.at("name").get<std::string>(), kind,
                  read_vec3(l.at("position")),       read_vec3(l.at("direction")),          read_vec3(l.at("irradiance")),
                  read_vec3(l.at("intensity")),      l.at("inner_deg").get<float>(), l.at("outer_deg").get<float>()};
      if (kind == LightType::Area) {
        light.radiance = read_vec3(l.at("radiance"));
        light.area = l.at("area").get<float>();
        light.flat = l.at("flat").get<bool>();
        light.two_sided = l.at("two_sided").get<bool>();
      }
      d.lights.push_back(light);
    }
    const Json object_table = Json::parse(objects->second);  // items() refers to it: keep it alive
    for (const auto& [id, o] : object_table.items())
      d.objects[std::uint32_t(std::stoul(id))] = {o.at("name").get<std::string>(), o.at("material").get<std::string>()};
    return d;
  } catch (const std::exception& e) {
    throw InputError(std::string("malformed duorender scene metadata: ") + e.what());
  }
}

}  // namespace duo
