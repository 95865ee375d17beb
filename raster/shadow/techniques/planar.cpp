// shadow.technique=planar: planar projected shadows (Blinn 1988, "Me and my
// (fake) shadow"). Every caster is drawn flattened onto one receiving plane,
// from each light, into a visibility mask per light at the G-buffer's size
// (raster/passes/planar_pass.h); only the receiver can be shadowed. No map is
// rendered, so every other technique's, filter's and moment map's setting
// contradicts it given explicitly; a preset's are ignored.
#include "raster/frame_passes.h"
#include "raster/passes/pass_scope.h"
#include "raster/shadow/techniques/shadow_technique.h"

namespace duo::raster {
namespace {

const SettingSpec kReceiver{.key = "shadow.planar_receiver", .type = SettingSpec::Type::Text, .fallback = "",
                            .accepts = "a shape or mesh name",
                            .doc = "the receiving plane; \"\": the scene's largest planar mesh"};

std::vector<SettingSpec> settings() { return {kReceiver}; }

void read(Settings& settings, const ShadowOptions& d, ShadowOptions& o) {
  refuse_map_settings(settings, "planar", "planar projected shadows render no shadow map");
  o = ShadowOptions{};  // the plain defaults, so reports and program variants show no map settings
  o.preset = d.preset;
  o.technique = &shadow_technique("planar");
  o.planar_receiver = read_setting(settings, kReceiver).get<std::string>();
  o.bias = BiasMethods{};
}

std::string describe(const ShadowOptions& o) {
  return "technique planar, receiver " + (o.planar_receiver.empty() ? "the largest planar mesh" : o.planar_receiver);
}

void render(Frame& f) {
  const PlanarReceiver receiver = find_planar_receiver(f.scene, f.shadow_options.planar_receiver);
  const PlanarPass& planar = f.device.pass<PlanarPass>();
  run_pass(f.errors, f.timer, "planar_stencil",
           [&] { f.planar_masks = planar.prepare(f.gpu_scene, f.gbuffer, receiver, int(f.scene.lights.size())); });
  for (std::size_t i = 0; i < f.scene.lights.size(); ++i)
    run_pass(f.errors, f.timer, "planar." + f.scene.lights[i].name,
             [&] { planar.execute(f.gpu_scene, receiver, f.scene.lights[i], int(i), f.planar_masks); });
  f.extras.visibility_masks = f.planar_masks.masks.get();
}

}  // namespace

ShadowTechniqueType planar_shadow_technique() {
  return {.name = "planar",
          .summary = "casters flattened onto one receiving plane, a mask per light (Blinn 1988)",
          .renders_maps = false,
          .settings = settings,
          .read = read,
          .describe = describe,
          .render = render};
}

}  // namespace duo::raster
