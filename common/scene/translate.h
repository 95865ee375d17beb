#pragma once
// Moving a whole scene: the `offset` of a scene file (far-from-origin studies)
// and the camera-relative frame both backends render in.
#include <optional>

#include <glm/glm.hpp>

#include "common/scene/scene.h"

namespace duo {

// Adds `offset` to every position: mesh vertices, spot, point and area light
// positions, area-light corners, the camera's position and look_at.
// Directions and the environment (infinitely far) do not move. Each
// coordinate is summed in double and rounded to float once.
void translate(Scene& scene, glm::dvec3 offset);

// Where the camera-relative frame has its origin: the camera position
// snapped to a grid of g = 2^(⌈log₂ S⌉ + 1), S the scene's size (its largest
// extent or the camera's distance from its centre, per axis). Far from the
// world origin, world coordinates carry ulp(|p|) (6 cm at 10⁶) into every
// matrix, stored position and ray origin; in the frame every coordinate is
// within ~2g, the size of what is seen. On the grid, v − origin is exact for a
// vertex near the camera (both are multiples of ulp(v)), so the frame holds
// the world's geometry unchanged. A camera within g/2 of the world origin
// gives origin 0: there world coordinates are already as fine, and finer near
// 0 than a frame around the camera would be (a flat card at z = 0 keeps z = 0,
// not ulp(4)). Origin 0 as well where a vertex or the camera is not finite.
glm::dvec3 camera_frame_origin(const Scene& scene);

// A scene in the camera-relative frame: the world scene itself where the
// frame's origin is 0, else a copy translated by −origin.
class CameraRelativeScene {
 public:
  // `enabled` false: the world frame (origin 0), for comparisons.
  CameraRelativeScene(const Scene& world, bool enabled);
  const Scene& scene() const { return moved_ ? *moved_ : world_; }
  glm::dvec3 origin() const { return origin_; }  // world position of the frame's origin
  bool moved() const { return moved_.has_value(); }

 private:
  const Scene& world_;
  glm::dvec3 origin_{0.0};
  std::optional<Scene> moved_;
};

}  // namespace duo
