#include "raster/supersampling_options.h"

#include "common/render/supersampling.h"
#include "common/util/error.h"

namespace duo::raster {

namespace {

const SettingSpec kMsaa{.key = "msaa", .type = SettingSpec::Type::Integer, .fallback = 1, .lo = 1, .hi = 4,
                        .unit = "samples per pixel", .doc = "1, or 4: the G-buffer multisampled instead of supersampled"};

}  // namespace

std::vector<SettingSpec> SupersamplingOptions::settings() { return {supersampling_setting(), kMsaa}; }

SupersamplingOptions SupersamplingOptions::read(Settings& settings) {
  SupersamplingOptions o;
  o.aa = read_supersampling(settings);
  o.msaa = read_setting(settings, kMsaa).get<int>();
  if (o.msaa != 1 && o.msaa != 4) throw InputError("--set msaa=" + std::to_string(o.msaa) + ": must be 1 or 4 (samples per pixel)");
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
