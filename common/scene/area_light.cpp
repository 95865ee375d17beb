#include "common/scene/area_light.h"

#include "common/scene/shapes.h"

namespace duo {

glm::vec3 area_light_centre(const Light& light) {
  const auto& c = light.corners;
  return 0.25f * (c[0] + c[1] + c[2] + c[3]);
}

glm::vec3 area_light_normal(const Light& light) {
  return make_quad(light.corners).normals[0];  // Newell's method, written once in shapes.cpp
}

float area_light_area(const Light& light) { return quad_area(light.corners); }

std::string area_light_name(const Light& light) { return "light." + light.name; }

TriangleMesh area_light_mesh(const Light& light) {
  TriangleMesh mesh = make_quad(light.corners);
  mesh.name = area_light_name(light);
  return mesh;
}

}  // namespace duo
