#pragma once
// Baked ambient occlusion (ao.technique=baked; the method, its settings and
// limits in raster/ao/baked_ao_options.h). GPU only, no ray tracing:
//
//   ao_bake_setup  (CPU) directions, lightmap charts (raster/ao/lightmap_atlas.h),
//                  the bake mesh uploaded, its programs' first draw
//   ao_bake        per batch of DUO_AO_BAKE_BATCH directions: one orthographic
//                  depth map each, then one accumulation draw over the bake
//                  points (vertex storage: a point per vertex on its texel of
//                  the sums target; lightmap storage: the triangles in atlas
//                  space), adding (Σ V·cos, Σ cos) by blending
//   ao_bake_dilate (lightmap) AO = Σ V·cos / Σ cos per texel, gutters filled
//   ao_bake_export (ao.export only, CPU) the results read back and written
//   ao_apply       the frame's AO: the scene drawn from the camera with the
//                  G-buffer's view-projection at its size, with its own depth
//                  test (the same triangles, matrix and depth function as the
//                  G-buffer pass, so the same surface wins each pixel), the
//                  per-vertex AO interpolated or the lightmap read bilinearly
//
// The bake's entries are separate from the frame's ao_apply, so its cost is
// reported apart (a real engine bakes once, offline).
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/scene.h"
#include "raster/ao/baked_ao_options.h"
#include "raster/gl/debug.h"
#include "raster/gl/program.h"
#include "raster/gl/timer.h"
#include "raster/passes/gbuffer_pass.h"

namespace duo::raster {

// One bake point's result: a vertex (vertex storage) or a covered texel
// centre (lightmap storage), before any interpolation or dilation.
struct BakedAoPoint {
  glm::vec3 position;  // world units: the point tested (before the ao.bias offset)
  glm::vec3 normal;    // unit
  float ao;            // [0, 1], 1 = unoccluded
};

// One bake of visibility along `directions` (unit, from the surface
// towards the sky or a light): (Σ V·cos θ) / (Σ cos θ) over those above a
// point's horizon, infinite radius. Its passes' names, and the settings named
// in its errors: the technique, and the key of the maps' resolution.
struct VisibilityBake {
  std::vector<glm::vec3> directions;
  std::string setup, bake, dilate, apply;
  std::string what, map_resolution_key;
};

class BakedAoPass {
 public:
  BakedAoPass();  // compiles the programs; needs a current context; checks the GL limits they rely on

  // Bakes, optionally exports, and returns the frame's R32F AO texture at the
  // G-buffer's size (1 on the background). Adds the passes above to `timer`.
  // `world_origin`: where the frame's origin is in world coordinates (the
  // camera-relative frame's), added back to exported points.
  gl::Texture render(gl::ErrorLog& errors, gl::PassTimer& timer, const Scene& scene, const GBuffer& gbuffer,
                     const BakedAoOptions& options, glm::dvec3 world_origin) const;

  // The same for any bake: the bake is of scene.bake_pose where it has one
  // (frame 0 of an animation: the bake is made once, for the scene at rest)
  // and is applied to `scene`'s surfaces as they are posed now, each vertex
  // or lightmap texel carrying its baked value with it. InputError when the
  // pose's meshes are not the frame's moved.
  gl::Texture bake_and_apply(gl::ErrorLog& errors, gl::PassTimer& timer, const Scene& scene, const GBuffer& gbuffer,
                             const VisibilityBake& bake, const BakedAoOptions& options, glm::dvec3 world_origin) const;

 private:
  gl::Program depth_, vertex_, lightmap_, dilate_, apply_;
  gl::VertexArray no_vertices_;  // the dilation's full-screen triangle
};

}  // namespace duo::raster
