#include "common/scene/imported_shapes.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <set>

#include "common/scene/shapes.h"
#include "common/util/error.h"

namespace duo {
namespace {

using Json = nlohmann::json;
using Path = std::filesystem::path;

// One warning naming what an imported file holds but the scene cannot render.
void warn_unrendered(Scene& scene, const Path& file, const std::vector<std::string>& features) {
  if (features.empty()) return;
  std::string list;
  for (const std::string& feature : features) list += (list.empty() ? "" : ", ") + feature;
  scene.warnings.push_back(file.string() + ": present but not rendered: " + list);
}

// An imported light as the scene format writes it, for parse_light.
Json light_json(const Light& l) {
  auto rgb = [](glm::vec3 v) { return Json::array({v.x, v.y, v.z}); };
  Json j = {{"name", l.name}};
  switch (l.type) {
    case LightType::Directional:
      j.update({{"type", "directional"}, {"direction", rgb(l.direction)}, {"irradiance", rgb(l.irradiance)}});
      break;
    case LightType::Spot:
      j.update({{"type", "spot"}, {"position", rgb(l.position)}, {"direction", rgb(l.direction)},
                {"intensity", rgb(l.intensity)}, {"inner_deg", l.inner_deg}, {"outer_deg", l.outer_deg}});
      break;
    default: j.update({{"type", "point"}, {"position", rgb(l.position)}, {"intensity", rgb(l.intensity)}}); break;
  }
  return j;
}

// An imported light with the overrides that name it, checked as a scene file's light is.
Light overridden(const Light& light, LightOverrides& overrides, const Path& source) {
  std::vector<SceneOverride> mine;
  for (std::size_t i = 0; i < overrides.list.size(); ++i)
    if (overridden_light(overrides.list[i]) == light.name) {
      mine.push_back(overrides.list[i]);
      overrides.taken[i] = true;
    }
  if (mine.empty()) return light;
  Json document = {{"lights", Json::array({light_json(light)})}};
  if (!apply_overrides(document, mine).empty()) throw std::logic_error("an imported light's override was deferred");
  return parse_light(JsonObject(document["lights"][0], "/lights(" + light.name + ", imported)", source));
}

// `"camera": {"gltf": "<shape>.<camera>", "width": W, "height": H}`, or with
// no camera in the scene file the first glTF camera: its view and vertical
// field of view; the size given, else 640 wide and as high as its aspect
// ratio makes it (4:3 without one).
Camera gltf_camera(const GltfCamera& c, JsonObject* o) {
  Camera camera;
  camera.position = c.position;
  camera.look_at = c.position + c.forward;
  camera.up = c.up;
  camera.vfov_deg = c.vfov_deg;
  const float aspect = c.aspect > 0.0f ? c.aspect : 4.0f / 3.0f;
  camera.width = o ? o->integer("width", 640) : 640;
  camera.height = o && o->has("height") ? o->integer("height") : std::max(1, int(std::lround(camera.width / aspect)));
  for (const char* side : {"width", "height"}) {
    const int v = std::string(side) == "width" ? camera.width : camera.height;
    if (o && (v < 1 || v > kMaxImageSide)) o->fail(side, "must be in [1, " + std::to_string(kMaxImageSide) + "] pixels");
  }
  if (o) o->reject_unknown_keys();
  return camera;
}

}  // namespace

// A `mesh` shape without `material`: its OBJ's own materials (`mtllib`,
// common/scene/obj_materials.h), one object per material named
// <shape>.<material> (faces without `usemtl` <shape>.default, diffuse white),
// each material <shape>.<material>; an OBJ without materials needs `material`.
void add_obj_with_materials(Scene& scene, JsonObject& o, const std::string& name, const Path& scene_dir,
                            std::map<std::string, std::uint32_t>& material_index) {
  const Path obj = scene_dir / o.string("obj");
  ObjImport imported;
  try {
    imported = import_obj(obj, true);
  } catch (const InputError& e) {
    o.fail("obj", e.what());
  }
  if (imported.materials.empty()) o.required("material");  // "missing field": nothing else to shade it with
  TriangleMesh whole = std::move(imported.mesh);
  if (o.has("transform")) transform_mesh(whole, parse_transform(o.object("transform")));
  o.reject_unknown_keys();
  const std::string kNoVt = "map_Kd without vt texture coordinates";
  if (whole.uvs.empty())  // no vt on some face: nothing to map by
    for (Material& m : imported.materials)
      if (m.base_color_map) {
        m.base_color_map = {};
        if (std::find(imported.unmodelled.begin(), imported.unmodelled.end(), kNoVt) == imported.unmodelled.end())
          imported.unmodelled.push_back(kNoVt);
      }
  Material plain;
  plain.name = "default";
  plain.albedo = glm::vec3(1.0f);
  imported.materials.push_back(plain);  // index −1's
  // One pass over the faces, each into its material's part (faces without `usemtl`: the last, plain).
  std::vector<TriangleMesh> parts(imported.materials.size());
  for (std::size_t t = 0; t < whole.triangles.size(); ++t) {
    const std::int32_t fm = imported.face_material[t];
    TriangleMesh& part = parts[fm < 0 ? parts.size() - 1 : std::size_t(fm)];
    const auto base = std::uint32_t(part.positions.size());
    for (std::uint32_t corner : {whole.triangles[t].x, whole.triangles[t].y, whole.triangles[t].z}) {
      part.positions.push_back(whole.positions[corner]);
      part.normals.push_back(whole.normals[corner]);
      if (!whole.uvs.empty()) part.uvs.push_back(whole.uvs[corner]);
    }
    part.triangles.push_back({base, base + 1, base + 2});
  }
  for (std::size_t m = 0; m < imported.materials.size(); ++m) {
    Material material = imported.materials[m];
    material.name = name + "." + material.name;
    material_index.emplace(material.name, std::uint32_t(scene.materials.size()));
    TriangleMesh& part = parts[m];
    part.name = material.name;
    part.material = std::uint32_t(scene.materials.size());
    scene.materials.push_back(std::move(material));
    if (part.triangles.empty()) continue;
    part.object_id = std::uint32_t(scene.meshes.size() + 1);
    scene.meshes.push_back(std::move(part));
  }
  warn_unrendered(scene, obj, imported.unmodelled);
}

// A `gltf` shape (common/scene/gltf_import.h): every triangle primitive of the
// file as a mesh of its own, named <shape>.<node> with its own object id, the
// file's materials (named <shape>.<material>, which later shapes may name)
// unless `material` names one for all, its KHR_lights_punctual lights (named <shape>_<light>, letters, digits
// and _ kept) and its cameras (<shape>.<camera>), all moved by the shape's
// `transform`. What the file holds but the scene cannot render is a warning.
void add_gltf_shape(Scene& scene, JsonObject& o, const std::string& name, const Path& scene_dir,
                    std::map<std::string, std::uint32_t>& material_index, std::vector<GltfCamera>& cameras,
                    LightOverrides& light_overrides) {
  const Path file = scene_dir / o.string("file");
  GltfImport imported;
  try {
    imported = import_gltf(file);
  } catch (const InputError& e) {
    o.fail("file", e.what());
  }
  std::optional<std::uint32_t> shared;
  if (o.has("material")) {
    const auto m = material_index.find(o.string("material"));
    if (m == material_index.end()) o.fail("material", "unknown material '" + o.string("material") + "'");
    shared = m->second;
  }
  const glm::mat4 transform = o.has("transform") ? parse_transform(o.object("transform")) : glm::mat4(1.0f);
  o.reject_unknown_keys();
  const auto first_material = std::uint32_t(scene.materials.size());
  if (!shared)
    for (Material m : imported.materials) {  // later shapes may name them too
      m.name = name + "." + m.name;
      material_index.emplace(m.name, std::uint32_t(scene.materials.size()));
      scene.materials.push_back(std::move(m));
    }
  std::set<std::string> parts;
  for (TriangleMesh& mesh : imported.meshes) {
    transform_mesh(mesh, transform);
    const std::string part = name + "." + mesh.name;
    mesh.name = part;
    for (int k = 2; !parts.insert(mesh.name).second; ++k) mesh.name = part + "_" + std::to_string(k);
    mesh.object_id = std::uint32_t(scene.meshes.size() + 1);
    mesh.material = shared ? *shared : first_material + mesh.material;
    scene.meshes.push_back(std::move(mesh));
  }
  for (Light light : imported.lights) {
    std::string id = name + "_";
    for (char c : light.name) id += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
    light.name = id;
    for (const Light& other : scene.lights)
      if (other.name == light.name) o.fail("file", "light '" + light.name + "' is already in the scene");
    light.position = glm::vec3(transform * glm::vec4(light.position, 1.0f));
    const glm::vec3 d = glm::mat3(transform) * light.direction;
    light.direction = glm::length(d) > 0.0f ? glm::normalize(d) : light.direction;
    scene.lights.push_back(overridden(light, light_overrides, o.file()));
  }
  for (GltfCamera c : imported.cameras) {
    c.name = name + "." + c.name;
    c.position = glm::vec3(transform * glm::vec4(c.position, 1.0f));
    c.forward = glm::normalize(glm::mat3(transform) * c.forward);
    c.up = glm::normalize(glm::mat3(transform) * c.up);
    cameras.push_back(c);
  }
  warn_unrendered(scene, file, imported.unmodelled);
}

// The camera when the scene file has none of its own, or names a glTF one.
Camera scene_camera(JsonObject& root, const std::vector<GltfCamera>& cameras) {
  if (!root.has("camera")) {
    if (cameras.empty()) root.required("camera");  // "missing field"
    return gltf_camera(cameras.front(), nullptr);
  }
  JsonObject o = root.object("camera");
  if (!o.has("gltf")) {  // only a size: the first glTF camera's
    if (cameras.empty()) o.required("position");  // "missing field": no camera to size
    return gltf_camera(cameras.front(), &o);
  }
  const std::string name = o.string("gltf");
  for (const GltfCamera& c : cameras)
    if (c.name == name) return gltf_camera(c, &o);
  std::string names;
  for (const GltfCamera& c : cameras) names += (names.empty() ? "" : ", ") + c.name;
  o.fail("gltf", "no glTF camera '" + name + "' (" + (names.empty() ? "the shapes bring none" : "there are " + names) + ")");
}

}  // namespace duo
