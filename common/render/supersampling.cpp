#include "common/render/supersampling.h"



namespace duo {

SettingSpec supersampling_setting() {
  return {.key = "aa", .type = SettingSpec::Type::Integer, .fallback = 1, .lo = 1, .hi = 64,
          .unit = "strata per pixel side", .doc = "aa×aa strata per pixel at their centres, box-filtered; 1: the pixel centre"};
}

int read_supersampling(Settings& settings) { return read_setting(settings, supersampling_setting()).get<int>(); }

}  // namespace duo
