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

// One pass, two techniques: GTAO's settings are SSAO's and its own.
template <bool Gtao>
AoTechniqueType screen_space(const char* name, const char* summary) {
  return {.name = name,
          .summary = summary,
          .settings = [] { return ScreenSpaceAoOptions::settings(Gtao); },
          .read = [](Settings& s, AoOptions& o) { o.screen_space = ScreenSpaceAoOptions::read(s, Gtao); },
          .describe = [](const AoOptions& o) { return o.screen_space.to_string(); },
          .add_passes = add_screen_space_passes};
}

}  // namespace

AoTechniqueType ssao_ao_technique() {
  return screen_space<false>("ssao", "screen-space AO: hemisphere taps against the G-buffer's depth");
}

AoTechniqueType gtao_ao_technique() {
  return screen_space<true>("gtao", "ground-truth AO: horizon search along slices (Jimenez et al. 2016)");
}

}  // namespace duo::raster
