#pragma once
// Engine presets for shadow.preset: each engine's default shadow settings
// (from the engines' sources: Filament's ShadowOptions, Unity URP's and HDRP's
// light defaults, Godot 4's Light3D, Unreal's r.Shadow.CSM* CVars, Falcor's
// CSM pass) converted to duorender's settings
// and units, so one scene shows how each engine's defaults fare. A preset
// only sets defaults: ShadowOptions::read lets settings given explicitly win.
// Every conversion is written beside its value in shadow_presets.cpp; what an
// engine does that duorender cannot yet reproduce (explicit cascade split fractions, caster-
// side normal offset, soft comparisons) is said in the preset's note, which
// the renderer writes into the image metadata as raster.shadow_preset.
#include <span>
#include <string_view>

#include "raster/shadow/shadow_options.h"

namespace duo::raster {

struct ShadowPreset {
  std::string_view name;   // the shadow.preset value
  std::string_view note;   // what maps to what, and what is approximated
  ShadowOptions (*defaults)();  // ShadowOptions{} with the engine's values in place
};

// Every preset, in the order the error message lists them.
std::span<const ShadowPreset> shadow_presets();

// The preset called `name`, or nullptr.
const ShadowPreset* find_shadow_preset(std::string_view name);

}  // namespace duo::raster
