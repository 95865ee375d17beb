#include "common/shading/shading.h"

#include <cmath>

namespace duo::shading {

LightParams light_params(const Light& light) {
  switch (light.type) {
    case LightType::Directional:
      return LightParams(DUO_LIGHT_DIRECTIONAL, light.position, light.direction, light.irradiance, 1.0f, 1.0f);
    case LightType::Spot:
      return LightParams(DUO_LIGHT_SPOT, light.position, light.direction, light.intensity,
                         std::cos(glm::radians(light.inner_deg)), std::cos(glm::radians(light.outer_deg)));
    case LightType::Point:
      break;
  }
  return LightParams(DUO_LIGHT_POINT, light.position, light.direction, light.intensity, -1.0f, -1.0f);
}

}  // namespace duo::shading
