// The environment converted to a cube map, solid-angle filtered
// (raster/reflection/env_cube.h), looked up along the reflected ray.
#include <chrono>

#include "raster/passes/pass_scope.h"
#include "raster/reflection/env_cube.h"
#include "raster/reflection/reflection_options.h"
#include "raster/reflection/reflection_technique.h"

namespace duo::raster {

ReflectionTechniqueType cube_static_reflection() {
  return {.name = "cube_static",
          .summary = "the environment as a solid-angle-filtered cube map",
          .settings = {"reflection.resolution", "reflection.cube_samples"},
          .render = [](const ReflectionFrame& f, Reflection& out) {
            // Built on the CPU each frame (the environment may change between frames), timed by the wall clock.
            f.errors.check();
            f.errors.set_pass("reflection_env_cube");
            const auto start = std::chrono::steady_clock::now();
            const gl::Texture cube =
                upload_cube(environment_to_cube(f.scene.environment, f.options.resolution, f.options.cube_samples));
            glFinish();
            f.errors.check();
            f.timer.add("reflection_env_cube",
                        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
            const CubeLookup lookup{cube.get(), glm::vec3(0.0f), std::nullopt};
            run_pass(f.errors, f.timer, "reflection", [&] { f.pass.apply_cube(f.gbuffer, f.scene, lookup, out, 0); });
          }};
}

}  // namespace duo::raster
