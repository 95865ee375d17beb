// Baked ambient occlusion: depth maps from many directions, per vertex or
// per lightmap texel (raster/ao/baked_ao.h).
#include "raster/ao/ao_options.h"
#include "raster/ao/ao_technique.h"
#include "raster/ao/baked_ao.h"
#include "raster/frame_passes.h"

namespace duo::raster {

AoTechniqueType baked_ao_technique() {
  return {.name = "baked",
          .summary = "ambient occlusion baked from depth maps over the sphere, per vertex or texel",
          .settings = BakedAoOptions::settings,
          .read = [](Settings& settings, AoOptions& o) { o.baked = BakedAoOptions::read(settings); },
          .describe = [](const AoOptions& o) { return o.baked.to_string(); },
          .add_passes = [](FrameGraph& graph, Frame& f) {
            graph.add({"ambient_occlusion", {"gbuffer"}, {"ambient_occlusion"}, [&f] {
                         // ao_bake_* (the bake) and ao_apply (the frame); the programs are built on
                         // first use, outside the timed passes.
                         f.errors.check();
                         f.errors.set_pass("ao_bake_setup");
                         const BakedAoPass& baked = f.device.pass<BakedAoPass>();
                         f.ambient_occlusion =
                             baked.render(f.errors, f.timer, f.scene, f.gbuffer, f.ao_options.baked, f.world_origin);
                       }});
          }};
}

}  // namespace duo::raster
