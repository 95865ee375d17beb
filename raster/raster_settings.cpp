#include "raster/raster_settings.h"

#include "raster/ao/ao_options.h"
#include "raster/ao/ao_technique.h"
#include "raster/camera_depth.h"
#include "raster/raster_renderer.h"
#include "raster/ibl/ibl_options.h"
#include "raster/reflection/reflection_options.h"
#include "raster/shadow/filters/shadow_filter.h"
#include "raster/shadow/shadow_options.h"
#include "raster/shadow/vsm_options.h"
#include "raster/supersampling_options.h"

namespace duo::raster {

std::vector<SettingGroup> setting_groups() {
  std::vector<SettingSpec> frame = SupersamplingOptions::settings();
  for (const SettingSpec& s : frame_settings()) frame.push_back(s);
  for (const SettingSpec& s : CameraDepth::settings()) frame.push_back(s);
  std::vector<SettingGroup> groups = {{"raster", "every raster frame", frame}};
  for (SettingGroup& g : ShadowOptions::setting_groups()) groups.push_back(std::move(g));
  std::string moment_filters;
  for (const ShadowFilterType& f : shadow_filters()) {
    SettingGroup g{"shadow.filter=" + f.name, f.summary, {}};
    for (const FilterSetting& s : f.settings) g.settings.push_back(s.spec);
    groups.push_back(std::move(g));
    if (f.moments()) moment_filters += (moment_filters.empty() ? "" : ", ") + f.name;
  }
  groups.push_back({"moment maps", "the moment filters' maps (" + moment_filters + "), each reading what it says",
                    moment_map_settings()});
  groups.push_back({"ao", "ambient occlusion", {AoOptions::technique_setting()}});
  for (const AoTechniqueType& t : ao_techniques()) groups.push_back({"ao.technique=" + t.name, t.summary, t.settings()});
  groups.push_back({"reflection", "what mirrors reflect, and each technique's settings", ReflectionOptions::settings()});
  groups.push_back({"ibl", "image-based lighting of metallic-roughness surfaces", {IblOptions::technique_setting()}});
  for (const IblTechniqueType& t : ibl_techniques())
    if (!t.settings().empty()) groups.push_back({"ibl.technique=" + t.name, t.summary, t.settings()});
  return groups;
}

}  // namespace duo::raster
