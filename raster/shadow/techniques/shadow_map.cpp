// shadow.technique=shadow_map: one map per light (Williams 1978, "Casting
// curved shadows on curved surfaces"), a depth map or, with a moment filter,
// a moment map; the filter (raster/shadow/filters/) turns it into visibility.
#include "raster/frame_passes.h"
#include "raster/passes/pass_scope.h"
#include "raster/passes/shadow_pass.h"
#include "raster/shaders/raster_shared.h"
#include "raster/shadow/techniques/shadow_maps.h"
#include "raster/shadow/techniques/shadow_technique.h"

namespace duo::raster {

void render_depth_map(Frame& f, std::size_t light, int cascade) {
  if (f.shadows.views[light].kind == shared::DUO_SHADOW_NONE) return;  // no geometry: nothing would read the map
  const ShadowPass& pass = f.device.pass<ShadowPass>();
  std::string name = "shadow." + f.scene.lights[light].name;
  if (cascade >= 0) name += ".c" + std::to_string(cascade);
  run_pass(f.errors, f.timer, name, [&] { pass.execute(f.gpu_scene, f.shadow_options, f.shadows, light, cascade); });
}

// The views are standard depth (read_map_settings turns reversed_z off for
// moment filters), as moment_matrix expects.
void render_moment_maps(Frame& f) {
  const ShadowOptions& o = f.shadow_options;
  require_moment_views(f.scene.lights, f.shadows.views, *o.filter);
  int layers = 0;
  for (const LightView& view : f.shadows.views) layers += view.kind == shared::DUO_SHADOW_2D ? 1 : 0;
  f.moment_maps = allocate_moment_maps(o.vsm, o.resolution, layers);
  const MomentPass& moments = f.device.pass<MomentPass>();
  run_setup(f, "moments_setup", [&] { moments.prepare_blur(o.vsm); });  // the blur's program, not in a blur pass
  for (std::size_t i = 0; i < f.scene.lights.size(); ++i) {
    const LightView& view = f.shadows.views[i];
    f.extras.moment_matrices.push_back(moment_matrix(view));
    if (view.kind != shared::DUO_SHADOW_2D) continue;  // no geometry: nothing would read the map
    const std::string& name = f.scene.lights[i].name;
    run_pass(f.errors, f.timer, "moments." + name,
             [&] { moments.render(f.gpu_scene, view, o.vsm, f.moment_maps, f.shadows.layers[i]); });
    run_pass(f.errors, f.timer, "moments_blur." + name, [&] { moments.blur(o.vsm, f.moment_maps, f.shadows.layers[i]); });
  }
  if (f.moment_maps.levels > 1)
    run_pass(f.errors, f.timer, "moments_mipmaps", [&] { moments.build_mipmaps(f.moment_maps); });
  f.extras.moments = &f.moment_maps;
}

namespace {

void read(Settings& settings, const ShadowOptions& d, ShadowOptions& o) {
  read_map_settings(settings, d, o);
  // More than one cascade (given, or a preset's) is the cascades technique.
  o.cascades = CascadeOptions::read(settings, o.moments() ? CascadeOptions{} : d.cascades);
  if (o.cascades.count > 1) {
    refuse_cascaded_moments(o);
    o.technique = &shadow_technique("cascades");
  }
}

void render(Frame& f) {
  if (f.shadow_options.moments()) {
    render_moment_maps(f);
    return;
  }
  for (std::size_t i = 0; i < f.scene.lights.size(); ++i) render_depth_map(f, i);
}

}  // namespace

ShadowTechniqueType shadow_map_shadow_technique() {
  return {.name = "shadow_map",
          .summary = "one depth or moment map per light, read by the filter (Williams 1978)",
          .settings = map_settings,
          .read = read,
          .describe = describe_maps,
          .render = render};
}

}  // namespace duo::raster
