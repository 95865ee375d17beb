#include "raster/shadow/vsm_options.h"

#include <algorithm>
#include <sstream>

namespace duo::raster {
namespace {

using Type = SettingSpec::Type;

const char* format_name(MomentFormat format) {
  switch (format) {
    case MomentFormat::Rg32f: return "rg32f";
    case MomentFormat::Rgba32f: return "rgba32f";
    case MomentFormat::Rgba16f: return "rgba16f";
  }
  return "?";
}

MomentFormat format_named(const std::string& name) {
  return name == "rg32f" ? MomentFormat::Rg32f : name == "rgba16f" ? MomentFormat::Rgba16f : MomentFormat::Rgba32f;
}

bool reads(const ShadowFilterType& filter, std::string_view key) {
  return std::find(filter.moment_settings.begin(), filter.moment_settings.end(), key) != filter.moment_settings.end();
}

const SettingSpec& spec(std::string_view key) {
  for (const SettingSpec& s : moment_map_settings())
    if (s.key == key) return s;
  throw std::logic_error("no moment-map setting " + std::string(key));
}

}  // namespace

const std::vector<SettingSpec>& moment_map_settings() {
  static const std::vector<SettingSpec> specs = {
      {.key = "shadow.moments_format", .type = Type::Name, .fallback = "rg32f",
       .names = {"rg32f", "rgba32f", "rgba16f"},
       .doc = "the moment map's format, as the filter allows: vsm rg32f; evsm rgba32f or rgba16f; msm rgba32f"},
      {.key = "shadow.vsm_blur", .type = Type::Real, .fallback = 5.0, .lo = 0, .hi = 63, .unit = "texels",
       .doc = "width of the separable Gaussian over the moments (σ = width/6); 0 or 1: none"},
      {.key = "shadow.vsm_mipmaps", .type = Type::Flag, .fallback = false,
       .doc = "build mipmaps after the blur and sample them trilinearly"},
      {.key = "shadow.vsm_min_variance", .type = Type::Real, .fallback = 1e-6, .lo = 0, .hi = 1,
       .unit = "squared fraction of the light's depth range", .doc = "vsm, evsm: floor of the variance, a depth bias"},
      {.key = "shadow.vsm_bleed_reduction", .type = Type::Real, .fallback = 0.15, .lo = 0, .hi = 1, .hi_open = true,
       .unit = "fraction of visibility cut off", .doc = "visibility p becomes linstep(a, 1, p)"},
      {.key = "shadow.evsm_exponents", .type = Type::Reals, .fallback = {5.54, 3.0}, .lo = 0, .lo_open = true,
       .count = 2, .doc = "evsm: [c+, c-], clamped to what the format holds"}};
  return specs;
}

VsmOptions VsmOptions::read(Settings& settings, const ShadowFilterType& filter) {
  VsmOptions options;  // its member initialisers are the defaults
  options.filter = &filter;
  SettingSpec format = spec("shadow.moments_format");
  format.names = filter.moment_formats;
  options.format = format_named(read_setting(settings, format, filter.moment_formats.front()).get<std::string>());
  options.blur = read_setting(settings, spec("shadow.vsm_blur")).get<float>();
  options.mipmaps = read_setting(settings, spec("shadow.vsm_mipmaps")).get<bool>();
  for (const char* key : {"shadow.vsm_min_variance", "shadow.vsm_bleed_reduction", "shadow.evsm_exponents"})
    if (settings.contains(key) && !reads(filter, key))
      throw InputError("--set " + std::string(key) + ": applies to shadow.filter=" + filters_reading(key) + " only");
  if (reads(filter, "shadow.vsm_min_variance"))
    options.min_variance = read_setting(settings, spec("shadow.vsm_min_variance")).get<float>();
  if (reads(filter, "shadow.vsm_bleed_reduction"))
    options.bleed_reduction = read_setting(settings, spec("shadow.vsm_bleed_reduction")).get<float>();
  if (!reads(filter, "shadow.evsm_exponents")) return options;
  const std::vector<float> asked = read_setting(settings, spec("shadow.evsm_exponents")).get<std::vector<float>>();
  const float limit = options.format == MomentFormat::Rgba16f ? kEvsmMaxExponent16f : kEvsmMaxExponent32f;
  options.exponents = glm::min(glm::vec2(asked[0], asked[1]), glm::vec2(limit));
  options.exponents_clamped = asked[0] > limit || asked[1] > limit;
  return options;
}

std::string VsmOptions::to_string() const {
  std::ostringstream s;
  s << filter->name << " " << format_name(format) << ", blur " << blur << (mipmaps ? ", mipmapped" : "");
  if (reads(*filter, "shadow.vsm_min_variance")) s << ", min variance " << min_variance;
  if (reads(*filter, "shadow.vsm_bleed_reduction")) s << ", bleed reduction " << bleed_reduction;
  if (reads(*filter, "shadow.evsm_exponents"))
    s << ", exponents " << exponents.x << ", " << exponents.y << (exponents_clamped ? " (clamped to the format)" : "");
  return s.str();
}

}  // namespace duo::raster
