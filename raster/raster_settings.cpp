#include "raster/raster_settings.h"

#include "raster/ao/ao_options.h"
#include "raster/ao/baked_ao_options.h"
#include "raster/ao/screen_space_ao.h"
#include "raster/camera_depth.h"
#include "raster/raster_renderer.h"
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
  groups.push_back({"ao.technique=baked", "ambient occlusion baked from depth maps over the sphere, per vertex or texel",
                    BakedAoOptions::settings()});
  groups.push_back({"ao.technique=ssao", "screen-space AO: hemisphere taps against the G-buffer's depth",
                    ScreenSpaceAoOptions::settings(AoTechnique::Ssao)});
  groups.push_back({"ao.technique=gtao", "ground-truth AO: horizon search along slices (Jimenez et al. 2016)",
                    ScreenSpaceAoOptions::settings(AoTechnique::Gtao)});
  groups.push_back({"reflection", "what mirrors reflect, and each technique's settings", ReflectionOptions::settings()});
  return groups;
}

}  // namespace duo::raster
