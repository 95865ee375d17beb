#pragma once
// Materials of the scene format (linear-light RGB).
#include <string>

#include <glm/glm.hpp>

namespace duo {

enum class MaterialType { Diffuse, Mirror, Emissive };

struct Material {
  std::string name;
  MaterialType type = MaterialType::Diffuse;
  glm::vec3 albedo{0.0f};       // diffuse: Lambertian reflectance in [0, 1]
  glm::vec3 reflectance{0.0f};  // mirror: specular reflectance in [0, 1]
  glm::vec3 radiance{0.0f};     // emissive: emitted radiance, W/(m²·sr)
};

}  // namespace duo
