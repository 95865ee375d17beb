#include "raster/shadow/shadow_options.h"

#include <cmath>
#include <sstream>

namespace duo::raster {
namespace {

float finite_setting(Settings& settings, const char* key, float fallback) {
  const float value = settings.get<float>(key, fallback);
  if (!std::isfinite(value)) throw InputError(std::string("--set ") + key + ": must be a finite number");
  return value;
}

}  // namespace

ShadowOptions ShadowOptions::read(Settings& settings) {
  ShadowOptions options;  // its member initialisers are the defaults
  // Read as a number so 1000.5 is rejected rather than truncated.
  const double resolution = settings.get<double>("shadow.resolution", double(options.resolution));
  const bool power_of_two = resolution == std::floor(resolution) && resolution >= 1.0 &&
                            (static_cast<long long>(resolution) & (static_cast<long long>(resolution) - 1)) == 0;
  if (!(resolution >= 128.0 && resolution <= 8192.0) || !power_of_two) {
    std::ostringstream message;
    message << "--set shadow.resolution=" << resolution << ": must be a power of two from 128 to 8192 (texels)";
    throw InputError(message.str());
  }
  options.resolution = int(resolution);
  options.polygon_offset_factor =
      finite_setting(settings, "shadow.polygon_offset_factor", options.polygon_offset_factor);
  options.polygon_offset_units = finite_setting(settings, "shadow.polygon_offset_units", options.polygon_offset_units);
  return options;
}

std::string ShadowOptions::to_string() const {
  std::ostringstream s;
  s << "hard, resolution " << resolution << ", polygon offset factor " << polygon_offset_factor << " units "
    << polygon_offset_units;
  return s.str();
}

}  // namespace duo::raster
