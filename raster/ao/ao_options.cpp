#include "raster/ao/ao_options.h"

#include <array>
#include <string_view>
#include <utility>

#include "common/util/error.h"
#include "raster/named_setting.h"

namespace duo::raster {
namespace {

constexpr std::array<std::pair<std::string_view, AoTechnique>, 4> kTechniques = {
    {{"none", AoTechnique::None}, {"baked", AoTechnique::Baked}, {"ssao", AoTechnique::Ssao}, {"gtao", AoTechnique::Gtao}}};

const SettingSpec kTechnique{.key = "ao.technique", .type = SettingSpec::Type::Name, .fallback = "none",
                             .names = setting_names(kTechniques),
                             .doc = "ambient occlusion: scales the ambient term, written to the ao channel"};

}  // namespace

SettingSpec AoOptions::technique_setting() { return kTechnique; }

std::string to_string(AoTechnique technique) { return setting_name(technique, kTechniques); }

AoOptions AoOptions::read(Settings& settings) {
  AoOptions o;
  o.technique = named_setting(settings, kTechnique, AoTechnique::None, kTechniques);
  if (o.technique == AoTechnique::Baked) o.baked = BakedAoOptions::read(settings);
  if (o.technique == AoTechnique::Ssao || o.technique == AoTechnique::Gtao)
    o.screen_space = ScreenSpaceAoOptions::read(settings, o.technique);
  return o;
}

std::string AoOptions::to_string() const {
  if (technique == AoTechnique::Baked) return baked.to_string();
  if (technique == AoTechnique::Ssao || technique == AoTechnique::Gtao) return screen_space.to_string();
  return raster::to_string(technique);
}

}  // namespace duo::raster
