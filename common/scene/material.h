#pragma once
// Materials of the scene format (linear-light RGB).
#include <string>

#include <glm/glm.hpp>

namespace duo {

enum class MaterialType { Diffuse, Mirror, Emissive, Phong };

struct Material {
  std::string name;
  MaterialType type = MaterialType::Diffuse;
  glm::vec3 albedo{0.0f};       // diffuse: Lambertian reflectance in [0, 1]
  glm::vec3 reflectance{0.0f};  // mirror: specular reflectance in [0, 1]
  glm::vec3 radiance{0.0f};     // emissive: emitted radiance, W/(m²·sr)
  // phong: normalized, energy-conserving Blinn-Phong, albedo (above) as its
  // diffuse part; albedo + specular <= 1 per channel.
  glm::vec3 specular{0.0f};     // phong: specular reflectance in [0, 1]
  float exponent = 0.0f;        // phong: Blinn-Phong exponent, > 0
};

}  // namespace duo
