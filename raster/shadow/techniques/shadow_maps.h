#pragma once
// What the shadow_map and cascades techniques share: the maps' settings
// (resolution, filter, depth format, biases, moment maps), how reports
// describe them, and the passes that render one light's map.
#include <cstddef>
#include <string>
#include <vector>

#include "common/util/setting_spec.h"
#include "common/util/settings.h"

namespace duo::raster {

struct Frame;
struct ShadowOptions;

// shadow.resolution, shadow.filter and the depth maps' settings.
std::vector<SettingSpec> map_settings();
// Reads them, the filter's own settings and the moment maps' into `o`,
// `d` (a preset's) where one is not given; throws InputError for a value out
// of range, a parameter of a bias method or filter not in use, or a depth-map
// setting with a moment filter.
void read_map_settings(Settings& settings, const ShadowOptions& d, ShadowOptions& o);
// Cascades of moment maps are not implemented: InputError with a moment filter.
void refuse_cascaded_moments(const ShadowOptions& o);
// "filter hard, bias slope (polygon offset factor 2 units 4), unorm24, standard z, cull none, resolution 2048".
std::string describe_maps(const ShadowOptions& o);

// Light `light`'s depth map (its cascade `cascade`, or its one map for −1), timed as shadow.<light>[.c<k>].
void render_depth_map(Frame& f, std::size_t light, int cascade = -1);
// Every 2D light's moment map, blurred, and their mipmaps when asked for.
void render_moment_maps(Frame& f);

}  // namespace duo::raster
