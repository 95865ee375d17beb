#pragma once
// An ambient-occlusion technique (ao.technique=<name>): what it is, the
// settings it reads into AoOptions, and the frame-graph passes it adds, which
// write "ambient_occlusion": one R32F texture at the G-buffer's size
// (raster/frame_passes.h). Each is one file in this folder, registered by one
// line in ao_techniques.cpp; ao.technique=none is the absence of one.
#include <string>
#include <string_view>
#include <vector>

#include "common/util/setting_spec.h"
#include "common/util/settings.h"

namespace duo::raster {

struct AoOptions;
struct Frame;
class FrameGraph;

struct AoTechniqueType {
  std::string name = {};     // ao.technique=<name>
  std::string summary = {};  // one line: what it does, its source
  std::vector<SettingSpec> (*settings)() = nullptr;    // what read checks values against
  void (*read)(Settings&, AoOptions&) = nullptr;       // fills its part of the options
  std::string (*describe)(const AoOptions&) = nullptr;  // for the image's raster.ao metadata
  void (*add_passes)(FrameGraph&, Frame&) = nullptr;
};

// Every registered technique, in registration order (ao_techniques.cpp).
const std::vector<AoTechniqueType>& ao_techniques();
// The technique named `name`, or nullptr.
const AoTechniqueType* find_ao_technique(std::string_view name);

}  // namespace duo::raster
