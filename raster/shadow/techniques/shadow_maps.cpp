#include "raster/shadow/techniques/shadow_maps.h"

#include <cmath>
#include <sstream>
#include <string_view>
#include <vector>

#include "raster/named_setting.h"
#include "raster/shadow/shadow_options.h"

namespace duo::raster {
namespace {

std::string number(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

[[noreturn]] void bad(std::string_view key, const std::string& value, const std::string& why) {
  throw InputError("--set " + std::string(key) + "=" + value + ": " + why);
}

// A setting that belongs to a method or filter not in use is a contradiction,
// not a silent no-op (it is still marked read, so the message is this one).
void require_in_use(const Settings& settings, std::string_view key, bool in_use, const std::string& needs) {
  if (settings.contains(key) && !in_use)
    throw InputError("--set " + std::string(key) + ": only applies with " + needs);
}

BiasMethods parse_bias(Settings& settings, const BiasMethods& fallback) {
  constexpr std::string_view key = "shadow.bias";
  const nlohmann::json value = settings.get<nlohmann::json>(key, nlohmann::json(fallback.to_string()));
  std::vector<std::string> names;
  if (value.is_string()) {
    const std::string text = value.get<std::string>();
    std::size_t start = 0;
    while (true) {
      const std::size_t plus = text.find('+', start);
      names.push_back(text.substr(start, plus == std::string::npos ? std::string::npos : plus - start));
      if (plus == std::string::npos) break;
      start = plus + 1;
    }
  } else if (value.is_array()) {
    for (const nlohmann::json& item : value) {
      if (!item.is_string()) bad(key, value.dump(), "list items must be method names");
      names.push_back(item.get<std::string>());
    }
  } else {
    bad(key, value.dump(), "must be a '+'-joined string or a list of method names");
  }
  const std::string shown = value.is_string() ? value.get<std::string>() : value.dump();
  const std::string choices = "none, constant, slope, normal_offset, receiver_plane";
  BiasMethods methods;
  bool none = false;
  for (const std::string& name : names) {
    bool* flag = name == "constant"         ? &methods.constant
                 : name == "slope"          ? &methods.slope
                 : name == "normal_offset"  ? &methods.normal_offset
                 : name == "receiver_plane" ? &methods.receiver_plane
                                            : nullptr;
    if (name == "none") {
      none = true;
      continue;
    }
    if (!flag) bad(key, shown, "unknown bias method '" + name + "' (one of " + choices + ")");
    if (*flag) bad(key, shown, "'" + name + "' is listed twice");
    *flag = true;
  }
  if (none && (names.size() > 1)) bad(key, shown, "'none' cannot be combined with other methods");
  if (names.empty() || (!none && !methods.any())) bad(key, shown, "no bias method given (use none for none)");
  return methods;
}

// A number with an optional unit; a bare number is in `bare_unit`.
BiasLength parse_length(Settings& settings, std::string_view key, BiasLength fallback,
                        const std::string& bare_unit = "world") {
  const nlohmann::json value = settings.get<nlohmann::json>(key, nlohmann::json());
  if (value.is_null()) return fallback;
  BiasLength length;
  std::string unit = bare_unit;
  if (value.is_number()) {
    length.value = value.get<float>();
  } else if (value.is_string()) {
    const std::string text = value.get<std::string>();
    std::size_t used = 0;
    try {
      length.value = std::stof(text, &used);
    } catch (const std::exception&) {
      bad(key, text, "must be a number with an optional unit: world, texel(s) or depth");
    }
    unit = text.substr(used);
    unit.erase(0, unit.find_first_not_of(' '));
    if (unit.empty()) unit = bare_unit;
  } else {
    bad(key, value.dump(), "must be a number (" + bare_unit + " units) or a string such as \"1 texel\"");
  }
  const std::string shown = value.is_string() ? value.get<std::string>() : value.dump();
  if (unit == "world")
    length.unit = BiasLength::Unit::World;
  else if (unit == "texel" || unit == "texels")
    length.unit = BiasLength::Unit::Texels;
  else if (unit == "depth")
    length.unit = BiasLength::Unit::DepthRange;
  else
    bad(key, shown, "unknown unit '" + unit + "' (world, texels or depth)");
  if (!(std::isfinite(length.value) && length.value >= 0.0f)) bad(key, shown, "must be a finite distance ≥ 0");
  if (length.unit == BiasLength::Unit::DepthRange && length.value >= 1.0f)
    bad(key, shown, "a depth-range bias must be below 1 (the whole range)");
  return length;
}

// [shadow.filter]: its choices are the registered filters.
SettingSpec filter_setting() {
  SettingSpec spec{.key = "shadow.filter", .type = SettingSpec::Type::Name, .fallback = "hard",
                   .doc = "how a map becomes visibility: the filters below, each with its own settings"};
  for (const ShadowFilterType& f : shadow_filters()) spec.names.push_back(f.name);
  return spec;
}

// The registered filter shadow.filter names ("must be one of …" otherwise).
const ShadowFilterType* read_filter(Settings& settings, const ShadowFilterType* fallback) {
  return find_shadow_filter(read_setting(settings, filter_setting(), fallback->name).get<std::string>());
}

bool reads_setting(const ShadowFilterType& filter, std::string_view key) {
  for (const FilterSetting& s : filter.settings)
    if (s.spec.key == key) return true;
  return false;
}

// "vsm or evsm or msm": the filters that render moment maps.
std::string moment_filter_names() {
  std::string names;
  for (const ShadowFilterType& f : shadow_filters())
    if (f.moments()) names += (names.empty() ? "" : " or ") + f.name;
  return names;
}

// The chosen filter's own settings, each defaulting to the preset's value
// where it has one; another filter's, given explicitly, is a contradiction.
FilterValues read_filter_values(Settings& settings, const ShadowFilterType& filter, const FilterValues& preset) {
  for (const ShadowFilterType& other : shadow_filters())
    for (const FilterSetting& s : other.settings)
      require_in_use(settings, s.spec.key, reads_setting(filter, s.spec.key),
                     "shadow.filter=" + filters_reading(s.spec.key));
  FilterValues values;
  for (const FilterSetting& s : filter.settings)
    values.set(s.spec.key, read_setting(settings, s.spec, preset.has(s.spec.key) ? preset.at(s.spec.key)
                                                                                  : nlohmann::json()));
  return values;
}

constexpr std::pair<std::string_view, CullMode> kCulls[] = {
    {"none", CullMode::None}, {"back", CullMode::Back}, {"front", CullMode::Front}};
constexpr std::pair<std::string_view, BiasSide> kSides[] = {{"receiver", BiasSide::Receiver},
                                                            {"caster", BiasSide::Caster}};
constexpr std::pair<std::string_view, NormalBiasAngle> kAngles[] = {
    {"sin", NormalBiasAngle::Sin}, {"1-cos", NormalBiasAngle::OneMinusCos}, {"1", NormalBiasAngle::One}};

using Type = SettingSpec::Type;

// The maps' settings, declared once: read below, listed by `duorender
// settings`. Their defaults are ShadowOptions' member initialisers
// (shadow_options.h says what each means); a preset's replace them when read.
const SettingSpec kResolution{.key = "shadow.resolution", .type = Type::Integer, .fallback = 2048, .lo = 128,
                              .hi = 8192, .unit = "texels",
                              .doc = "per side of each map (of each cube face); a power of two"};
const SettingSpec kDepthFormat{.key = "shadow.depth_format", .type = Type::Name, .fallback = "unorm24",
                               .names = setting_names(kDepthFormats), .doc = "the maps' depth format"};
const SettingSpec kReversedZ{.key = "shadow.reversed_z", .type = Type::Flag, .fallback = false,
                             .doc = "near → 1, far → 0 in every map"};
const SettingSpec kCull{.key = "shadow.cull", .type = Type::Name, .fallback = "none", .names = setting_names(kCulls),
                        .doc = "the caster faces the shadow pass discards"};
const SettingSpec kBias{.key = "shadow.bias", .type = Type::Custom, .fallback = "slope",
                        .accepts = "none, or constant, slope, normal_offset, receiver_plane joined by '+' or listed",
                        .doc = "the bias methods; each method's parameters follow"};
const SettingSpec kPolygonOffsetFactor{.key = "shadow.polygon_offset_factor", .type = Type::Real, .fallback = 2.0,
                                       .unit = "× the caster's depth slope", .doc = "slope: glPolygonOffset's factor"};
const SettingSpec kPolygonOffsetUnits{.key = "shadow.polygon_offset_units", .type = Type::Real, .fallback = 4.0,
                                      .unit = "depth steps", .doc = "slope: glPolygonOffset's units"};
const SettingSpec kSlopeBiasClamp{.key = "shadow.slope_bias_clamp", .type = Type::Custom, .fallback = 0.0,
                                  .accepts = "a depth-range number below 1, or \"N texels\"; ≥ 0, 0: no clamp",
                                  .doc = "slope: the largest offset the slope bias adds"};
const SettingSpec kSlopeBiasInShader{.key = "shadow.slope_bias_in_shader", .type = Type::Flag, .fallback = false,
                                     .doc = "slope: computed in the fragment shader instead of glPolygonOffset"};
const SettingSpec kConstantBias{.key = "shadow.constant_bias", .type = Type::Custom, .fallback = "1 texel",
                                .accepts = "a number (world units), or \"N texels\" or \"N depth\"; ≥ 0",
                                .doc = "constant: how far the receiver moves towards the light"};
const SettingSpec kNormalBias{.key = "shadow.normal_bias", .type = Type::Real, .fallback = 1.0, .lo = 0, .hi = 64,
                              .unit = "texels", .doc = "normal_offset: k, the move along N of k·texel·s(θ)"};
const SettingSpec kNormalBiasAngle{.key = "shadow.normal_bias_angle", .type = Type::Name, .fallback = "sin",
                                   .names = setting_names(kAngles), .doc = "normal_offset: s(θ)"};
const SettingSpec kBiasSide{.key = "shadow.bias_side", .type = Type::Name, .fallback = "receiver",
                            .names = setting_names(kSides),
                            .doc = "constant, normal_offset: moved on the receiver or on the caster"};

// The depth maps' own settings: none applies to planar shadows or moment maps.
const SettingSpec* const kDepthMapSettings[] = {&kDepthFormat, &kReversedZ, &kCull, &kBias, &kPolygonOffsetFactor,
                                                &kPolygonOffsetUnits, &kSlopeBiasClamp, &kSlopeBiasInShader,
                                                &kConstantBias, &kNormalBias, &kNormalBiasAngle, &kBiasSide};

}  // namespace

std::string BiasLength::to_string() const {
  const char* name = unit == Unit::World ? " world" : unit == Unit::Texels ? (value == 1.0f ? " texel" : " texels")
                                                                            : " depth";
  return number(value) + name;
}

std::string BiasMethods::to_string() const {
  std::string s;
  for (auto [on, name] : {std::pair{constant, "constant"}, std::pair{slope, "slope"},
                          std::pair{normal_offset, "normal_offset"}, std::pair{receiver_plane, "receiver_plane"}})
    if (on) s += (s.empty() ? "" : "+") + std::string(name);
  return s.empty() ? "none" : s;
}

std::string to_string(DepthFormat format) { return setting_name(format, kDepthFormats); }
std::string to_string(CullMode cull) { return setting_name(cull, kCulls); }
std::string to_string(NormalBiasAngle angle) { return setting_name(angle, kAngles); }
std::string to_string(BiasSide side) { return setting_name(side, kSides); }

std::vector<SettingSpec> map_settings() {
  std::vector<SettingSpec> specs = {kResolution, filter_setting()};
  for (const SettingSpec* s : kDepthMapSettings) specs.push_back(*s);
  return specs;
}

void read_map_settings(Settings& settings, const ShadowOptions& d, ShadowOptions& o) {
  o.resolution = read_setting(settings, kResolution, d.resolution).get<int>();
  if ((o.resolution & (o.resolution - 1)) != 0)
    bad("shadow.resolution", std::to_string(o.resolution), "must be a power of two from 128 to 8192 (texels)");
  o.filter = read_filter(settings, d.filter);
  // Moment maps store filtered depth moments: no depth format, no depth
  // bias (the variance floor replaces it), no culling, no reversed depth.
  // Given explicitly these contradict the filter; from a preset they are
  // ignored (the preset's note says which it set).
  const bool moments = o.moments();
  if (moments) {
    for (const SettingSpec* s : kDepthMapSettings)
      if (settings.contains(s->key))
        throw InputError("--set " + s->key + " contradicts --set shadow.filter=" +
                         o.filter->name + ": moment shadow maps have no depth format, depth bias, culling or reversed depth "
                         "(shadow.vsm_min_variance plays the bias's part)");
    o.vsm = VsmOptions::read(settings, *o.filter);
  } else {
    for (const SettingSpec& s : moment_map_settings())
      require_in_use(settings, s.key, false, "shadow.filter=" + moment_filter_names());
  }
  o.depth_format = named_setting(settings, kDepthFormat, d.depth_format, kDepthFormats);
  o.reversed_z = read_setting(settings, kReversedZ, d.reversed_z).get<bool>();
  o.cull = named_setting(settings, kCull, d.cull, kCulls);

  o.bias = parse_bias(settings, d.bias);
  const BiasMethods& b = o.bias;
  require_in_use(settings, "shadow.polygon_offset_factor", b.slope, "shadow.bias including slope");
  require_in_use(settings, "shadow.polygon_offset_units", b.slope, "shadow.bias including slope");
  require_in_use(settings, "shadow.slope_bias_clamp", b.slope, "shadow.bias including slope");
  require_in_use(settings, "shadow.slope_bias_in_shader", b.slope, "shadow.bias including slope");
  require_in_use(settings, "shadow.constant_bias", b.constant, "shadow.bias including constant");
  require_in_use(settings, "shadow.normal_bias", b.normal_offset, "shadow.bias including normal_offset");
  require_in_use(settings, "shadow.normal_bias_angle", b.normal_offset, "shadow.bias including normal_offset");
  require_in_use(settings, "shadow.bias_side", b.constant || b.normal_offset,
                 "shadow.bias including constant or normal_offset");
  o.polygon_offset_factor = read_setting(settings, kPolygonOffsetFactor, d.polygon_offset_factor).get<float>();
  o.polygon_offset_units = read_setting(settings, kPolygonOffsetUnits, d.polygon_offset_units).get<float>();
  o.slope_bias_clamp = parse_length(settings, "shadow.slope_bias_clamp", d.slope_bias_clamp, "depth");
  if (o.slope_bias_clamp.unit == BiasLength::Unit::World)
    bad("shadow.slope_bias_clamp", o.slope_bias_clamp.to_string(),
        "must be in depth-range units (a number) or texels (\"7.5 texels\")");
  o.slope_bias_in_shader = read_setting(settings, kSlopeBiasInShader, d.slope_bias_in_shader).get<bool>();
  o.constant_bias = parse_length(settings, "shadow.constant_bias", d.constant_bias);
  o.normal_bias = read_setting(settings, kNormalBias, d.normal_bias).get<float>();
  o.normal_bias_angle = named_setting(settings, kNormalBiasAngle, d.normal_bias_angle, kAngles);
  o.bias_side = named_setting(settings, kBiasSide, d.bias_side, kSides);
  if (o.bias_side == BiasSide::Caster && b.constant && o.constant_bias.unit == BiasLength::Unit::DepthRange)
    throw InputError("--set shadow.bias_side=caster: shadow.constant_bias " + o.constant_bias.to_string() +
                     " is a depth offset with no caster-side form (give it in world units or texels)");

  if (moments) {
    // The depth map's settings a preset may have set do not apply: reset
    // them so reports and program variants do not show them.
    const ShadowOptions plain;
    o.depth_format = plain.depth_format;
    o.reversed_z = false;
    o.cull = CullMode::None;
    o.bias = BiasMethods{};
    o.bias_side = BiasSide::Receiver;
  }
  o.filter_values = read_filter_values(settings, *o.filter, d.filter_values);
}

void refuse_cascaded_moments(const ShadowOptions& o) {
  if (o.moments())
    throw InputError("--set shadow.cascades=" + std::to_string(o.cascades.count) + " contradicts --set shadow.filter=" +
                     o.filter->name + ": cascaded moment maps are not implemented (use a depth-map filter)");
}

std::string describe_maps(const ShadowOptions& o) {
  std::ostringstream s;
  s << "filter " << o.filter->name;
  if (o.filter->describe) s << " " << o.filter->describe(o.filter_values);
  if (o.moments()) {
    s << " (" << o.vsm.to_string() << "), resolution " << o.resolution;
    return s.str();
  }
  s << ", bias " << o.bias.to_string();
  std::vector<std::string> parameters;
  if (o.bias.constant) parameters.push_back("constant " + o.constant_bias.to_string());
  if (o.bias.slope) {
    std::string p = "polygon offset factor " + number(o.polygon_offset_factor) + " units " +
                    number(o.polygon_offset_units);
    if (o.slope_bias_clamp.value > 0.0f) p += " clamp " + o.slope_bias_clamp.to_string();
    if (o.slope_bias_in_shader) p += " in shader";
    parameters.push_back(p);
  }
  if (o.bias.normal_offset)
    parameters.push_back("normal " + number(o.normal_bias) + " texels x " + to_string(o.normal_bias_angle));
  if ((o.bias.constant || o.bias.normal_offset) && o.bias_side == BiasSide::Caster)
    parameters.push_back("on the caster");
  if (!parameters.empty()) {
    s << " (";
    for (std::size_t i = 0; i < parameters.size(); ++i) s << (i ? ", " : "") << parameters[i];
    s << ")";
  }
  s << ", " << to_string(o.depth_format) << (o.reversed_z ? " reversed z" : " standard z") << ", cull "
    << to_string(o.cull) << ", resolution " << o.resolution;
  return s.str();
}

}  // namespace duo::raster
