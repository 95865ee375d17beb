#include "raster/supersampling_options.h"

#include "common/render/supersampling.h"

namespace duo::raster {

SupersamplingOptions SupersamplingOptions::read(Settings& settings) {
  return {read_supersampling(settings)};
}

std::string SupersamplingOptions::to_string() const {
  const std::string grid = std::to_string(aa) + "x" + std::to_string(aa);
  return aa == 1 ? grid + ": pixel centre" : grid + " stratum centres, box filter";
}

}  // namespace duo::raster
