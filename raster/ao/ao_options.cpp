#include "raster/ao/ao_options.h"

#include <array>
#include <string_view>
#include <utility>

#include "common/util/error.h"
#include "raster/named_setting.h"

namespace duo::raster {
namespace {

}  // namespace

SettingSpec AoOptions::technique_setting() {
  SettingSpec spec{.key = "ao.technique", .type = SettingSpec::Type::Name, .fallback = "none", .names = {"none"},
                   .doc = "ambient occlusion: scales the ambient term, written to the ao channel"};
  for (const AoTechniqueType& t : ao_techniques()) spec.names.push_back(t.name);
  return spec;
}

AoOptions AoOptions::read(Settings& settings) {
  AoOptions o;
  o.technique = find_ao_technique(read_setting(settings, technique_setting()).get<std::string>());
  if (o.technique) o.technique->read(settings, o);
  return o;
}

std::string AoOptions::to_string() const {
  return technique ? technique->describe(*this) : "none";
}

}  // namespace duo::raster
