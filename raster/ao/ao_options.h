#pragma once
// Which ambient-occlusion technique the rasterizer runs, read from
// duo::Settings under its key (in brackets); the default is the setting's.
//
// Every technique produces one R32F texture at the G-buffer's size, the
// occlusion A in [0, 1] of each pixel's surface (1 = unoccluded, as the ray
// tracer's `ao` channel), which the lighting pass multiplies into the ambient
// term of diffuse and phong surfaces (mirrors reflect the environment,
// unscaled) and writes as the `ao` channel. Without a technique no AO pass
// runs, the image has no `ao` channel and the ambient is unoccluded.
#include <string>

#include "common/util/setting_spec.h"
#include "common/util/settings.h"
#include "raster/ao/ao_technique.h"
#include "raster/ao/baked_ao_options.h"
#include "raster/ao/screen_space_ao.h"

namespace duo::raster {

struct AoOptions {
  // [ao.technique] none, or a registered technique (raster/ao/ao_technique.h):
  // baked, ssao, gtao. nullptr: none, no occlusion (ambient × 1, no pass, no channel).
  const AoTechniqueType* technique = nullptr;
  // ao.technique=baked only: the baker's settings (raster/ao/baked_ao_options.h).
  BakedAoOptions baked;
  // ao.technique=ssao | gtao only: their settings (raster/ao/screen_space_ao.h).
  ScreenSpaceAoOptions screen_space;

  bool enabled() const { return technique != nullptr; }

  // Reads the settings above; throws InputError naming the key for a bad value.
  static AoOptions read(Settings& settings);
  static SettingSpec technique_setting();  // [ao.technique]
  std::string to_string() const;  // for the image's raster.ao metadata
};

}  // namespace duo::raster
