#pragma once
// A shadow technique (shadow.technique=<name>): how a frame makes each
// light's shadows, the settings it reads into ShadowOptions, how reports
// describe it, and the passes it runs for the frame graph's "shadows"
// resource (raster/frame_passes.h). Each is one file in this folder,
// registered by one line in shadow_techniques.cpp:
//   shadow_map  one depth or moment map per light (Williams 1978);
//   cascades    shadow maps, with a directional light's split into cascades
//               over the camera's depth range (Zhang et al. 2006);
//   planar      casters flattened onto one receiving plane (Blinn 1988);
//   lightmap    directional lights' visibility baked once, at rest.
#include <string>
#include <string_view>
#include <vector>

#include "common/util/setting_spec.h"
#include "common/util/settings.h"

namespace duo::raster {

struct Frame;
struct ShadowOptions;

struct ShadowTechniqueType {
  std::string name = {};     // shadow.technique=<name>
  std::string summary = {};  // one line: what it does, its source
  // Whether it renders a map per light (depth or moment maps, which the
  // filter reads); false: it writes a visibility mask per light at the
  // G-buffer's size instead, and no shadow-map or filter setting applies.
  bool renders_maps = true;
  std::vector<SettingSpec> (*settings)() = nullptr;  // its own settings, as read and listed
  // Fills its part of `options` from `settings`, `defaults` (a preset's)
  // where a setting is not given; sets options.technique (shadow_map hands
  // over to cascades when a preset or shadow.cascades asks for more than one).
  void (*read)(Settings& settings, const ShadowOptions& defaults, ShadowOptions& options) = nullptr;
  // For the image's raster.shadow metadata and program names.
  std::string (*describe)(const ShadowOptions&) = nullptr;
  // Its passes, after allocate_shadow_maps: timed, writing the frame's maps
  // or masks and what the lighting pass reads of them (Frame::extras).
  void (*render)(Frame&) = nullptr;
};

// Every registered technique, in registration order; the first is the default.
const std::vector<ShadowTechniqueType>& shadow_techniques();
// The technique named `name`, or nullptr.
const ShadowTechniqueType* find_shadow_technique(std::string_view name);
// For a technique without maps: InputError for any map technique's, filter's
// or moment map's setting given explicitly ("--set K contradicts --set
// shadow.technique=<technique>: <why>").
void refuse_map_settings(const Settings& settings, const std::string& technique, const std::string& why);

// The technique named `name`; it must be registered (a programming error otherwise).
const ShadowTechniqueType& shadow_technique(std::string_view name);

}  // namespace duo::raster
