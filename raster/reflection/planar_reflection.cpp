// Planar reflections: the scene mirrored about each planar mirror, drawn
// where the stencil marks it; other mirrors reflect the environment.
#include "raster/passes/pass_scope.h"
#include "raster/reflection/reflection_technique.h"

namespace duo::raster {

ReflectionTechniqueType planar_reflection() {
  return {.name = "planar",
          .summary = "the scene mirrored about each planar mirror, drawn where its stencil marks it",
          .needs_planar_mirror = true,
          .render = [](const ReflectionFrame& f, Reflection& out) {
            run_pass(f.errors, f.timer, "reflection", [&] { f.pass.apply_environment(f.gbuffer, f.scene, out, 0); });
            for (const Mirror& m : f.mirrors)
              if (m.planar)
                run_pass(f.errors, f.timer, "reflection_planar." + m.name,
                         [&] { f.pass.planar(f.gpu, f.gbuffer, f.scene, m, out); });
          }};
}

}  // namespace duo::raster
