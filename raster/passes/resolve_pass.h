#pragma once
// Resolve pass (aa > 1 only, raster/supersampling_options.h): one full-screen
// triangle at the image's size box-filters each aa × aa block of the
// supersampled targets to one pixel (raster/shaders/resolve_fs.glsl), so only
// the image-size result is read back. Every channel is the block's mean; the
// object id is the one most of the block's samples see (ObjectIdVote), as the ray tracer's.
//
// Inputs: the G-buffer and lighting targets, (aa·width) × (aa·height).
// Output: the targets readback copies (attachments DUO_RESOLVED_* in
// raster/shaders/raster_shared.glsl), width × height.
#include <vector>

#include "raster/gl/program.h"
#include "raster/passes/gbuffer_pass.h"
#include "raster/passes/lighting_pass.h"
#include "raster/passes/readback.h"

namespace duo::raster {

struct Resolved {
  int width = 0, height = 0;
  int samples = 1;  // per pixel, aa²: the ids target's green counts the covered ones
  gl::Texture beauty, position, normal, albedo, object_id;
  std::vector<gl::Texture> visibility;  // as Lighting::visibility
  gl::Framebuffer framebuffer;
};

ImageTargets image_targets(const Resolved& resolved);

class ResolvePass {
 public:
  ResolvePass();  // compiles the program; needs a current context
  // `aa` divides the G-buffer's size exactly (it was rendered at aa × the image).
  Resolved execute(const GBuffer& gbuffer, const Lighting& lighting, int aa) const;

 private:
  gl::Program program_;
  gl::VertexArray no_vertices_;  // core profile draws need a vertex array, even an empty one
};

}  // namespace duo::raster
