#pragma once
// The reflection passes of one frame, in the order the technique needs them
// (raster/reflection/reflection_options.h), each timed:
//   environment:  reflection                       (apply, every mirror)
//   cube_static:  reflection_env_cube (CPU: equirect/sky → cube, upload) → reflection
//   cube_dynamic: per probe, reflection_capture.<mirror> → reflection.<mirror>
//                 (one probe with reflection.probe: reflection_capture → reflection)
//   planar:       reflection (environment, for mirrors that are not planar)
//                 → reflection_planar.<mirror> per planar mirror
// No pass runs when the scene has no mirror mesh (nothing would read it).
#include "common/scene/scene.h"
#include "raster/gl/debug.h"
#include "raster/gl/timer.h"
#include "raster/passes/gbuffer_pass.h"
#include "raster/reflection/reflection_options.h"
#include "raster/reflection/reflection_pass.h"
#include "raster/scene_gpu.h"

namespace duo::raster {

// `mirrors`: scene_mirrors(scene). Throws InputError for planar without a
// planar mirror mesh. The result's radiance is empty when there is no mirror.
Reflection render_reflections(const ReflectionPass& pass, gl::ErrorLog& errors, gl::PassTimer& timer,
                              const ReflectionOptions& options, const Scene& scene, const GpuScene& gpu,
                              const GBuffer& gbuffer, const std::vector<Mirror>& mirrors);

}  // namespace duo::raster
