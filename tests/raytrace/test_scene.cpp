#include "test_scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <utility>

#include <gtest/gtest.h>

#include "common/image/image_io.h"
#include "raytrace/raytrace_renderer.h"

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

Material emissive(glm::vec3 radiance) {
  Material m;
  m.name = "emissive";
  m.type = MaterialType::Emissive;
  m.radiance = radiance;
  return m;
}

Light directional(const std::string& name, glm::vec3 direction, glm::vec3 irradiance) {
  Light l;
  l.name = name;
  l.type = LightType::Directional;
  l.direction = glm::normalize(direction);
  l.irradiance = irradiance;
  return l;
}

Light point(const std::string& name, glm::vec3 position, glm::vec3 intensity) {
  Light l;
  l.name = name;
  l.type = LightType::Point;
  l.position = position;
  l.intensity = intensity;
  return l;
}

Light spot(const std::string& name, glm::vec3 position, glm::vec3 direction, glm::vec3 intensity,
           float inner_deg, float outer_deg) {
  Light l = point(name, position, intensity);
  l.type = LightType::Spot;
  l.direction = glm::normalize(direction);
  l.inner_deg = inner_deg;
  l.outer_deg = outer_deg;
  return l;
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

Camera camera(glm::vec3 position, glm::vec3 look_at, int width, int height, float vfov_deg) {
  Camera c;
  c.position = position;
  c.look_at = look_at;
  c.width = width;
  c.height = height;
  c.vfov_deg = vfov_deg;
  return c;
}

glm::vec3 pixel_direction(const Camera& camera, int x, int y) {
  return primary_ray_direction(camera, float(x) + 0.5f, float(y) + 0.5f);
}

std::optional<float> ray_plane(glm::vec3 origin, glm::vec3 dir, glm::vec3 n, glm::vec3 on_plane) {
  const double den = glm::dot(glm::dvec3(n), glm::dvec3(dir));
  if (den == 0.0) return std::nullopt;
  const double t = glm::dot(glm::dvec3(n), glm::dvec3(on_plane) - glm::dvec3(origin)) / den;
  if (!(t > 0.0)) return std::nullopt;
  return float(t);
}

bool segment_hits_box(glm::vec3 origin, glm::vec3 dir, float tmax, const Bounds3& box) {
  // Slab test in double, so the reference is more precise than what it checks.
  double t0 = 0.0, t1 = tmax;
  for (int a = 0; a < 3; ++a) {
    const double o = origin[a], d = dir[a];
    if (d == 0.0) {
      if (o < box.min[a] || o > box.max[a]) return false;
      continue;
    }
    double near = (box.min[a] - o) / d, far = (box.max[a] - o) / d;
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1) return false;
  }
  return true;
}

Bounds3 grown(Bounds3 box, float margin) {
  box.min -= glm::vec3(margin);
  box.max += glm::vec3(margin);
  return box;
}

RenderResult render(const Scene& scene, int threads) {
  Settings settings;
  return raytrace::render(scene, settings, {.threads = threads});
}

float value(const Image& image, int x, int y, const std::string& channel) {
  return image.at(x, y, image.channel(channel));
}

glm::vec3 beauty(const Image& image, int x, int y) {
  return {value(image, x, y, "R"), value(image, x, y, "G"), value(image, x, y, "B")};
}

void save_if_failed(const Image& image, const std::string& name) {
  if (!::testing::Test::HasFailure()) return;
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / ("raytrace_" + name + ".exr");
  try {
    write_image(image, path);
    std::cerr << "actual image written to " << path << "\n";
  } catch (const std::exception& e) {
    std::cerr << "could not write " << path << ": " << e.what() << "\n";
  }
}

}  // namespace duo::test
