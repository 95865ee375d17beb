#include "common/shading/shading.h"

#include <cmath>


namespace duo::shading {

LightParams light_params(const Light& light) {
  switch (light.type) {
    case LightType::Directional:
      return LightParams{DUO_LIGHT_DIRECTIONAL, light.position, light.direction, light.irradiance, 1.0f, 1.0f, 0};
    case LightType::Spot:
      return LightParams{DUO_LIGHT_SPOT, light.position, light.direction, light.intensity,
                         std::cos(glm::radians(light.inner_deg)), std::cos(glm::radians(light.outer_deg)), 0};
    case LightType::Area:
      // A flat emitter is its cosine lobe at its centroid; any other shape an
      // isotropic point there of its mean intensity L·A/4 (Cauchy: a convex
      // body's projected area averages a quarter of its surface area).
      if (light.flat)
        return LightParams{DUO_LIGHT_AREA, light.position, light.direction, light.radiance * light.area, -1.0f, -1.0f,
                           light.two_sided ? 1 : 0};
      return LightParams{DUO_LIGHT_POINT, light.position, light.direction, light.radiance * (0.25f * light.area), -1.0f,
                         -1.0f, 0};
    case LightType::Point:
      break;
  }
  return LightParams{DUO_LIGHT_POINT, light.position, light.direction, light.intensity, -1.0f, -1.0f, 0};
}

}  // namespace duo::shading
