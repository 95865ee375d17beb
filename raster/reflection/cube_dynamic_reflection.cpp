// The scene rendered into a cube map from a probe (one for all mirrors, or
// one per mirror at its centre), optionally parallax-corrected against a
// proxy box (Lagarde & Zanuttini, SIGGRAPH 2012).
#include <optional>
#include <utility>

#include "raster/passes/pass_scope.h"
#include "raster/reflection/reflection_options.h"
#include "raster/reflection/reflection_technique.h"

namespace duo::raster {

ReflectionTechniqueType cube_dynamic_reflection() {
  return {.name = "cube_dynamic",
          .summary = "the scene captured into a cube map from a probe, optionally parallax-corrected",
          .settings = {"reflection.resolution", "reflection.probe", "reflection.parallax", "reflection.proxy_box"},
          .render = [](const ReflectionFrame& f, Reflection& out) {
            const ReflectionOptions& o = f.options;
            const std::optional<Bounds3> box =
                o.parallax ? std::optional<Bounds3>(o.proxy_box.value_or(f.scene.bounds())) : std::nullopt;
            std::vector<std::pair<glm::vec3, const Mirror*>> probes;
            if (o.probe)
              probes.emplace_back(*o.probe, nullptr);
            else
              for (const Mirror& m : f.mirrors) probes.emplace_back(m.centre, &m);
            for (const auto& [probe, mirror] : probes) {
              const std::string suffix = mirror ? "." + mirror->name : std::string();
              const int id = mirror ? mirror->object_id : 0;
              gl::Texture cube;
              run_pass(f.errors, f.timer, "reflection_capture" + suffix,
                       [&, &probe = probe] { cube = f.pass.capture_cube(f.gpu, f.scene, probe, o.resolution, id); });
              const CubeLookup lookup{cube.get(), probe, box};
              run_pass(f.errors, f.timer, "reflection" + suffix,
                       [&] { f.pass.apply_cube(f.gbuffer, f.scene, lookup, out, id); });
            }
          }};
}

}  // namespace duo::raster
