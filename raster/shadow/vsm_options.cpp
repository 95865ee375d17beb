#include "raster/shadow/vsm_options.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace duo::raster {
namespace {

float ranged_setting(Settings& settings, const char* key, float fallback, float lo, float hi, bool hi_open,
                     const char* unit) {
  const float value = settings.get<float>(key, fallback);
  if (!(std::isfinite(value) && value >= lo && (hi_open ? value < hi : value <= hi))) {
    std::ostringstream message;
    message << "--set " << key << "=" << value << ": must be in [" << lo << ", " << hi << (hi_open ? ")" : "]") << " ("
            << unit << ")";
    throw InputError(message.str());
  }
  return value;
}

const char* format_name(MomentFormat format) {
  switch (format) {
    case MomentFormat::Rg32f: return "rg32f";
    case MomentFormat::Rgba32f: return "rgba32f";
    case MomentFormat::Rgba16f: return "rgba16f";
  }
  return "?";
}

MomentFormat read_format(Settings& settings, MomentKind kind) {
  const std::string fallback = kind == MomentKind::Vsm ? "rg32f" : "rgba32f";
  const std::string name = settings.get<std::string>("shadow.moments_format", fallback);
  if (kind == MomentKind::Vsm) {
    if (name == "rg32f") return MomentFormat::Rg32f;
    throw InputError("--set shadow.moments_format=" + name +
                     ": shadow.filter=vsm stores (d, d²) in rg32f only (half floats lose d² to rounding)");
  }
  if (name == "rgba32f") return MomentFormat::Rgba32f;
  if (name == "rgba16f") return MomentFormat::Rgba16f;
  throw InputError("--set shadow.moments_format=" + name +
                   ": shadow.filter=evsm stores four moments in rgba32f or rgba16f");
}

}  // namespace

VsmOptions VsmOptions::read(Settings& settings, MomentKind kind) {
  VsmOptions options;  // its member initialisers are the defaults
  options.kind = kind;
  options.format = read_format(settings, kind);
  options.blur = ranged_setting(settings, "shadow.vsm_blur", options.blur, 0.0f, 63.0f, false, "texels");
  options.mipmaps = settings.get<bool>("shadow.vsm_mipmaps", options.mipmaps);
  options.min_variance = ranged_setting(settings, "shadow.vsm_min_variance", options.min_variance, 0.0f, 1.0f, false,
                                        "squared fraction of the light's depth range");
  options.bleed_reduction = ranged_setting(settings, "shadow.vsm_bleed_reduction", options.bleed_reduction, 0.0f, 1.0f,
                                           true, "fraction of visibility cut off");
  if (kind == MomentKind::Vsm) {
    if (settings.contains("shadow.evsm_exponents"))
      throw InputError("--set shadow.evsm_exponents: applies to shadow.filter=evsm only");
    return options;
  }
  const std::vector<float> fallback = {options.exponents.x, options.exponents.y};
  const std::vector<float> e = settings.get<std::vector<float>>("shadow.evsm_exponents", fallback);
  if (e.size() != 2 || !(std::isfinite(e[0]) && e[0] > 0.0f) || !(std::isfinite(e[1]) && e[1] > 0.0f))
    throw InputError("--set shadow.evsm_exponents: must be [c+, c-], two numbers > 0");
  const float limit = options.format == MomentFormat::Rgba16f ? kEvsmMaxExponent16f : kEvsmMaxExponent32f;
  options.exponents = glm::min(glm::vec2(e[0], e[1]), glm::vec2(limit));
  options.exponents_clamped = e[0] > limit || e[1] > limit;
  return options;
}

std::string VsmOptions::to_string() const {
  std::ostringstream s;
  s << (kind == MomentKind::Vsm ? "vsm " : "evsm ") << format_name(format) << ", blur " << blur
    << (mipmaps ? ", mipmapped" : "") << ", min variance " << min_variance << ", bleed reduction " << bleed_reduction;
  if (kind == MomentKind::Evsm)
    s << ", exponents " << exponents.x << ", " << exponents.y << (exponents_clamped ? " (clamped to the format)" : "");
  return s.str();
}

}  // namespace duo::raster
