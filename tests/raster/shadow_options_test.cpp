// The shadow configuration as settings (raster/shadow/shadow_options.h) and
// the engine presets (raster/shadow/shadow_presets.h): parsing, defaults,
// errors that name the setting, and presets that set defaults explicit
// settings override. No GL: ShadowOptions::read alone.
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/util/error.h"
#include "raster/shadow/shadow_options.h"
#include "raster/shadow/shadow_presets.h"

namespace duo::raster {
namespace {

using SettingList = std::vector<std::pair<std::string, nlohmann::json>>;

ShadowOptions read(const SettingList& list) {
  Settings settings;
  for (const auto& [key, value] : list) settings.set(key, value);
  ShadowOptions options = ShadowOptions::read(settings);
  settings.require_all_used();  // every shadow setting given is one ShadowOptions reads
  return options;
}

// The InputError's message, or "" when `list` reads without one.
std::string error_of(const SettingList& list) {
  try {
    read(list);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const SettingList& list, const std::string& names, const std::string& says = "") {
  const std::string message = error_of(list);
  SCOPED_TRACE(nlohmann::json(list).dump());
  ASSERT_FALSE(message.empty()) << "should be an InputError";
  EXPECT_NE(message.find(names), std::string::npos) << message;
  if (!says.empty()) {
    EXPECT_NE(message.find(says), std::string::npos) << message;
  }
}

TEST(ShadowOptions, DefaultsAreTheRendererBeforeTheTechniques) {
  const ShadowOptions o = read({});
  EXPECT_EQ(o.preset, "");
  EXPECT_EQ(o.resolution, 2048);
  EXPECT_EQ(o.depth_format, DepthFormat::Unorm24);
  EXPECT_FALSE(o.reversed_z);
  EXPECT_EQ(o.cull, CullMode::None);
  EXPECT_EQ(o.bias.to_string(), "slope");
  EXPECT_EQ(o.polygon_offset_factor, 2.0f);
  EXPECT_EQ(o.polygon_offset_units, 4.0f);
  EXPECT_EQ(o.slope_bias_clamp.value, 0.0f);
  EXPECT_FALSE(o.slope_bias_in_shader);
  EXPECT_EQ(o.constant_bias.to_string(), "1 texel");
  EXPECT_EQ(o.normal_bias, 1.0f);
  EXPECT_EQ(o.normal_bias_angle, NormalBiasAngle::Sin);
  EXPECT_EQ(o.filter->name, "hard");
  EXPECT_EQ(read({{"shadow.filter", "pcf"}}).filter_values.integer("shadow.pcf_size"), 3);
  EXPECT_EQ(read({{"shadow.filter", "poisson"}}).filter_values.integer("shadow.poisson_samples"), 16);
  EXPECT_EQ(float(read({{"shadow.filter", "poisson"}}).filter_values.number("shadow.filter_radius")), 1.5f);
  EXPECT_EQ(float(read({{"shadow.filter", "pcss"}}).filter_values.number("shadow.pcss_max_radius")), 32.0f);
}

TEST(ShadowOptions, BiasMethodsAsPlusJoinedStringOrList) {
  EXPECT_EQ(read({{"shadow.bias", "slope+normal_offset"}}).bias.to_string(), "slope+normal_offset");
  EXPECT_EQ(read({{"shadow.bias", nlohmann::json::array({"normal_offset", "slope"})}}).bias.to_string(),
            "slope+normal_offset");
  EXPECT_EQ(read({{"shadow.bias", "receiver_plane+constant+normal_offset+slope"}}).bias.to_string(),
            "constant+slope+normal_offset+receiver_plane");
  const ShadowOptions none = read({{"shadow.bias", "none"}});
  EXPECT_FALSE(none.bias.any());
  EXPECT_EQ(none.bias.to_string(), "none");
  EXPECT_TRUE(read({{"shadow.bias", "constant"}}).bias.constant);
  EXPECT_TRUE(read({{"shadow.bias", "receiver_plane"}}).bias.receiver_plane);
}

TEST(ShadowOptions, BadBiasListsNameTheSetting) {
  expect_error({{"shadow.bias", "slope+bogus"}}, "shadow.bias", "unknown bias method 'bogus'");
  expect_error({{"shadow.bias", "none+slope"}}, "shadow.bias", "'none' cannot be combined");
  expect_error({{"shadow.bias", "slope+slope"}}, "shadow.bias", "listed twice");
  expect_error({{"shadow.bias", ""}}, "shadow.bias");
  expect_error({{"shadow.bias", "slope+"}}, "shadow.bias");
  expect_error({{"shadow.bias", 3}}, "shadow.bias");
  expect_error({{"shadow.bias", nlohmann::json::array({"slope", 3})}}, "shadow.bias");
}

TEST(ShadowOptions, ConstantBiasTakesAUnit) {
  auto constant = [](nlohmann::json value) {
    return read({{"shadow.bias", "constant"}, {"shadow.constant_bias", std::move(value)}}).constant_bias;
  };
  EXPECT_EQ(constant(0.002).to_string(), "0.002 world");
  EXPECT_EQ(constant("0.002").to_string(), "0.002 world");
  EXPECT_EQ(constant("1.5 texels").to_string(), "1.5 texels");
  EXPECT_EQ(constant("2texel").to_string(), "2 texels");
  EXPECT_EQ(constant("0.01 depth").unit, BiasLength::Unit::DepthRange);
  EXPECT_EQ(constant("0.01 depth").value, 0.01f);
  for (const char* bad : {"1 parsec", "-1", "abc", "1.5 depth", "nan texels"})
    expect_error({{"shadow.bias", "constant"}, {"shadow.constant_bias", bad}}, "shadow.constant_bias");
  expect_error({{"shadow.bias", "constant"}, {"shadow.constant_bias", -0.5}}, "shadow.constant_bias");
}

TEST(ShadowOptions, OutOfRangeValuesNameTheSetting) {
  expect_error({{"shadow.filter", "pcf"}, {"shadow.pcf_size", 4}}, "shadow.pcf_size", "odd");
  for (const nlohmann::json& v : {nlohmann::json(11), nlohmann::json(0), nlohmann::json(2.5), nlohmann::json("big")})
    expect_error({{"shadow.filter", "pcf"}, {"shadow.pcf_size", v}}, "shadow.pcf_size");
  for (int v : {0, 65}) expect_error({{"shadow.filter", "poisson"}, {"shadow.poisson_samples", v}}, "shadow.poisson_samples");
  for (double v : {0.0, -1.0, 100.0})
    expect_error({{"shadow.filter", "poisson"}, {"shadow.filter_radius", v}}, "shadow.filter_radius");
  expect_error({{"shadow.filter", "pcss"}, {"shadow.pcss_max_radius", 0}}, "shadow.pcss_max_radius");
  expect_error({{"shadow.slope_bias_clamp", -1e-4}}, "shadow.slope_bias_clamp");
  expect_error({{"shadow.polygon_offset_units", "many"}}, "shadow.polygon_offset_units");
  expect_error({{"shadow.bias", "normal_offset"}, {"shadow.normal_bias", -1}}, "shadow.normal_bias");
  expect_error({{"shadow.bias", "normal_offset"}, {"shadow.normal_bias_angle", "tan"}}, "shadow.normal_bias_angle",
               "sin, 1-cos, 1");
  expect_error({{"shadow.depth_format", "unorm32"}}, "shadow.depth_format", "unorm16, unorm24, float32");
  expect_error({{"shadow.cull", "sideways"}}, "shadow.cull", "none, back, front");
  expect_error({{"shadow.reversed_z", "maybe"}}, "shadow.reversed_z");
  expect_error({{"shadow.filter", "blur"}}, "shadow.filter", "hard, pcf, poisson, pcss");
}

// Moment maps have no depth format, bias, culling or reversed depth: asking
// for one with vsm/evsm is a contradiction naming both settings; the moment
// settings with another filter are as well.
TEST(ShadowOptions, MomentFiltersRejectDepthMapSettings) {
  for (const char* filter : {"vsm", "evsm"}) {
    expect_error({{"shadow.filter", filter}, {"shadow.bias", "slope"}}, "shadow.bias", "shadow.filter=");
    expect_error({{"shadow.filter", filter}, {"shadow.reversed_z", true}}, "shadow.reversed_z", filter);
    expect_error({{"shadow.filter", filter}, {"shadow.depth_format", "float32"}}, "shadow.depth_format", filter);
    expect_error({{"shadow.filter", filter}, {"shadow.cull", "front"}}, "shadow.cull", filter);
    expect_error({{"shadow.filter", filter}, {"shadow.normal_bias", 1}}, "shadow.normal_bias", filter);
  }
  expect_error({{"shadow.vsm_blur", 3}}, "shadow.vsm_blur", "shadow.filter=vsm or evsm");
  expect_error({{"shadow.filter", "pcf"}, {"shadow.evsm_exponents", nlohmann::json::array({5, 3})}}, "shadow.evsm_exponents", "vsm or evsm");
  expect_error({{"shadow.filter", "vsm"}, {"shadow.evsm_exponents", nlohmann::json::array({5, 3})}}, "shadow.evsm_exponents", "evsm");
}

TEST(ShadowOptions, MomentFiltersReadTheirOptions) {
  Settings settings;
  settings.set("shadow.filter", "evsm");
  settings.set("shadow.vsm_blur", 7);
  settings.set("shadow.moments_format", "rgba16f");
  settings.set("shadow.evsm_exponents", nlohmann::json::array({40, 3}));
  const ShadowOptions o = ShadowOptions::read(settings);
  EXPECT_TRUE(o.moments());
  EXPECT_EQ(o.vsm.filter->name, "evsm");
  EXPECT_EQ(o.vsm.blur, 7.0f);
  EXPECT_EQ(o.vsm.exponents.x, kEvsmMaxExponent16f);  // clamped to what half floats hold
  EXPECT_FALSE(o.bias.any());                         // no depth bias is reported for moment maps
  EXPECT_NE(o.to_string().find("evsm rgba16f"), std::string::npos) << o.to_string();
}

// A parameter of a technique that is not in use would be silently ignored:
// it is a contradiction, named as such.
TEST(ShadowOptions, ParametersOfTechniquesNotInUseAreErrors) {
  expect_error({{"shadow.normal_bias", 2}}, "shadow.normal_bias", "normal_offset");
  expect_error({{"shadow.bias", "none"}, {"shadow.polygon_offset_factor", 2}}, "shadow.polygon_offset_factor", "slope");
  expect_error({{"shadow.slope_bias_clamp", 0.001}, {"shadow.bias", "constant"}}, "shadow.slope_bias_clamp");
  expect_error({{"shadow.constant_bias", 0.1}}, "shadow.constant_bias", "constant");
  expect_error({{"shadow.pcf_size", 5}}, "shadow.pcf_size", "shadow.filter=pcf");
  expect_error({{"shadow.filter", "pcss"}, {"shadow.filter_radius", 2}}, "shadow.filter_radius", "poisson");
  expect_error({{"shadow.filter", "poisson"}, {"shadow.pcss_max_radius", 8}}, "shadow.pcss_max_radius", "pcss");
  expect_error({{"shadow.poisson_samples", 8}}, "shadow.poisson_samples");
  // ... and in use they read.
  EXPECT_EQ(read({{"shadow.filter", "pcss"}, {"shadow.poisson_samples", 8}}).filter_values.integer("shadow.poisson_samples"), 8);
  EXPECT_EQ(read({{"shadow.bias", "slope+normal_offset"}, {"shadow.normal_bias", 2}}).normal_bias, 2.0f);
}

TEST(ShadowOptions, ToStringNamesEveryActiveParameter) {
  const ShadowOptions o = read({{"shadow.bias", "constant+slope+normal_offset"},
                                {"shadow.constant_bias", "0.5 texels"},
                                {"shadow.slope_bias_clamp", 0.001},
                                {"shadow.normal_bias", 1.5},
                                {"shadow.normal_bias_angle", "1-cos"},
                                {"shadow.filter", "poisson"},
                                {"shadow.poisson_samples", 12},
                                {"shadow.depth_format", "float32"},
                                {"shadow.reversed_z", true},
                                {"shadow.cull", "front"},
                                {"shadow.resolution", 1024}});
  EXPECT_EQ(o.to_string(),
            "filter poisson 12 taps radius 1.5 texels, bias constant+slope+normal_offset (constant 0.5 texels, polygon "
            "offset factor 2 units 4 clamp 0.001 depth, normal 1.5 texels x 1-cos), float32 reversed z, cull front, "
            "resolution 1024");
}

// The values each preset documents (shadow_presets.cpp), converted to
// duorender's units.
TEST(ShadowPresets, SetTheDocumentedValues) {
  const ShadowOptions filament = read({{"shadow.preset", "filament"}});
  EXPECT_EQ(filament.resolution, 1024);
  EXPECT_EQ(filament.bias.to_string(), "constant+slope+normal_offset");
  EXPECT_EQ(filament.constant_bias.to_string(), "0.001 world");
  EXPECT_EQ(filament.polygon_offset_factor, 2.0f);
  EXPECT_EQ(filament.polygon_offset_units, 0.5f);
  EXPECT_EQ(filament.normal_bias, 1.0f);
  EXPECT_EQ(filament.normal_bias_angle, NormalBiasAngle::Sin);
  EXPECT_EQ(filament.filter->name, "pcf");
  EXPECT_EQ(filament.filter_values.integer("shadow.pcf_size"), 3);

  const ShadowOptions urp = read({{"shadow.preset", "unity-urp"}});
  EXPECT_EQ(urp.bias.to_string(), "constant+normal_offset");
  EXPECT_EQ(urp.constant_bias.to_string(), "2.5 texels");  // depth bias 1 texel × the soft kernel's 2.5
  EXPECT_EQ(urp.normal_bias, 2.5f);
  EXPECT_EQ(urp.normal_bias_angle, NormalBiasAngle::OneMinusCos);
  EXPECT_EQ(urp.filter->name, "pcf");
  EXPECT_EQ(urp.filter_values.integer("shadow.pcf_size"), 5);
  EXPECT_EQ(urp.bias_side, BiasSide::Caster);  // ApplyShadowBias moves the caster's vertices

  const ShadowOptions hdrp = read({{"shadow.preset", "unity-hdrp"}});
  EXPECT_EQ(hdrp.bias.to_string(), "slope+normal_offset");
  EXPECT_EQ(hdrp.polygon_offset_factor, 0.5f);
  EXPECT_EQ(hdrp.normal_bias, 0.75f);
  EXPECT_EQ(hdrp.normal_bias_angle, NormalBiasAngle::One);

  const ShadowOptions godot = read({{"shadow.preset", "godot"}});
  EXPECT_EQ(godot.bias.to_string(), "constant+normal_offset");
  EXPECT_EQ(godot.constant_bias.unit, BiasLength::Unit::DepthRange);
  EXPECT_FLOAT_EQ(godot.constant_bias.value, 0.001f);  // 0.1 / 100 × blur 1
  EXPECT_EQ(godot.normal_bias, 2.0f);
  EXPECT_EQ(godot.normal_bias_angle, NormalBiasAngle::OneMinusCos);
  EXPECT_EQ(godot.filter->name, "poisson");

  const ShadowOptions unreal = read({{"shadow.preset", "unreal"}});
  EXPECT_EQ(unreal.resolution, 2048);
  EXPECT_EQ(unreal.bias.to_string(), "constant+slope");
  EXPECT_EQ(unreal.constant_bias.to_string(), "5 texels");  // CSMDepthBias 10 × Shadow Bias 0.5
  EXPECT_EQ(unreal.polygon_offset_factor, 7.5f);            // 3 × 5 × Shadow Slope Bias 0.5
  EXPECT_EQ(unreal.polygon_offset_units, 0.0f);
  EXPECT_EQ(unreal.slope_bias_clamp.to_string(), "7.5 texels");  // tan θ ≤ 1: the slope term at 45°

  const ShadowOptions falcor = read({{"shadow.preset", "falcor"}});
  EXPECT_EQ(falcor.resolution, 2048);
  EXPECT_EQ(falcor.bias.to_string(), "none");  // moment maps take no depth bias
  EXPECT_EQ(falcor.filter->name, "evsm");  // Falcor's CSM filter, exponents (5.54, 3.0)
  EXPECT_EQ(falcor.vsm.exponents, glm::vec2(5.54f, 3.0f));
  const ShadowOptions falcor_pcf = read({{"shadow.preset", "falcor"}, {"shadow.filter", "pcf"}});
  EXPECT_EQ(falcor_pcf.filter_values.integer("shadow.pcf_size"), 5);
  EXPECT_EQ(falcor_pcf.bias.to_string(), "constant");
  EXPECT_EQ(falcor_pcf.constant_bias.to_string(), "0.005 depth");
}

TEST(ShadowPresets, ExplicitSettingsWin) {
  const ShadowOptions o = read({{"shadow.preset", "filament"},
                                {"shadow.resolution", 512},
                                {"shadow.polygon_offset_units", 3},
                                {"shadow.pcf_size", 5}});
  EXPECT_EQ(o.resolution, 512);
  EXPECT_EQ(o.polygon_offset_units, 3.0f);
  EXPECT_EQ(o.filter_values.integer("shadow.pcf_size"), 5);
  // ... and what was not given stays the preset's.
  EXPECT_EQ(o.polygon_offset_factor, 2.0f);
  EXPECT_EQ(o.constant_bias.to_string(), "0.001 world");
  EXPECT_EQ(o.filter->name, "pcf");
  EXPECT_EQ(o.to_string().rfind("preset filament: ", 0), 0u) << o.to_string();

  // Overriding the preset's bias list drops its methods' parameters with it;
  // giving one of them explicitly is then a contradiction again.
  const ShadowOptions slope_only = read({{"shadow.preset", "filament"}, {"shadow.bias", "slope"}});
  EXPECT_EQ(slope_only.bias.to_string(), "slope");
  expect_error({{"shadow.preset", "filament"}, {"shadow.bias", "slope"}, {"shadow.normal_bias", 2}},
               "shadow.normal_bias");
  // A parameter of a method the preset turns on is fine without naming the method.
  EXPECT_EQ(read({{"shadow.preset", "unity-urp"}, {"shadow.normal_bias", 1}}).normal_bias, 1.0f);
}

TEST(ShadowPresets, UnknownPresetListsTheKnownOnes) {
  expect_error({{"shadow.preset", "cryengine"}}, "shadow.preset",
               "filament, unity-urp, unity-hdrp, godot, unreal, falcor");
  for (const ShadowPreset& p : shadow_presets()) {
    EXPECT_EQ(find_shadow_preset(p.name), &p);
    EXPECT_FALSE(p.note.empty()) << p.name;
    EXPECT_NO_THROW(read({{"shadow.preset", std::string(p.name)}})) << p.name;
  }
  EXPECT_EQ(find_shadow_preset(""), nullptr);
}

}  // namespace
}  // namespace duo::raster
