#pragma once
// G-buffer pass: rasterises the scene from the camera and keeps, per pixel,
// what the lighting pass and the image channels need about the visible
// surface (attachments DUO_GBUFFER_* in raster/shaders/raster_shared.glsl).
//
// Inputs: the scene's buffers, the camera, the scene bounds (for near/far),
// the supersampling options aa and msaa (raster/supersampling_options.h).
// Output: the G-buffer textures, (b·camera.width) × (b·camera.height), b =
// SupersamplingOptions::block(). With msaa = 4 the scene is rasterised into
// 4× multisampled targets at the camera's size and then unpacked
// (raster/shaders/gbuffer_unpack_fs.glsl): each pixel's 4 samples become a
// 2 × 2 block, each sample in the cell of the pixel quadrant its position
// lies in (GL_SAMPLE_POSITION, queried; a pattern with two samples in one
// quadrant is refused).
//
// The view is duo::view_matrix and duo::projection_matrix, so pixel centres
// see along primary_ray_direction (with aa > 1: the centres of the aa × aa
// strata of each image pixel, as the frame is aa times finer on both axes).
// Depth: raster/camera_depth.h (by default reversed-Z into float32).
#include <array>
#include <string>

#include "common/scene/camera.h"
#include "raster/camera_depth.h"
#include "raster/gl/program.h"
#include "raster/scene_gpu.h"
#include "raster/shaders/raster_shared.h"
#include "raster/supersampling_options.h"

namespace duo::raster {

struct GBuffer {
  int width = 0, height = 0;
  std::array<gl::Texture, shared::DUO_GBUFFER_COUNT> targets;  // indexed by DUO_GBUFFER_*
  gl::Texture depth;                                           // camera_depth's format and direction
  CameraDepth camera_depth;      // how it was drawn: passes that draw the camera's view again use the same
  glm::mat4 view_projection{1.0f};  // world (the frame's coordinates) → clip, as drawn
  gl::Framebuffer framebuffer;
  std::string sample_positions;  // msaa = 4: the driver's 4 positions in the pixel, "(x, y) …" from its bottom-left
};


// The attachments' internal formats, indexed by DUO_GBUFFER_* (the bench's
// fill floor draws into the same shapes).
const std::array<GLenum, shared::DUO_GBUFFER_COUNT>& gbuffer_formats();

class GBufferPass {
 public:
  GBufferPass();  // compiles the program; needs a current context
  GBuffer execute(const GpuScene& scene, const Camera& camera, const Bounds3& bounds,
                  const SupersamplingOptions& supersampling, const CameraDepth& depth) const;

 private:
  // msaa = 4: the multisampled targets, unpacked into `out` (2× the camera's size).
  void unpack(const GBuffer& multisampled, GBuffer& out) const;

  const gl::Program& mapped_program() const;  // built on first use

  gl::Program program_;                 // scenes without texture maps
  mutable gl::Program mapped_program_;  // with them
  gl::Program unpack_program_;
  gl::VertexArray no_vertices_;  // core profile draws need a vertex array, even an empty one
};

}  // namespace duo::raster
