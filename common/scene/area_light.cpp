#include "common/scene/area_light.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "common/scene/shapes.h"
#include "common/scene/texture_lookup.h"
#include "common/util/error.h"

namespace duo {

std::string area_light_name(const Light& light) { return "light." + light.name; }

TriangleMesh area_light_mesh(const Light& light) {
  TriangleMesh mesh = make_quad(light.corners);
  mesh.name = area_light_name(light);
  return mesh;
}

void summarize_emitter(Light& light, const TriangleMesh& mesh) {
  // In double: a mesh of millions of triangles sums without drift.
  glm::dvec3 weighted_centre(0.0), weighted_normal(0.0);
  double area = 0.0;
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
    const glm::dvec3 cross = glm::cross(b - a, c - a);
    const double twice = glm::length(cross);
    if (!(twice > 0.0)) continue;
    area += 0.5 * twice;
    weighted_centre += (0.5 * twice / 3.0) * (a + b + c);
    weighted_normal += 0.5 * cross;  // area × unit normal
  }
  light.area = float(area);
  light.position = area > 0.0 ? glm::vec3(weighted_centre / area) : glm::vec3(0.0f);
  // Flat: |Σ Aᵢ nᵢ| = Σ Aᵢ exactly when every normal agrees; 1e-4 allows float
  // vertices on a plane (a 0.8° fold of half the area already breaks it).
  const double aligned = glm::length(weighted_normal);
  light.flat = area > 0.0 && aligned >= (1.0 - 1e-4) * area;
  if (light.corners != std::array<glm::vec3, 4>{})  // a quad light of the scene file
    light.direction = make_quad(light.corners).normals[0];  // the quad's Newell normal (shapes.cpp)
  else
    light.direction = light.flat ? glm::vec3(weighted_normal / aligned) : glm::vec3(0.0f);
}

glm::vec3 mean_emission(const TriangleMesh& mesh, const TextureMap& map) {
  // Each triangle split 4 × 4 into 16 similar ones, the map read at their
  // centroids, weighted by area: exact for a map linear over a sixteenth.
  glm::dvec3 sum(0.0);
  double area = 0.0;
  for (const glm::uvec3& t : mesh.triangles) {
    const double a = 0.5 * double(glm::length(glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                                                          mesh.positions[t.z] - mesh.positions[t.x])));
    if (!(a > 0.0)) continue;
    glm::dvec3 texels(0.0);
    int count = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; i + j < 4; ++j)
        for (int flip = 0; flip < (i + j < 3 ? 2 : 1); ++flip) {
          // Sub-triangle centroid in barycentrics (b1, b2): up (flip 0) or down (flip 1).
          const double b1 = (i + (flip ? 2.0 : 1.0) / 3.0) / 4.0, b2 = (j + (flip ? 2.0 : 1.0) / 3.0) / 4.0;
          const glm::vec2 uv = float(1.0 - b1 - b2) * mesh.uvs[t.x] + float(b1) * mesh.uvs[t.y] + float(b2) * mesh.uvs[t.z];
          texels += glm::dvec3(texture_lookup(map, uv, true));
          ++count;
        }
    sum += a * texels / double(count);
    area += a;
  }
  return area > 0.0 ? glm::vec3(sum / area) : glm::vec3(0.0f);
}

void add_emitter_lights(Scene& scene) {
  const std::string where = scene.source.empty() ? std::string("scene") : scene.source.string();
  // Area lights of the scene file (given by corners) first: their quads
  // follow the shapes in the order of the lights.
  const std::size_t shapes = scene.meshes.size();
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    Light& light = scene.lights[i];
    if (light.type != LightType::Area || light.mesh >= 0) continue;
    Material emitter;
    emitter.name = area_light_name(light);
    emitter.type = MaterialType::Emissive;
    emitter.radiance = light.radiance;
    TriangleMesh mesh = area_light_mesh(light);
    mesh.material = std::uint32_t(scene.materials.size());
    mesh.object_id = std::uint32_t(scene.meshes.size() + 1);
    mesh.area_light = std::int32_t(i);
    light.mesh = std::int32_t(scene.meshes.size());
    scene.materials.push_back(std::move(emitter));
    scene.meshes.push_back(std::move(mesh));
  }
  // Then emissive shapes (not the quads just added) become lights.
  for (std::size_t i = 0; i < shapes; ++i) {
    TriangleMesh& mesh = scene.meshes[i];
    if (mesh.area_light >= 0 || mesh.material >= scene.materials.size()) continue;
    const Material& material = scene.materials[mesh.material];
    if (material.type != MaterialType::Emissive) continue;
    Light light;
    light.type = LightType::Area;
    // Named after its mesh, '.' made '_' (a glTF part <shape>.<node> is light <shape>_<node>);
    // a name met again takes _2, _3, ….
    std::string base = mesh.name;
    std::replace(base.begin(), base.end(), '.', '_');
    const auto taken = [&](const std::string& name) {
      return std::any_of(scene.lights.begin(), scene.lights.end(), [&](const Light& l) { return l.name == name; });
    };
    for (const Light& other : scene.lights)
      if (other.name == base && !(other.mesh >= 0 && scene.meshes[std::size_t(other.mesh)].name == mesh.name))
        throw InputError(where + ": the emissive shape '" + mesh.name + "' is an area light named '" + base +
                         "', which another light already is");
    light.name = base;
    for (int k = 2; taken(light.name); ++k) light.name = base + "_" + std::to_string(k);
    light.radiance = material.radiance;
    if (material.emissive_map && mesh.uvs.size() == mesh.positions.size())
      light.radiance *= mean_emission(mesh, material.emissive_map);
    light.two_sided = true;
    light.mesh = std::int32_t(i);
    mesh.area_light = std::int32_t(scene.lights.size());
    scene.lights.push_back(std::move(light));
  }
  for (Light& light : scene.lights)
    if (light.type == LightType::Area) summarize_emitter(light, scene.meshes[std::size_t(light.mesh)]);
}

std::vector<Light> remove_area_lights(Scene& scene) {
  std::vector<Light> removed;
  std::vector<std::int32_t> meshes;
  for (auto light = scene.lights.begin(); light != scene.lights.end();)
    if (light->type == LightType::Area) {
      meshes.push_back(light->mesh);
      removed.push_back(std::move(*light));
      light = scene.lights.erase(light);
    } else {
      ++light;
    }
  std::sort(meshes.begin(), meshes.end(), std::greater<>());
  for (std::int32_t m : meshes)
    if (m >= 0 && std::size_t(m) < scene.meshes.size()) scene.meshes.erase(scene.meshes.begin() + m);
  return removed;
}

}  // namespace duo
