#pragma once
// G-buffer pass: rasterises the scene from the camera and keeps, per pixel,
// what the lighting pass and the image channels need about the visible
// surface (attachments DUO_GBUFFER_* in raster/shaders/raster_shared.glsl).
//
// Inputs: the scene's buffers, the camera, the scene bounds (for near/far),
// the supersampling factor aa (raster/supersampling_options.h).
// Output: the G-buffer textures, (aa·camera.width) × (aa·camera.height).
//
// The view is duo::view_matrix and duo::projection_matrix, so pixel centres
// see along primary_ray_direction (with aa > 1: the centres of the aa × aa
// strata of each image pixel, as the frame is aa times finer on both axes).
// Depth is reversed-Z: the projection is remapped to clip z from w (near) to
// 0 (far), glClipControl(ZERO_TO_ONE), into a 32-bit float depth buffer,
// whose precision is then close to uniform in relative distance (Reed,
// "Depth Precision Visualized", 2015).
#include <array>

#include "common/scene/camera.h"
#include "raster/gl/program.h"
#include "raster/scene_gpu.h"
#include "raster/shaders/raster_shared.h"

namespace duo::raster {

struct GBuffer {
  int width = 0, height = 0;
  std::array<gl::Texture, shared::DUO_GBUFFER_COUNT> targets;  // indexed by DUO_GBUFFER_*
  gl::Texture depth;                                           // DEPTH_COMPONENT32F, reversed
  gl::Framebuffer framebuffer;
};

// The camera's view-projection with reversed depth, near/far fitted to `bounds`.
glm::mat4 camera_view_projection(const Camera& camera, const Bounds3& bounds);

class GBufferPass {
 public:
  GBufferPass();  // compiles the program; needs a current context
  GBuffer execute(const GpuScene& scene, const Camera& camera, const Bounds3& bounds, int aa) const;

 private:
  gl::Program program_;
};

}  // namespace duo::raster
