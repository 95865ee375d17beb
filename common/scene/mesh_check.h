#pragma once
// The checks every backend makes of a flattened scene's meshes before using
// them, so that both refuse the same input with the same message.
#include <cstdint>

#include <glm/glm.hpp>

#include "common/scene/scene.h"

namespace duo {

// Throws InputError naming the scene file and the shape for: a normal count
// different from the position count, a material or triangle index out of
// range, a position or normal that is not a finite number (NaN or ±inf, say
// from a mesh built in code or a glTF buffer), an emissive mesh that is not
// an area light's (common/scene/area_light.h) or an emitter link that does
// not hold; texture coordinates or tangents of the wrong count or not finite,
// or missing where the material's maps need them.
void validate_meshes(const Scene& scene);

// Zero area in float, as both backends compute it: such a triangle cannot be
// hit or produce a fragment; the backends drop it and count it.
inline bool zero_area(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  return n.x == 0.0f && n.y == 0.0f && n.z == 0.0f;
}

}  // namespace duo
