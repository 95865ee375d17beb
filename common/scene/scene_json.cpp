// Parsing and validation of duorender-scene JSON (format documented in scenes/README.md).
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "common/image/image_io.h"
#include "common/scene/animation.h"
#include "common/scene/area_light.h"
#include "common/scene/environment.h"
#include "common/scene/gltf_import.h"
#include "common/scene/json_reader.h"
#include "common/scene/mesh_check.h"
#include "common/scene/scene_loader.h"
#include "common/scene/imported_shapes.h"
#include "common/scene/shapes.h"
#include "common/scene/tangents.h"
#include "common/scene/texture_json.h"
#include "common/scene/translate.h"
#include "common/util/error.h"
#include "common/util/resource_limits.h"

namespace duo {
namespace {

constexpr int kMaxSphereSubdivisions = 8;  // 20·4^8 = 1.3 M triangles
constexpr float kMaxSunAngularRadiusDeg = 10.0f;  // degrees; the real sun is 0.27°

using Json = nlohmann::json;
using Path = std::filesystem::path;

glm::vec3 non_negative(JsonObject& o, const std::string& key) {
  glm::vec3 v = o.vec3(key);
  if (v.x < 0 || v.y < 0 || v.z < 0) o.fail(key, "components must be >= 0");
  return v;
}

glm::vec3 unit_interval(JsonObject& o, const std::string& key) {
  glm::vec3 v = non_negative(o, key);
  if (v.x > 1 || v.y > 1 || v.z > 1) o.fail(key, "components must be in [0, 1]");
  return v;
}

glm::vec3 direction(JsonObject& o, const std::string& key) {
  glm::vec3 v = o.vec3(key);
  if (glm::length(v) < 1e-12f) o.fail(key, "direction has zero length");
  return glm::normalize(v);
}

bool boolean(JsonObject& o, const std::string& key, bool fallback) {
  if (!o.has(key)) return fallback;
  const Json& v = o.required(key);
  if (!v.is_boolean()) o.fail(key, "expected true or false");
  return v.get<bool>();
}

float non_negative_number(JsonObject& o, const std::string& key, float fallback) {
  const float v = o.number(key, fallback);
  if (!(v >= 0)) o.fail(key, "must be >= 0");
  return v;
}

// Four points of non-zero area (a quad shape's or an area light's corners).
std::array<glm::vec3, 4> quad_corners(JsonObject& o, const std::string& key) {
  const Json& corners = o.required(key);
  const std::string path = o.child_path(key);
  if (!corners.is_array() || corners.size() != 4) o.fail(key, "expected an array of 4 points");
  std::array<glm::vec3, 4> c;
  for (int i = 0; i < 4; ++i) c[i] = json_vec3(corners[i], path + "/" + std::to_string(i), o.file());
  if (!(quad_area(c) > 0)) o.fail(key, "quad has zero area");
  return c;
}

float unit_number(JsonObject& o, const std::string& key, float fallback) {
  const float v = o.number(key, fallback);
  if (!(v >= 0 && v <= 1)) o.fail(key, "must be in [0, 1]");
  return v;
}

float positive(JsonObject& o, const std::string& key, float fallback) {
  float v = o.number(key, fallback);
  if (!(v > 0)) o.fail(key, "must be > 0");
  return v;
}

// A light or shape name becomes part of channel names (visibility.<name>) and of
// --set paths, so it is kept to letters, digits, '_' and '-'.
std::string identifier(JsonObject& o, const std::string& key) {
  std::string s = o.string(key);
  if (s.empty()) o.fail(key, "must not be empty");
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-')
      o.fail(key, "'" + s + "' may hold only letters, digits, '_' and '-'");
  return s;
}

Camera parse_camera(JsonObject o) {
  Camera c;
  c.position = o.vec3("position");
  c.look_at = o.vec3("look_at");
  c.up = o.vec3("up", {0, 1, 0});
  c.vfov_deg = o.number("vfov_deg");
  if (!(c.vfov_deg > 0 && c.vfov_deg < 180)) o.fail("vfov_deg", "must be in (0, 180) degrees");
  for (const char* side : {"width", "height"}) {
    int v = o.integer(side);
    if (v < 1 || v > kMaxImageSide) o.fail(side, "must be in [1, " + std::to_string(kMaxImageSide) + "] pixels");
    (std::string(side) == "width" ? c.width : c.height) = v;
  }
  const glm::vec3 forward = c.look_at - c.position;
  if (glm::length(forward) < 1e-12f) o.fail("look_at", "equals position");
  if (glm::length(glm::cross(glm::normalize(forward), c.up)) < 1e-6f) o.fail("up", "is parallel to the view direction");
  o.reject_unknown_keys();
  return c;
}

// A directional light's travel direction: `direction`, or `elevation_deg` (of the
// light above the xz plane, [-90, 90]) with `azimuth_deg` (its bearing in the xz
// plane from +x towards +z, default 0): towards the light is
// (cos e·cos a, sin e, cos e·sin a), and the light travels the opposite way.
glm::vec3 directional_light_direction(JsonObject& o) {
  const bool angles = o.has("elevation_deg") || o.has("azimuth_deg");
  if (o.has("direction") && angles)
    o.fail(o.has("elevation_deg") ? "elevation_deg" : "azimuth_deg",
           "give either direction or elevation_deg (+ azimuth_deg), not both");
  if (!angles) return direction(o, "direction");
  const float elevation = o.number("elevation_deg");
  if (!(elevation >= -90 && elevation <= 90)) o.fail("elevation_deg", "must be in [-90, 90] degrees");
  const float azimuth = o.number("azimuth_deg", 0.0f);
  if (!(azimuth >= -360 && azimuth <= 360)) o.fail("azimuth_deg", "must be in [-360, 360] degrees");
  const double e = glm::radians(double(elevation)), a = glm::radians(double(azimuth));
  return -glm::vec3(glm::dvec3(std::cos(e) * std::cos(a), std::sin(e), std::cos(e) * std::sin(a)));
}

// The optional top-level `offset` ([x, y, z] or one number for all three)
// translates every position after loading (common/scene/translate.h).
void apply_offset(Scene& scene, JsonObject& root) {
  if (!root.has("offset")) return;
  const Json& v = root.required("offset");
  const std::string path = root.child_path("offset");
  constexpr double kMaxOffset = 1e9;  // float spacing is 64 units there; beyond it nothing is left to study
  auto component = [&](const Json& c, const std::string& where) {
    if (!c.is_number()) json_fail(root.file(), where, "expected a number");
    const double x = c.get<double>();
    if (!std::isfinite(x) || std::abs(x) > kMaxOffset) json_fail(root.file(), where, "must be finite and within ±1e9");
    return x;
  };
  glm::dvec3 offset;
  if (v.is_number()) {
    offset = glm::dvec3(component(v, path));
  } else if (v.is_array() && v.size() == 3) {
    for (int i = 0; i < 3; ++i) offset[i] = component(v[i], path + "/" + std::to_string(i));
  } else {
    json_fail(root.file(), path, "expected a number or [x, y, z]");
  }
  translate(scene, offset);
  if (scene.camera.position == scene.camera.look_at)
    json_fail(root.file(), path, "camera position and look_at round to the same float point after the offset");
}

}  // namespace

Light parse_light(JsonObject o) {
  Light l;
  const std::string type = o.string("type");
  l.name = identifier(o, "name");
  if (type == "directional") {
    l.type = LightType::Directional;
    l.direction = directional_light_direction(o);
    l.irradiance = non_negative(o, "irradiance");
    l.angular_radius_deg = o.number("angular_radius_deg", 0.0f);
    if (!(l.angular_radius_deg >= 0 && l.angular_radius_deg < kMaxSunAngularRadiusDeg))
      o.fail("angular_radius_deg", "must be in [0, 10) degrees");
  } else if (type == "spot") {
    l.type = LightType::Spot;
    l.position = o.vec3("position");
    l.direction = direction(o, "direction");
    l.intensity = non_negative(o, "intensity");
    l.inner_deg = o.number("inner_deg");
    l.outer_deg = o.number("outer_deg");
    // A spot's shadow map is one perspective frustum of fov 2·outer, so outer < 90°.
    if (!(l.outer_deg > 0 && l.outer_deg < 90)) o.fail("outer_deg", "must be in (0, 90) degrees");
    if (!(l.inner_deg >= 0 && l.inner_deg <= l.outer_deg)) o.fail("inner_deg", "must be in [0, outer_deg] degrees");
    l.radius = non_negative_number(o, "radius", 0.0f);
  } else if (type == "point") {
    l.type = LightType::Point;
    l.position = o.vec3("position");
    l.intensity = non_negative(o, "intensity");
    l.radius = non_negative_number(o, "radius", 0.0f);
  } else if (type == "area") {
    l.type = LightType::Area;
    l.corners = quad_corners(o, "corners");
    l.radiance = non_negative(o, "radiance");
    l.two_sided = boolean(o, "two_sided", false);
  } else {
    o.fail("type", "unknown light type '" + type + "' (directional, spot, point, area)");
  }
  o.reject_unknown_keys();
  return l;
}

namespace {

Material parse_material(JsonObject o, const std::string& name, const Path& scene_dir, TextureFiles& files) {
  Material m;
  m.name = name;
  const std::string type = o.string("type");
  if (type == "diffuse") {
    m.type = MaterialType::Diffuse;
    m.albedo = unit_interval(o, "albedo");
  } else if (type == "mirror") {
    m.type = MaterialType::Mirror;
    m.reflectance = unit_interval(o, "reflectance");
  } else if (type == "emissive") {
    m.type = MaterialType::Emissive;
    m.radiance = non_negative(o, "radiance");
  } else if (type == "phong") {
    m.type = MaterialType::Phong;
    m.albedo = unit_interval(o, "albedo");
    m.specular = unit_interval(o, "specular");
    m.exponent = positive(o, "exponent", 0.0f);
    const glm::vec3 sum = m.albedo + m.specular;
    if (sum.x > 1 || sum.y > 1 || sum.z > 1) o.fail("specular", "albedo + specular must be <= 1 per channel");
  } else if (type == "metallic_roughness") {  // glTF 2.0's pbrMetallicRoughness, its defaults
    m.type = MaterialType::MetallicRoughness;
    m.albedo = o.has("base_color") ? unit_interval(o, "base_color") : glm::vec3(1.0f);
    m.metallic = unit_number(o, "metallic", 1.0f);
    m.roughness = unit_number(o, "roughness", 1.0f);
  } else {
    o.fail("type", "unknown material type '" + type + "' (diffuse, mirror, emissive, phong, metallic_roughness)");
  }
  // Texture maps (common/scene/texture_json.h) where the type has the factor they multiply.
  if (type == "diffuse" || type == "phong" || type == "metallic_roughness") {
    m.base_color_map = parse_texture_map(o, "base_color_map", scene_dir, files);
    m.normal_map = parse_texture_map(o, "normal_map", scene_dir, files);
  }
  if (type == "emissive") m.emissive_map = parse_texture_map(o, "emissive_map", scene_dir, files);
  if (type == "metallic_roughness") {
    m.metallic_roughness_map = parse_texture_map(o, "metallic_roughness_map", scene_dir, files);
    m.occlusion_map = parse_texture_map(o, "occlusion_map", scene_dir, files);
  }
  o.reject_unknown_keys();
  return m;
}

// translate, rotate_deg about axis, scale: applied as scale, then rotation, then translation.
}  // namespace

glm::mat4 parse_transform(JsonObject o) {
  const glm::vec3 translate = o.vec3("translate", glm::vec3(0));
  const float rotate_deg = o.number("rotate_deg", 0.0f);
  const glm::vec3 axis = o.has("axis") ? direction(o, "axis") : glm::vec3(0, 1, 0);
  glm::vec3 scale(1.0f);
  if (o.has("scale")) {
    const Json& s = o.value()["scale"];
    scale = s.is_number() ? glm::vec3(o.number("scale")) : o.vec3("scale");
    if (scale.x == 0 || scale.y == 0 || scale.z == 0) o.fail("scale", "components must be non-zero");
  }
  o.reject_unknown_keys();
  glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
  m = glm::rotate(m, glm::radians(rotate_deg), axis);
  return glm::scale(m, scale);
}

namespace {

TriangleMesh parse_geometry(JsonObject& o, const std::string& type, const Path& scene_dir) {
  if (type == "quad") {
    return make_quad(quad_corners(o, "corners"));
  }
  if (type == "box") {
    const glm::vec3 size = o.vec3("size");
    if (!(size.x > 0 && size.y > 0 && size.z > 0)) o.fail("size", "components must be > 0");
    return make_box(size);
  }
  if (type == "sphere") {
    const float radius = positive(o, "radius", 1.0f);
    const int subdivisions = o.integer("subdivisions", 3);
    if (subdivisions < 0 || subdivisions > kMaxSphereSubdivisions)
      o.fail("subdivisions", "must be in [0, " + std::to_string(kMaxSphereSubdivisions) + "]");
    return make_sphere(radius, subdivisions);
  }
  if (type == "sphere_grid") {  // the scaling studies' scene: a triangle count from 10k to 10M
    const double triangles = o.number("triangles");
    if (!(triangles >= 1e4 && triangles <= 1e7) || triangles != std::floor(triangles))
      o.fail("triangles", "must be an integer from 10000 to 10000000");
    const float radius = positive(o, "radius", 1.0f);
    const float spacing = positive(o, "spacing", 3.0f * radius);
    return make_sphere_grid((long long)triangles, radius, spacing);
  }
  if (type == "mesh") {
    const Path obj = scene_dir / o.string("obj");
    try {
      return load_obj(obj);
    } catch (const InputError& e) {
      o.fail("obj", e.what());
    }
  }
  o.fail("type", "unknown shape type '" + type + "' (quad, box, sphere, sphere_grid, mesh, gltf)");
}

Environment parse_environment(JsonObject o, const Path& scene_dir) {
  Environment e;
  const std::string type = o.string("type");
  if (type == "constant") {
    e.type = EnvironmentType::Constant;
    e.radiance = non_negative(o, "radiance");
  } else if (type == "equirect") {
    e.type = EnvironmentType::Equirect;
    const Path file = scene_dir / o.string("file");
    const std::string ext = file.extension().string();
    if (ext != ".exr" && ext != ".hdr" && ext != ".EXR" && ext != ".HDR")
      o.fail("file", "'" + file.string() + "': expected an .exr or .hdr file");
    std::shared_ptr<Image> map;
    try {
      map = std::make_shared<Image>(equirect_map(read_image(file)));
    } catch (const InputError& error) {
      o.fail("file", error.what());
    }
    if (map->width() < 1 || map->height() < 1 || map->channel_count() < 1) o.fail("file", "image is empty");
    for (float v : map->data())
      if (!std::isfinite(v) || v < 0) o.fail("file", "'" + file.string() + "' holds a negative or non-finite value");
    e.equirect = std::move(map);
    e.rotation_deg = o.number("rotation_deg", 0.0f);
    e.scale = non_negative_number(o, "scale", 1.0f);
  } else if (type == "sky") {
    e.type = EnvironmentType::Sky;
    e.sun_direction = direction(o, "sun_direction");
  } else {
    o.fail("type", "unknown environment type '" + type + "' (constant, equirect, sky)");
  }
  o.reject_unknown_keys();
  return e;
}

}  // namespace

Scene parse_scene(const Json& document, const Path& source, const std::vector<SceneOverride>& light_overrides) {
  Scene scene;
  scene.source = source;
  JsonObject root(document, "", source);
  if (root.string("format") != "duorender-scene") root.fail("format", "expected \"duorender-scene\"");
  if (root.integer("version") != 1) root.fail("version", "unsupported version (this build reads version 1)");
  if (root.has("purpose")) scene.purpose = root.string("purpose");
  if (root.has("exercises")) {  // tags such as "shadow.acne": documentation, listed by duorender scenes
    const Json& tags = root.required("exercises");
    if (!tags.is_array()) root.fail("exercises", "expected an array of strings");
    for (std::size_t i = 0; i < tags.size(); ++i) {
      if (!tags[i].is_string()) json_fail(source, "/exercises/" + std::to_string(i), "expected a string");
      scene.exercises.push_back(tags[i].get<std::string>());
    }
  }
  // A camera of the scene's own is read first (its errors before the
  // shapes'); a glTF camera once the shapes have brought theirs.
  // A camera object with neither `gltf` nor `position` only sizes the first glTF camera.
  const bool own_camera = root.has("camera") && !root.required("camera").contains("gltf") &&
                          root.required("camera").contains("position");
  if (own_camera) scene.camera = parse_camera(root.object("camera"));

  std::map<std::string, std::uint32_t> material_index;
  if (root.has("materials")) {  // optional: glTF shapes bring their own
    JsonObject materials = root.object("materials");
    TextureFiles texture_files;
    for (const auto& item : materials.value().items()) {
      material_index[item.key()] = std::uint32_t(scene.materials.size());
      scene.materials.push_back(
          parse_material(materials.object(item.key()), item.key(), source.parent_path(), texture_files));
    }
  }

  if (root.has("lights")) {
    const Json& lights = root.required("lights");
    if (!lights.is_array()) root.fail("lights", "expected an array");
    std::set<std::string> names;
    for (std::size_t i = 0; i < lights.size(); ++i) {
      const std::string path = root.child_path("lights") + "/" + std::to_string(i);
      scene.lights.push_back(parse_light(JsonObject(lights[i], path, source)));
      if (!names.insert(scene.lights.back().name).second)
        json_fail(source, path + "/name", "duplicate light name '" + scene.lights.back().name + "'");
    }
  }

  const Json& shapes = root.required("shapes");
  if (!shapes.is_array() || shapes.empty()) root.fail("shapes", "expected a non-empty array");
  std::set<std::string> shape_names;
  std::vector<GltfCamera> gltf_cameras;
  LightOverrides imported_light_overrides{light_overrides, std::vector<bool>(light_overrides.size(), false)};
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    JsonObject o(shapes[i], root.child_path("shapes") + "/" + std::to_string(i), source);
    const std::string type = o.string("type");
    const std::string name = o.has("name") ? identifier(o, "name") : "shape" + std::to_string(i);
    if (!shape_names.insert(name).second) o.fail("name", "duplicate shape name '" + name + "'");
    if (type == "gltf") {
      add_gltf_shape(scene, o, name, source.parent_path(), material_index, gltf_cameras, imported_light_overrides);
      continue;
    }
    if (type == "mesh" && !o.has("material")) {
      add_obj_with_materials(scene, o, name, source.parent_path(), material_index);
      continue;
    }
    const std::string material = o.string("material");
    auto m = material_index.find(material);
    if (m == material_index.end()) o.fail("material", "unknown material '" + material + "'");
    TriangleMesh mesh = parse_geometry(o, type, source.parent_path());
    if (o.has("transform")) transform_mesh(mesh, parse_transform(o.object("transform")));
    o.reject_unknown_keys();
    mesh.name = name;
    mesh.material = m->second;
    mesh.object_id = std::uint32_t(scene.meshes.size() + 1);
    scene.meshes.push_back(std::move(mesh));
  }
  if (!own_camera) scene.camera = scene_camera(root, gltf_cameras);
  for (std::size_t i = 0; i < light_overrides.size(); ++i)
    if (!imported_light_overrides.taken[i])
      throw InputError(source.string() + ": --set " + light_overrides[i].key + ": nothing named '" +
                       overridden_light(light_overrides[i]) + "'");

  // Every emitter is a light and every area light an emitting mesh after the
  // shapes (common/scene/area_light.h).
  add_emitter_lights(scene);
  add_missing_tangents(scene);

  if (root.has("environment")) scene.environment = parse_environment(root.object("environment"), source.parent_path());
  if (root.has("animation")) {  // its tracks pose load_scene's frames; checked here as every key is
    root.required("animation");
    parse_animation(document, source);
  }
  apply_offset(scene, root);
  root.reject_unknown_keys();
  require_triangles(source.string(), scene.triangle_count());
  validate_meshes(scene);  // e.g. a textured material on a shape without uvs: an error of the file, not of a render
  return scene;
}

namespace {

// A glTF file named as the scene: the one shape, named after the file's stem
// (its characters outside identifier() replaced by '_'), with the file's own
// camera, lights and materials.
Json gltf_scene_document(const Path& path) {
  std::string name = path.stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  if (name.empty()) name = "asset";
  return Json{{"format", "duorender-scene"},
              {"version", 1},
              {"shapes", Json::array({Json{{"type", "gltf"}, {"name", name}, {"file", path.filename().string()}}})}};
}

bool is_gltf(const Path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".gltf" || extension == ".glb";
}

// The scene file's JSON document (a glTF file's: gltf_scene_document).
Json scene_document(const Path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(path.string() + ": " + (std::filesystem::exists(path) ? "not a regular file" : "no such file"));
  if (is_gltf(path)) return gltf_scene_document(path);
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot be read");
  try {
    return Json::parse(in);
  } catch (const Json::exception& e) {  // syntax errors, and numbers such as 1e999 that overflow
    throw InputError(path.string() + ": invalid JSON: " + e.what());
  }
}

}  // namespace

int scene_frame_count(const Path& path) { return std::max(1, parse_animation(scene_document(path), path).frames()); }
double scene_frame_rate(const Path& path) { return parse_animation(scene_document(path), path).fps; }

Scene load_scene(const Path& path, const std::vector<SceneOverride>& overrides, int frame) {
  Json document = scene_document(path);
  std::vector<SceneOverride> posed;
  if (frame >= 0) {
    const Animation animation = parse_animation(document, path);
    const int frames = std::max(1, animation.frames());
    if (frame >= frames)
      throw InputError(path.string() + ": frame " + std::to_string(frame) + " of a scene with " +
                       std::to_string(frames) + " frame(s)");
    if (animation) posed = frame_overrides(animation, frame);
  }
  const bool posed_by_tracks = !posed.empty();
  posed.insert(posed.end(), overrides.begin(), overrides.end());  // --set after the tracks: it wins
  std::vector<SceneOverride> light_overrides;
  try {
    light_overrides = apply_overrides(document, posed);
  } catch (const InputError& e) {
    throw InputError(path.string() + ": " + e.what());
  }
  Scene scene = parse_scene(document, path, light_overrides);
  if (frame > 0 && posed_by_tracks) scene.bake_pose = std::make_shared<const Scene>(load_scene(path, overrides, 0));
  return scene;
}

}  // namespace duo
