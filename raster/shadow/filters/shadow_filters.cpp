#include "raster/shadow/filters/shadow_filter.h"

#include <stdexcept>

#include "raster/gl/program.h"
#include "raster/registry.h"

namespace duo::raster {

// The registration: one line per filter, each defined in <name>.cpp, in the
// order messages and `duorender settings` list them.
#define DUO_SHADOW_FILTERS(X) \
  X(hard)                     \
  X(pcf)                      \
  X(poisson)                  \
  X(pcss)                     \
  X(vsm)                      \
  X(evsm)                     \
  X(msm)

#define DUO_DECLARE(name) ShadowFilterType name##_filter();
DUO_SHADOW_FILTERS(DUO_DECLARE)
#undef DUO_DECLARE

const std::vector<ShadowFilterType>& shadow_filters() {
#define DUO_ENTRY(name) name##_filter(),
  static const std::vector<ShadowFilterType> filters = {DUO_SHADOW_FILTERS(DUO_ENTRY)};
#undef DUO_ENTRY
  return filters;
}

const ShadowFilterType* find_shadow_filter(std::string_view name) {
  return find_named(shadow_filters(), name);
}

const ShadowFilterType& shadow_filter(std::string_view name) {
  const ShadowFilterType* f = find_shadow_filter(name);
  if (!f) throw std::logic_error("no shadow filter '" + std::string(name) + "' is registered");
  return *f;
}

std::string filters_reading(std::string_view key) {
  std::string names;
  for (const ShadowFilterType& f : shadow_filters()) {
    bool reads = false;
    for (const FilterSetting& s : f.settings) reads = reads || s.spec.key == key;
    for (const std::string& s : f.moment_settings) reads = reads || s == key;
    if (reads) names += (names.empty() ? "" : " or ") + f.name;
  }
  return names;
}

const nlohmann::json& FilterValues::at(std::string_view key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw std::out_of_range("shadow filter value '" + std::string(key) + "' was not read");
  return it->second;
}

void ShadowFilterType::set_uniforms(const gl::Program& program, const FilterValues& values) const {
  for (const FilterSetting& s : settings) {
    if (s.uniform.empty()) continue;
    if (s.spec.type == SettingSpec::Type::Integer)
      program.set(s.uniform.c_str(), values.integer(s.spec.key));
    else
      program.set(s.uniform.c_str(), float(values.number(s.spec.key)));
  }
}

}  // namespace duo::raster
