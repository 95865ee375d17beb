// Screen-space ambient occlusion, SSAO and GTAO (raster/ao/screen_space_ao.h):
// one pass, two techniques.
#include "raster/ao/ao_options.h"
#include "raster/ao/ao_technique.h"
#include "raster/ao/screen_space_ao_pass.h"
#include "raster/frame_passes.h"

namespace duo::raster {
namespace {

void add_screen_space_passes(FrameGraph& graph, Frame& f) {
  graph.add({"ambient_occlusion", {"gbuffer"}, {"ambient_occlusion"}, [&f] {
               const ScreenSpaceAoPass* pass = nullptr;
               run_setup(f, "ao_setup", [&] {  // programs built (first use) and warmed up outside the timed passes
                 pass = &f.device.pass<ScreenSpaceAoPass>();
                 pass->warm_up(f.gbuffer, f.scene.camera, f.ao_options.screen_space);
               });
               f.ambient_occlusion = pass->render(f.errors, f.timer, f.gbuffer, f.scene.camera, f.ao_options.screen_space);
             }});
}

std::string describe(const AoOptions& o) { return o.screen_space.to_string(); }

}  // namespace

AoTechniqueType ssao_ao_technique() {
  return {.name = "ssao",
          .summary = "screen-space AO: hemisphere taps against the G-buffer's depth",
          .settings = [] { return ScreenSpaceAoOptions::settings(false); },
          .read = [](Settings& s, AoOptions& o) { o.screen_space = ScreenSpaceAoOptions::read(s, false); },
          .describe = describe,
          .add_passes = add_screen_space_passes};
}

AoTechniqueType gtao_ao_technique() {
  return {.name = "gtao",
          .summary = "ground-truth AO: horizon search along slices (Jimenez et al. 2016)",
          .settings = [] { return ScreenSpaceAoOptions::settings(true); },
          .read = [](Settings& s, AoOptions& o) { o.screen_space = ScreenSpaceAoOptions::read(s, true); },
          .describe = describe,
          .add_passes = add_screen_space_passes};
}

}  // namespace duo::raster
