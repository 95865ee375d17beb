// shadow.technique=cascades: shadow maps, with each directional light's split
// into cascades over slices of the camera's depth range (Zhang et al. 2006,
// "Parallel-split shadow maps"; fitting and snapping in raster/shadow/cascades.h).
// Spot, point and area lights keep their one map. Also chosen by
// shadow.cascades > 1 with shadow_map, given or from a preset.
#include "raster/frame_passes.h"
#include "raster/shadow/cascades.h"
#include "raster/shadow/techniques/shadow_maps.h"
#include "raster/shadow/techniques/shadow_technique.h"

namespace duo::raster {
namespace {

void read(Settings& settings, const ShadowOptions& d, ShadowOptions& o) {
  read_map_settings(settings, d, o);
  CascadeOptions fallback = d.cascades;
  if (fallback.count < 2) fallback.count = cascade_glsl::DUO_MAX_CASCADES;
  o.cascades = CascadeOptions::read(settings, fallback);
  if (o.cascades.count < 2)
    throw InputError("--set shadow.cascades=" + std::to_string(o.cascades.count) +
                     " contradicts --set shadow.technique=cascades: it needs 2 to " +
                     std::to_string(cascade_glsl::DUO_MAX_CASCADES) + " cascades");
  refuse_cascaded_moments(o);
}

std::string describe(const ShadowOptions& o) { return describe_maps(o) + ", " + o.cascades.to_string(); }

void render(Frame& f) {
  for (std::size_t i = 0; i < f.scene.lights.size(); ++i) {
    if (f.shadows.cascade_count(i) < 2) {
      render_depth_map(f, i);
      continue;
    }
    for (int c = 0; c < f.shadows.cascade_count(i); ++c) render_depth_map(f, i, c);
  }
}

}  // namespace

ShadowTechniqueType cascades_shadow_technique() {
  return {.name = "cascades",
          .summary = "shadow_map's settings, and a directional light's map split into cascades over the view's depth "
                     "(Zhang et al. 2006)",
          .settings = CascadeOptions::settings,
          .read = read,
          .describe = describe,
          .render = render};
}

}  // namespace duo::raster
