#include "tests/support/scene_builders.h"

#include "common/scene/area_light.h"

#include <utility>

namespace duo::test {

std::uint32_t add_material(Scene& scene, Material material) {
  scene.materials.push_back(std::move(material));
  return std::uint32_t(scene.materials.size() - 1);
}

std::uint32_t add_mesh(Scene& scene, TriangleMesh mesh, std::uint32_t material, const std::string& name) {
  mesh.name = name;
  mesh.material = material;
  mesh.object_id = std::uint32_t(scene.meshes.size() + 1);
  scene.meshes.push_back(std::move(mesh));
  return scene.meshes.back().object_id;
}

Material diffuse(glm::vec3 albedo) {
  Material m;
  m.name = "diffuse";
  m.albedo = albedo;
  return m;
}

Material mirror(glm::vec3 reflectance) {
  Material m;
  m.name = "mirror";
  m.type = MaterialType::Mirror;
  m.reflectance = reflectance;
  return m;
}

std::uint32_t add_emitter(Scene& scene, TriangleMesh mesh, glm::vec3 radiance, const std::string& name) {
  const std::uint32_t id = add_mesh(scene, std::move(mesh), add_material(scene, emissive(radiance)), name);
  add_emitter_lights(scene);
  return id;
}

Scene spot_lit_cornell_box(Scene cornell) {
  remove_area_lights(cornell);
  cornell.lights = {spot("ceiling", {278.0f, 547.5f, 279.5f}, {0, -1, 0}, {1e6f, 8.5e5f, 6.5e5f}, 40.0f, 65.0f)};
  return cornell;
}

Material emissive(glm::vec3 radiance) {
  Material m;
  m.name = "emissive";
  m.type = MaterialType::Emissive;
  m.radiance = radiance;
  return m;
}

Material phong(glm::vec3 albedo, glm::vec3 specular, float exponent) {
  Material m;
  m.name = "phong";
  m.type = MaterialType::Phong;
  m.albedo = albedo;
  m.specular = specular;
  m.exponent = exponent;
  return m;
}

Material metallic_roughness(glm::vec3 base_color, float metallic, float roughness) {
  Material m;
  m.name = "metallic_roughness";
  m.type = MaterialType::MetallicRoughness;
  m.albedo = base_color;
  m.metallic = metallic;
  m.roughness = roughness;
  return m;
}

Light directional(const std::string& name, glm::vec3 direction, glm::vec3 irradiance) {
  return {.name = name,
          .type = LightType::Directional,
          .direction = glm::normalize(direction),
          .irradiance = irradiance};
}

Light point(const std::string& name, glm::vec3 position, glm::vec3 intensity) {
  return {.name = name, .type = LightType::Point, .position = position, .intensity = intensity};
}

Light spot(const std::string& name, glm::vec3 position, glm::vec3 direction, glm::vec3 intensity, float inner_deg,
           float outer_deg) {
  return {.name = name,
          .type = LightType::Spot,
          .position = position,
          .direction = glm::normalize(direction),
          .intensity = intensity,
          .inner_deg = inner_deg,
          .outer_deg = outer_deg};
}

TriangleMesh ground(glm::vec3 c, float half) {
  // Counter-clockwise seen from above, as the Cornell floor in scenes/cornell-box.json.
  return make_quad({c + glm::vec3(half, 0, -half), c + glm::vec3(-half, 0, -half), c + glm::vec3(-half, 0, half),
                    c + glm::vec3(half, 0, half)});
}

TriangleMesh translated(TriangleMesh mesh, glm::vec3 offset) {
  for (glm::vec3& p : mesh.positions) p += offset;
  return mesh;
}

Camera camera(glm::vec3 position, glm::vec3 look_at, int width, int height, float vfov_deg, glm::vec3 up) {
  return {.position = position, .look_at = look_at, .up = up, .vfov_deg = vfov_deg, .width = width, .height = height};
}

}  // namespace duo::test
