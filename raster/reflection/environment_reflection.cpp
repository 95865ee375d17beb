// Mirrors reflect the environment, evaluated analytically along the
// reflected ray: no geometry is reflected (the default).
#include "raster/passes/pass_scope.h"
#include "raster/reflection/reflection_technique.h"

namespace duo::raster {

ReflectionTechniqueType environment_reflection() {
  return {.name = "environment",
          .summary = "the environment along the reflected ray, evaluated analytically; no geometry",
          .render = [](const ReflectionFrame& f, Reflection& out) {
            run_pass(f.errors, f.timer, "reflection", [&] { f.pass.apply_environment(f.gbuffer, f.scene, out, 0); });
          }};
}

}  // namespace duo::raster
