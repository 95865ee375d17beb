#pragma once
// Moving a whole scene: the `offset` of a scene file (far-from-origin studies)
// and the rasterizer's camera-relative frame (raster/raster_renderer.cpp).
#include <glm/glm.hpp>

#include "common/scene/scene.h"

namespace duo {

// Adds `offset` to every position: mesh vertices, spot and point light
// positions, area-light corners, the camera's position and look_at.
// Directions and the environment (infinitely far) do not move. Each
// coordinate is summed in double and rounded to float once.
void translate(Scene& scene, glm::dvec3 offset);

}  // namespace duo
