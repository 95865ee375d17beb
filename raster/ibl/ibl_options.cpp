#include "raster/ibl/ibl_options.h"

namespace duo::raster {

SettingSpec IblOptions::technique_setting() {
  SettingSpec spec{.key = "ibl.technique", .type = SettingSpec::Type::Name, .fallback = ibl_techniques().front().name,
                   .doc = "how the ambient term lights metallic-roughness surfaces from the environment"};
  for (const IblTechniqueType& t : ibl_techniques()) spec.names.push_back(t.name);
  return spec;
}

IblOptions IblOptions::read(Settings& settings) {
  IblOptions o;
  o.technique = find_ibl_technique(read_setting(settings, technique_setting()).get<std::string>());
  o.technique->read(settings, o);
  return o;
}

std::string IblOptions::to_string() const { return technique->describe(*this); }

}  // namespace duo::raster
