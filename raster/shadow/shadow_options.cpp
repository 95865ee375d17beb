#include "raster/shadow/shadow_options.h"

#include <sstream>
#include <string_view>
#include <vector>

#include "raster/shaders/shadow_shared.h"
#include "raster/shadow/shadow_presets.h"
#include "raster/shadow/techniques/shadow_maps.h"

namespace duo::raster {
namespace {

// [shadow.technique]: its choices are the registered techniques.
SettingSpec technique_setting() {
  SettingSpec spec{.key = "shadow.technique", .type = SettingSpec::Type::Name, .fallback = "shadow_map",
                   .doc = "how shadows are made: the techniques below, each with its own settings"};
  for (const ShadowTechniqueType& t : shadow_techniques()) spec.names.push_back(t.name);
  return spec;
}

const SettingSpec kPreset{.key = "shadow.preset", .type = SettingSpec::Type::Text, .fallback = "",
                          .accepts = "\"\" or filament, unity-urp, unity-hdrp, godot, unreal, falcor",
                          .doc = "an engine's defaults for every setting below; settings given explicitly win"};

}  // namespace

int shader_code(NormalBiasAngle angle) {
  using namespace shadow_shared;
  switch (angle) {
    case NormalBiasAngle::Sin: return DUO_NORMAL_BIAS_SIN;
    case NormalBiasAngle::OneMinusCos: return DUO_NORMAL_BIAS_ONE_MINUS_COS;
    case NormalBiasAngle::One: break;
  }
  return DUO_NORMAL_BIAS_ONE;
}

ShadowOptions ShadowOptions::read(Settings& settings) {
  // The preset first: its values are the defaults of every read below.
  const std::string preset = read_setting(settings, kPreset).get<std::string>();
  ShadowOptions d;  // member initialisers: the defaults without a preset
  if (!preset.empty()) {
    const ShadowPreset* found = find_shadow_preset(preset);
    if (!found) {
      std::string names;
      for (const ShadowPreset& p : shadow_presets()) names += (names.empty() ? "" : ", ") + std::string(p.name);
      throw InputError("--set shadow.preset=" + preset + ": unknown engine preset (one of " + names + ")");
    }
    d = found->defaults();
    d.preset = preset;
  }
  ShadowOptions o = d;
  o.technique = find_shadow_technique(read_setting(settings, technique_setting(), d.technique->name).get<std::string>());
  o.technique->read(settings, d, o);
  // A technique without maps reads settings no other does: given with another, a contradiction.
  for (const ShadowTechniqueType& t : shadow_techniques())
    if (!t.renders_maps && &t != o.technique)
      for (const SettingSpec& s : t.settings())
        if (settings.contains(s.key))
          throw InputError("--set " + s.key + ": only applies with shadow.technique=" + t.name);
  return o;
}

std::vector<SettingGroup> ShadowOptions::setting_groups() {
  std::vector<SettingGroup> groups = {{"shadow", "how shadows are made", {technique_setting(), kPreset}}};
  for (const ShadowTechniqueType& t : shadow_techniques())
    groups.push_back({"shadow.technique=" + t.name, t.summary, t.settings()});
  return groups;
}

std::string ShadowOptions::to_string() const {
  return (preset.empty() ? "" : "preset " + preset + ": ") + technique->describe(*this);
}

}  // namespace duo::raster
