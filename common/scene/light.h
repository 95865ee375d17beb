#pragma once
// Lights of the scene format. Units are radiometric and linear-light RGB:
// directional lights give irradiance (W/m² on a surface facing them), point and
// spot lights give radiant intensity (W/sr), area lights radiance (W/(m²·sr)).
// Every emitter is an area light (common/scene/area_light.h).
// A light of zero size (radius, angular radius) is a hard light. Evaluated by
// common/shading.
#include <array>
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

namespace duo {

enum class LightType { Directional, Spot, Point, Area };

// The scene format's name of the type: "directional", "spot", "point", "area".
inline const char* light_type_name(LightType type) {
  switch (type) {
    case LightType::Directional: return "directional";
    case LightType::Spot: return "spot";
    case LightType::Point: return "point";
    case LightType::Area: return "area";
  }
  return "?";
}

struct Light {
  std::string name;
  LightType type = LightType::Directional;
  glm::vec3 position{0.0f};             // spot, point: world units; area: the emitter's area-weighted centroid
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // directional, spot: unit, the way light travels;
                                           // area (flat only): unit normal of the emitting side
  glm::vec3 irradiance{0.0f};           // directional: W/m², RGB
  glm::vec3 intensity{0.0f};            // spot, point: W/sr, RGB
  float inner_deg = 0.0f;               // spot: full intensity inside this half-angle, degrees
  float outer_deg = 0.0f;               // spot: no light outside this half-angle, degrees
  float radius = 0.0f;                  // spot, point: radius of the emitting sphere, world units; 0 = a point
  float angular_radius_deg = 0.0f;      // directional: angular radius of the sun's disc, degrees; 0 = hard
  std::array<glm::vec3, 4> corners{};   // area from the scene file: the emitting quad, wound like a `quad` shape
  glm::vec3 radiance{0.0f};             // area: emitted radiance, W/(m²·sr), RGB
  bool two_sided = false;               // area: emits on both sides (else towards `direction`)
  // area: the emitter, filled by add_emitter_lights (area_light.h)
  std::int32_t mesh = -1;               // index of its emitting mesh in Scene::meshes
  float area = 0.0f;                    // of that mesh, world units²
  bool flat = true;                     // every triangle in one plane (then `direction` is its normal)
};

}  // namespace duo
