#pragma once
// Scene pieces built in code for the backends' test suites: materials, lights,
// meshes and a camera, each with only the fields a test sets.
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "common/scene/scene.h"
#include "common/scene/shapes.h"

namespace duo::test {

// Appends a material; returns its index, for add_mesh (meshes may share one).
std::uint32_t add_material(Scene& scene, Material material);
// Appends a mesh with material index `material` and the next object id
// (meshes[i] has id i + 1); returns that id.
std::uint32_t add_mesh(Scene& scene, TriangleMesh mesh, std::uint32_t material, const std::string& name);

// An emissive mesh of uniform `radiance` (W/(m²·sr)): its material, the mesh,
// and the two-sided area light every emitter is (common/scene/area_light.h),
// named `name`. Returns the object id.
std::uint32_t add_emitter(Scene& scene, TriangleMesh mesh, glm::vec3 radiance, const std::string& name);

Material diffuse(glm::vec3 albedo);
Material mirror(glm::vec3 reflectance);
Material emissive(glm::vec3 radiance);
// glTF's metallic-roughness (base colour, metallic and roughness in [0, 1]).
Material phong(glm::vec3 albedo, glm::vec3 specular, float exponent);  // albedo + specular <= 1
Material metallic_roughness(glm::vec3 base_color, float metallic, float roughness);

// Directions need not be unit: they are normalized, as the scene loader does.
Light directional(const std::string& name, glm::vec3 direction, glm::vec3 irradiance);
Light point(const std::string& name, glm::vec3 position, glm::vec3 intensity);
// A point light's arguments, then the cone: the order of the Light's fields.
Light spot(const std::string& name, glm::vec3 position, glm::vec3 direction, glm::vec3 intensity, float inner_deg,
           float outer_deg);

// A square of side 2·half centred on `centre`, facing +y.
TriangleMesh ground(glm::vec3 centre, float half);
TriangleMesh translated(TriangleMesh mesh, glm::vec3 offset);

// The bundled Cornell box (as loaded) with its area light replaced by the
// spot that stood in for it before area lights: 2 mm under the light's
// centre, pointing down, 40°/65° cone, intensity (1e6, 8.5e5, 6.5e5) W/sr,
// named "ceiling". A hard light both backends shade with the same formula,
// for the tests of that contract.
Scene spot_lit_cornell_box(Scene cornell);

Camera camera(glm::vec3 position, glm::vec3 look_at, int width, int height, float vfov_deg = 45.0f,
              glm::vec3 up = {0, 1, 0});

}  // namespace duo::test
