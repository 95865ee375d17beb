#pragma once
// The rasterizer's settings, for `duorender settings`: every one is read
// through its SettingSpec declaration, gathered here by technique.
#include <vector>

#include "common/util/setting_spec.h"

namespace duo::raster {

std::vector<SettingGroup> setting_groups();

}  // namespace duo::raster
