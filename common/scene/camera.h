#pragma once
// The pinhole camera both backends share. Pixel (x, y) samples the ray through
// its centre (x + 0.5, y + 0.5); row 0 is the top of the image. The rasterizer
// uses view_matrix() and projection_matrix(), the ray tracer primary_ray(); the
// two describe the same projection, so primary visibility agrees away from
// silhouettes.
#include <optional>

#include <glm/glm.hpp>

#include "common/util/resource_limits.h"  // kMaxImageSide

namespace duo {

struct Camera {
  glm::vec3 position{0.0f};
  glm::vec3 look_at{0.0f, 0.0f, -1.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float vfov_deg = 45.0f;  // full vertical field of view, degrees, (0, 180)
  int width = 512;         // pixels
  int height = 512;        // pixels

  float aspect() const { return float(width) / float(height); }
};

// Orthonormal camera frame: forward points at look_at, right = forward × up.
struct CameraFrame {
  glm::vec3 forward, right, up;
};
CameraFrame camera_frame(const Camera& camera);

// Generates primary rays with the camera frame and film scale computed once, for
// render loops; primary_ray_direction is the same formula for one-off use.
class PrimaryRays {
 public:
  explicit PrimaryRays(const Camera& camera);
  // Unit direction of the ray through film position (px, py) in pixels, measured
  // from the top-left corner of the image (so a pixel centre is x + 0.5, y + 0.5).
  // The unnormalized direction is affine in (px, py), so it is the top-left
  // corner's plus px and py steps: no division per ray (render loops call this
  // for every camera sample).
  glm::vec3 direction(float px, float py) const { return glm::normalize(corner_ + px * step_x_ + py * step_y_); }

 private:
  glm::vec3 corner_;          // forward − tan(vfov/2)·aspect·right + tan(vfov/2)·up
  glm::vec3 step_x_, step_y_; // film-plane offset of one pixel right, one pixel down
};

// The inverse of PrimaryRays: the film position (px, py) in pixels of world
// point p, whose ray direction(px, py) passes through p; nullopt for a
// point not in front of the camera (on or behind its film plane).
std::optional<glm::vec2> film_position(const Camera& camera, glm::vec3 p);

inline glm::vec3 primary_ray_direction(const Camera& camera, float px, float py) {
  return PrimaryRays(camera).direction(px, py);
}

// OpenGL view and projection (right-handed, clip z in [-1, 1]) matching
// primary_ray_direction. near and far are distances along the view axis.
glm::mat4 view_matrix(const Camera& camera);
glm::mat4 projection_matrix(const Camera& camera, float near, float far);

}  // namespace duo
