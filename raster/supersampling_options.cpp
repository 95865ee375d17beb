#include "raster/supersampling_options.h"

#include "common/render/supersampling.h"
#include "common/util/error.h"

namespace duo::raster {

SupersamplingOptions SupersamplingOptions::read(Settings& settings) {
  SupersamplingOptions o;
  o.aa = read_supersampling(settings);
  const double msaa = settings.get<double>("msaa", 1.0);
  if (msaa != 1.0 && msaa != 4.0)
    throw InputError("--set msaa=" + std::to_string(msaa) + ": must be 1 or 4 (samples per pixel)");
  o.msaa = int(msaa);
  if (o.msaa > 1 && o.aa > 1)
    throw InputError("--set msaa=4 contradicts --set aa=" + std::to_string(o.aa) +
                     ": multisampling and supersampling are alternatives");
  return o;
}

std::string SupersamplingOptions::to_string() const {
  if (msaa == 4) return "MSAA 4x at the driver's sample positions, box filter";
  const std::string grid = std::to_string(aa) + "x" + std::to_string(aa);
  return aa == 1 ? grid + ": pixel centre" : grid + " stratum centres, box filter";
}

}  // namespace duo::raster
