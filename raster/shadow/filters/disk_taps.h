#pragma once
// The disk taps' setting, read by the filters built on shadow_disk.glsl
// (poisson, pcss).
#include "raster/shaders/shadow_shared.h"
#include "raster/shadow/filters/shadow_filter.h"

namespace duo::raster {

inline FilterSetting poisson_samples_setting() {
  return {{.key = "shadow.poisson_samples", .type = SettingSpec::Type::Integer, .fallback = 16, .lo = 1,
           .hi = shadow_shared::DUO_POISSON_MAX_SAMPLES, .unit = "taps",
           .doc = "the first n points of a best-candidate Poisson-disk sequence, rotated per pixel"},
          "u_shadow_poisson_samples"};
}

}  // namespace duo::raster
