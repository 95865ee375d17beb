#pragma once
// Near and far planes fitted to the scene's bounding box, for the camera and
// for the lights' perspective shadow maps. Fitting keeps depth precision where
// the geometry is, and never clips any of it: far covers the farthest box
// corner, and near lies in front of the nearest point of the box anywhere in
// the frustum (the box distance shortened by the frustum's widest angle).
#include <glm/glm.hpp>

#include "common/scene/mesh.h"

namespace duo::raster {

struct DepthRange {
  float near = 0.0f;  // distance along the view axis, world units, > 0
  float far = 0.0f;   // distance along the view axis, world units, > near
};

// Distance from p to the nearest point of the box (0 inside it).
float box_distance(glm::vec3 p, const Bounds3& bounds);

// A perspective view from `eye` along unit `forward` whose corner rays make
// an angle θ with forward, cos θ = cos_corner. near is at least
// min_near_over_far · far, which bounds the depth precision lost to a tiny near
// (geometry nearer than that is clipped). An empty box gives {1e-3, 1}.
DepthRange fit_perspective_depth(glm::vec3 eye, glm::vec3 forward, float cos_corner, const Bounds3& bounds,
                                 float min_near_over_far);

// The same for the six 90° faces of a cube map centred at `eye`: one range
// that holds the box on every face.
DepthRange fit_cube_depth(glm::vec3 eye, const Bounds3& bounds, float min_near_over_far);

}  // namespace duo::raster
