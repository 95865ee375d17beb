#include "raster/reflection/reflection_frame.h"

#include <algorithm>

#include "common/util/error.h"

namespace duo::raster {

Reflection render_reflections(const ReflectionPass& pass, gl::ErrorLog& errors, gl::PassTimer& timer,
                              const ReflectionOptions& options, const Scene& scene, const GpuScene& gpu,
                              const GBuffer& gbuffer, const std::vector<Mirror>& mirrors) {
  if (mirrors.empty()) return {};
  const bool any_planar = std::any_of(mirrors.begin(), mirrors.end(), [](const Mirror& m) { return m.planar; });
  if (options.technique->needs_planar_mirror && !any_planar)
    throw InputError("--set reflection.technique=" + options.technique->name + ": the scene has no planar mirror mesh");
  Reflection out;
  errors.set_pass("reflection setup");
  out = pass.begin(gbuffer);
  options.technique->render({pass, errors, timer, options, scene, gpu, gbuffer, mirrors}, out);
  return out;
}

}  // namespace duo::raster
