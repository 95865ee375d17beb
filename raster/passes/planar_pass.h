#pragma once
// Planar projected shadows (shadow.technique=planar): the course method of
// "drawing the object flattened onto the plane in black" (Blinn, "Me and my
// (fake) shadow", IEEE CG&A 1988). For a receiver plane P = (n, d),
// n·x + d = 0, and a light L in homogeneous form (a point light (l, 1), a
// directional light (−direction, 0), towards the light), the matrix
//   M = (P·L) I − L Pᵀ
// maps every point x to where the ray from the light through x meets the
// plane (P·(Mx) = 0). Each light's casters (every mesh but the receiver) are
// drawn through M and the camera, into a per-light visibility mask at the
// G-buffer's size: 1 everywhere, 0 where a projected caster covers a pixel
// whose visible surface is the receiver. The lighting pass reads the mask as
// the light's visibility (raster/shaders/lighting_fs.glsl), so only the
// receiver is ever shadowed: the casters' faces that the ray tracer shadows
// stay lit, which the comparison measures as leak.
//
// Steps (raster/shaders/planar_vs.glsl, planar_fs.glsl):
//   1. stencil pre-pass at the G-buffer's size, same camera and reversed depth
//      as the G-buffer pass: the receiver is drawn with stencil 0xFF, then
//      every other mesh with stencil 0 (depth-tested, so the stencil ends
//      0xFF exactly where the receiver is the visible surface);
//   2. per light i: the mask layer cleared to 1, the projected casters drawn
//      with depth test GEQUAL against step 1's depth (depth writes off),
//      glPolygonOffset(1, 4) towards the camera (the flattened caster is
//      coplanar with the receiver), stencil test "bit i set" and stencil op
//      "clear bit i" on pass, so each pixel is written once per light and
//      overlapping casters cannot double-blend (the mask is written, not
//      blended, but the stencil is the method's point); output 0.
// Casters on the far side of the plane (P·x < 0 with n towards the light)
// and, for point-like lights, beyond the light (w of Mx ≤ 0) are clipped with
// gl_ClipDistance. Spot, point and area lights project from their position
// (an area light from its quad's centre), as their shadow maps do; the spot
// cone is not applied (the lighting's cone term already darkens outside it).
//
// Inputs: the scene and its buffers, the G-buffer's size, the camera.
// Output: PlanarMasks (R8, one layer per light).
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "common/scene/scene.h"
#include "raster/camera_depth.h"
#include "raster/gl/program.h"
#include "raster/passes/gbuffer_pass.h"
#include "raster/scene_gpu.h"

namespace duo::raster {

struct PlanarReceiver {
  std::uint32_t object_id = 0;  // TriangleMesh::object_id of the receiver
  std::string name;
  glm::vec4 plane{0.0f};        // (n, d): n·x + d = 0, n unit
};

// The receiver named `name` ("" = the scene's planar mesh of largest area).
// Throws InputError naming shadow.planar_receiver for an unknown or
// non-planar mesh, or when no mesh is planar. A mesh is planar when every
// vertex lies within 1e-4 of the scene's bounding-box diagonal of the plane
// through its centroid with its area-weighted normal.
PlanarReceiver find_planar_receiver(const Scene& scene, const std::string& name);

// Blinn's planar projection for `light` onto `plane` (n oriented towards
// the light, so P·L > 0); false when the light lies in the plane.
bool planar_projection(const Light& light, glm::vec4 plane, glm::mat4& projection, glm::vec4& oriented_plane);

struct PlanarMasks {
  int width = 0, height = 0, layers = 0;
  gl::Texture masks;          // GL_TEXTURE_2D_ARRAY, R8: layer i = light i's visibility (0 or 1)
  gl::Texture depth_stencil;  // the camera depth's format with stencil: the pre-pass's depth and receiver marks
  CameraDepth camera_depth;   // the G-buffer's (raster/camera_depth.h)
  glm::mat4 view_projection{1.0f};  // the G-buffer's
};

class PlanarPass {
 public:
  PlanarPass();  // compiles the program; needs a current context
  // Allocates the masks at the G-buffer's size and runs step 1 (the stencil
  // pre-pass) with its camera transform and depth.
  PlanarMasks prepare(const GpuScene& gpu, const GBuffer& gbuffer, const PlanarReceiver& receiver, int lights) const;
  // Step 2 for light `i`.
  void execute(const GpuScene& gpu, const PlanarReceiver& receiver, const Light& light, int i,
               PlanarMasks& masks) const;

 private:
  gl::Program program_;
};

}  // namespace duo::raster
