#pragma once
// Scenes built in code for the ray tracer's tests, and the analytic geometry
// the tests check renders against.
#include <cstdint>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "common/render/render_result.h"
#include "common/scene/scene.h"
#include "common/scene/shapes.h"

namespace duo::test {

// Appends a material / a mesh; the mesh gets the next object id (meshes[i] has id i + 1).
std::uint32_t add_material(Scene& scene, Material material);
std::uint32_t add_mesh(Scene& scene, TriangleMesh mesh, std::uint32_t material, const std::string& name);

Material diffuse(glm::vec3 albedo);
Material mirror(glm::vec3 reflectance);
Material emissive(glm::vec3 radiance);

Light directional(const std::string& name, glm::vec3 direction, glm::vec3 irradiance);
Light point(const std::string& name, glm::vec3 position, glm::vec3 intensity);
Light spot(const std::string& name, glm::vec3 position, glm::vec3 direction, glm::vec3 intensity,
           float inner_deg, float outer_deg);

// A square of side 2·half at height y, facing +y.
TriangleMesh ground(glm::vec3 centre, float half);
TriangleMesh translated(TriangleMesh mesh, glm::vec3 offset);

Camera camera(glm::vec3 position, glm::vec3 look_at, int width, int height, float vfov_deg = 45.0f);

// The primary ray of pixel (x, y), exactly as the renderer forms it.
glm::vec3 pixel_direction(const Camera& camera, int x, int y);

// Parameter t > 0 where the ray origin + t·dir meets the plane dot(n, p) = dot(n, on_plane).
std::optional<float> ray_plane(glm::vec3 origin, glm::vec3 dir, glm::vec3 n, glm::vec3 on_plane);

// Whether the segment origin + t·dir, t in (0, tmax], meets the box (slab test).
bool segment_hits_box(glm::vec3 origin, glm::vec3 dir, float tmax, const Bounds3& box);
Bounds3 grown(Bounds3 box, float margin);  // margin < 0 shrinks

// The ray tracer with default settings and `threads` threads (0 = all).
RenderResult render(const Scene& scene, int threads = 0);

// Channel value of pixel (x, y) by name.
float value(const Image& image, int x, int y, const std::string& channel);
glm::vec3 beauty(const Image& image, int x, int y);

// Writes `image` as <TempDir>/raytrace_<name>.exr when the running test has
// failed, so the failure can be looked at; prints the path.
void save_if_failed(const Image& image, const std::string& name);

}  // namespace duo::test
