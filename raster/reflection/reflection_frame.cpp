#include "raster/reflection/reflection_frame.h"

#include <algorithm>
#include <chrono>

#include "common/util/error.h"
#include "raster/passes/pass_scope.h"

namespace duo::raster {

Reflection render_reflections(const ReflectionPass& pass, gl::ErrorLog& errors, gl::PassTimer& timer,
                              const ReflectionOptions& options, const Scene& scene, const GpuScene& gpu,
                              const GBuffer& gbuffer) {
  const std::vector<Mirror> mirrors = scene_mirrors(scene);
  if (mirrors.empty()) return {};
  const bool any_planar = std::any_of(mirrors.begin(), mirrors.end(), [](const Mirror& m) { return m.planar; });
  if (options.technique == ReflectionTechnique::Planar && !any_planar)
    throw InputError("--set reflection.technique=planar: the scene has no planar mirror mesh");
  Reflection out;
  errors.set_pass("reflection setup");
  out = pass.begin(gbuffer);

  switch (options.technique) {
    case ReflectionTechnique::Environment:
      run_pass(errors, timer, "reflection", [&] { pass.apply_environment(gbuffer, scene, out, 0); });
      break;
    case ReflectionTechnique::CubeStatic: {
      // Built on the CPU each frame (the environment may change between frames), timed by the wall clock.
      errors.check();
      errors.set_pass("reflection_env_cube");
      const auto start = std::chrono::steady_clock::now();
      const gl::Texture cube =
          upload_cube(environment_to_cube(scene.environment, options.resolution, options.cube_samples));
      glFinish();
      errors.check();
      timer.add("reflection_env_cube",
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      const CubeLookup lookup{cube.get(), glm::vec3(0.0f), std::nullopt};
      run_pass(errors, timer, "reflection", [&] { pass.apply_cube(gbuffer, scene, lookup, out, 0); });
      break;
    }
    case ReflectionTechnique::CubeDynamic: {
      const std::optional<Bounds3> box =
          options.parallax ? std::optional<Bounds3>(options.proxy_box.value_or(scene.bounds())) : std::nullopt;
      // One probe for all (reflection.probe) or one per mirror at its centre.
      std::vector<std::pair<glm::vec3, const Mirror*>> probes;
      if (options.probe) probes.emplace_back(*options.probe, nullptr);
      else
        for (const Mirror& m : mirrors) probes.emplace_back(m.centre, &m);
      for (const auto& [probe, mirror] : probes) {
        const std::string suffix = mirror ? "." + mirror->name : std::string();
        gl::Texture cube;
        run_pass(errors, timer, "reflection_capture" + suffix,
                 [&, &probe = probe, mirror = mirror] {
                   cube = pass.capture_cube(gpu, scene, probe, options.resolution, mirror ? mirror->object_id : 0);
                 });
        const CubeLookup lookup{cube.get(), probe, box};
        run_pass(errors, timer, "reflection" + suffix,
                 [&, mirror = mirror] { pass.apply_cube(gbuffer, scene, lookup, out, mirror ? mirror->object_id : 0); });
      }
      break;
    }
    case ReflectionTechnique::Planar:
      run_pass(errors, timer, "reflection", [&] { pass.apply_environment(gbuffer, scene, out, 0); });
      for (const Mirror& m : mirrors)
        if (m.planar)
          run_pass(errors, timer, "reflection_planar." + m.name, [&] { pass.planar(gpu, gbuffer, scene, m, out); });
      break;
  }
  return out;
}

}  // namespace duo::raster
