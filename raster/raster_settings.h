#pragma once
// The rasterizer's registered settings, for `duorender settings`: those read
// through SettingSpec declarations (supersampling, the shadow filters and
// moment maps, the AO techniques). The others are documented where their
// options are read (raster/shadow/shadow_options.h,
// raster/reflection/reflection_options.h, raster/supersampling_options.h).
#include <vector>

#include "common/util/setting_spec.h"

namespace duo::raster {

std::vector<SettingGroup> setting_groups();

}  // namespace duo::raster
