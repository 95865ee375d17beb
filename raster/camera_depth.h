#pragma once
// The camera's depth buffer: its format, its direction and its near/far
// planes. Used by the G-buffer pass and by every pass that draws the camera's
// view again to find the G-buffer's surfaces (ao_apply, the planar-shadow
// masks), so all of them resolve the same surface where two are close.
//
// The default is reversed-Z into float32: the projection is remapped so clip
// z runs from w at near to 0 at far, glClipControl(ZERO_TO_ONE), the depth
// test GREATER, cleared to 0. Float's exponent then cancels the 1/z
// crowding, and precision is close to uniform in relative distance (Reed,
// "Depth Precision Visualized", 2015). Standard depth (near → 0, far → 1,
// LESS, cleared to 1) or a unorm format show what that buys: with near 1e-3
// and far 1e5, standard unorm24 steps by z²·2⁻²⁴/near (3 mm at 7 units),
// reversed float32 by about z·2⁻²⁴ (0.4 µm) (tests/comparison/coplanar_test.cpp).
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/camera.h"
#include "common/scene/mesh.h"
#include "common/util/setting_spec.h"
#include "common/util/settings.h"
#include "raster/depth_format.h"
#include "raster/gl/gl.h"

namespace duo::raster {

struct CameraDepth {
  // [raster.depth_format] float32 | unorm24 | unorm16.
  DepthFormat format = DepthFormat::Float32;
  // [raster.reversed_z] true | false.
  bool reversed_z = true;
  // [raster.near], [raster.far] the clip planes, world units along the view
  // axis; 0 (the default): fitted to the scene's bounds (the box's nearest
  // point, at least far · 1e-5; its farthest corner, with a 1 % margin).
  float near = 0.0f, far = 0.0f;

  static CameraDepth read(Settings& settings);  // InputError for a bad name or range
  static std::vector<SettingSpec> settings();   // the declarations read() checks values against
  std::string to_string() const;                // "float32 reversed, fitted", "unorm24, near 0.001 far 100000"

  // World → clip for `camera` with this depth's convention and planes.
  glm::mat4 view_projection(const Camera& camera, const Bounds3& bounds) const;
  GLenum internal_format(bool stencil = false) const { return depth_internal_format(format, stencil); }
  GLenum nearer() const { return reversed_z ? GL_GREATER : GL_LESS; }
  GLenum nearer_or_equal() const { return reversed_z ? GL_GEQUAL : GL_LEQUAL; }
  float far_value() const { return reversed_z ? 0.0f : 1.0f; }  // what the buffer is cleared to
  // +1 when nearer is larger: the sign of a polygon offset towards the camera.
  float towards_camera() const { return reversed_z ? 1.0f : -1.0f; }
};

}  // namespace duo::raster
