#pragma once
// Screen-space AO passes (ao.technique=ssao | gtao; options in
// raster/ao/screen_space_ao.h): `ssao` (raster/shaders/ssao_fs.glsl) or
// `gtao` (gtao_fs.glsl) estimates each pixel's occlusion from the G-buffer's
// world positions and normals, then `ao_blur` (ao_blur_fs.glsl, two
// full-screen draws, one per axis) filters it unless ao.blur_radius = 0.
//
// Inputs: the G-buffer (position + camera distance, normal, albedo), the
// camera. Output: R32F at the G-buffer's size, in [0, 1], 1 = unoccluded
// (background 1), as LightingExtras::ambient_occlusion expects.
#include <string>

#include "common/scene/camera.h"
#include "raster/ao/screen_space_ao.h"
#include "raster/gl/debug.h"
#include "raster/gl/program.h"
#include "raster/gl/timer.h"
#include "raster/passes/gbuffer_pass.h"

namespace duo::raster {

class ScreenSpaceAoPass {
 public:
  ScreenSpaceAoPass();  // compiles the three programs; needs a current context

  // The raw estimate (`ssao` or `gtao`, by options.gtao). `size` > 0 draws
  // only the bottom-left size × size pixels into a target of that size.
  gl::Texture estimate(const GBuffer& gbuffer, const Camera& camera,
                       const ScreenSpaceAoOptions& options, int size = 0) const;
  // The bilateral blur of `raw`, a new texture (not called at blur_radius 0: see render()).
  gl::Texture blur(const GBuffer& gbuffer, const Camera& camera, const ScreenSpaceAoOptions& options,
                   const gl::Texture& raw, int size = 0) const;
  // Draws both programs once into 1 × 1 targets: llvmpipe generates a
  // program's code at its first draw (tens of ms), which the timed passes
  // should not count, as the lighting pass's lighting_setup does.
  void warm_up(const GBuffer& gbuffer, const Camera& camera,
               const ScreenSpaceAoOptions& options) const;

  // estimate then blur, each in its own timed pass named as above.
  gl::Texture render(gl::ErrorLog& errors, gl::PassTimer& timer, const GBuffer& gbuffer, const Camera& camera,
                     const ScreenSpaceAoOptions& options) const;

 private:
  gl::Program ssao_, gtao_, blur_;
  gl::VertexArray no_vertices_;  // full-screen triangles need a vertex array, even an empty one
};

}  // namespace duo::raster
