#pragma once
// Lights of the scene format. Units are radiometric and linear-light RGB:
// directional lights give irradiance (W/m² on a surface facing them), point and
// spot lights give radiant intensity (W/sr). Evaluated by common/shading.
#include <string>

#include <glm/glm.hpp>

namespace duo {

enum class LightType { Directional, Spot, Point };

struct Light {
  std::string name;
  LightType type = LightType::Directional;
  glm::vec3 position{0.0f};             // spot, point: world units
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // directional, spot: unit, the way light travels
  glm::vec3 irradiance{0.0f};           // directional: W/m², RGB
  glm::vec3 intensity{0.0f};            // spot, point: W/sr, RGB
  float inner_deg = 0.0f;               // spot: full intensity inside this half-angle, degrees
  float outer_deg = 0.0f;               // spot: no light outside this half-angle, degrees
};

}  // namespace duo
