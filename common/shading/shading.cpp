#include "common/shading/shading.h"

#include <cmath>

#include "common/scene/area_light.h"

namespace duo::shading {

LightParams light_params(const Light& light) {
  switch (light.type) {
    case LightType::Directional:
      return LightParams{DUO_LIGHT_DIRECTIONAL, light.position, light.direction, light.irradiance, 1.0f, 1.0f, 0};
    case LightType::Spot:
      return LightParams{DUO_LIGHT_SPOT, light.position, light.direction, light.intensity,
                         std::cos(glm::radians(light.inner_deg)), std::cos(glm::radians(light.outer_deg)), 0};
    case LightType::Area:
      return LightParams{DUO_LIGHT_AREA, area_light_centre(light), area_light_normal(light),
                         light.radiance * area_light_area(light), -1.0f, -1.0f, light.two_sided ? 1 : 0};
    case LightType::Point:
      break;
  }
  return LightParams{DUO_LIGHT_POINT, light.position, light.direction, light.intensity, -1.0f, -1.0f, 0};
}

}  // namespace duo::shading
