#pragma once
// The setting both backends read for supersampling: [aa], strata per pixel
// side. Pixel (x, y) is sampled at the centres of a k × k ordered grid,
// film position (x + (sx + ½)/k, y + (sy + ½)/k), and box-filtered; each
// backend's file says how it renders that grid.
#include "common/util/settings.h"

namespace duo {

// Reads [aa] (default 1). Read as a number so 2.5 is rejected rather than
// truncated; throws InputError unless it is an integer from 1 to 64.
int read_supersampling(Settings& settings);

}  // namespace duo
