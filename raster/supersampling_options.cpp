#include "raster/supersampling_options.h"

#include <cmath>
#include <sstream>

namespace duo::raster {

SupersamplingOptions SupersamplingOptions::read(Settings& settings) {
  SupersamplingOptions options;  // its member initialiser is the default
  // Read as a number so 2.5 is rejected rather than truncated.
  const double aa = settings.get<double>("aa", double(options.aa));
  if (!(aa >= 1.0 && aa <= 64.0) || aa != std::floor(aa)) {
    std::ostringstream message;
    message << "--set aa=" << aa << ": must be an integer from 1 to 64 (strata per pixel side)";
    throw InputError(message.str());
  }
  options.aa = int(aa);
  return options;
}

std::string SupersamplingOptions::to_string() const {
  const std::string grid = std::to_string(aa) + "x" + std::to_string(aa);
  return aa == 1 ? grid + ": pixel centre" : grid + " stratum centres, box filter";
}

}  // namespace duo::raster
