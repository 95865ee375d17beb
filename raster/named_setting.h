#pragma once
// A setting that takes one of a fixed list of names (shadow.filter=pcss,
// ao.technique=gtao, …): the raster options read them all this way, so every
// bad name gets the same message listing the choices.
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "common/util/error.h"
#include "common/util/setting_spec.h"
#include "common/util/settings.h"

namespace duo::raster {

// `names`: a range of (name, value) pairs. Returns the value named by `key`,
// or `fallback` when the key is absent; throws InputError naming the key and
// listing the names otherwise.
template <class Enum, class Names>
Enum named_setting(Settings& settings, std::string_view key, Enum fallback, const Names& names) {
  std::string current;
  for (const auto& [name, value] : names)
    if (value == fallback) current = name;
  const std::string text = settings.get<std::string>(key, current);
  std::string choices;
  for (const auto& [name, value] : names) {
    if (name == text) return value;
    choices += (choices.empty() ? "" : ", ") + std::string(name);
  }
  throw InputError("--set " + std::string(key) + "=" + text + ": must be one of " + choices);
}

// The names of a table of (name, value) pairs, for a SettingSpec's choices.
template <class Names>
std::vector<std::string> setting_names(const Names& names) {
  std::vector<std::string> out;
  out.reserve(std::size(names));
  for (const auto& [name, value] : names) out.emplace_back(name);
  return out;
}

// The value `spec` (a Name declaration whose choices are `names`') names in
// `settings`, `fallback` when absent: read_setting's checks and message.
template <class Enum, class Names>
Enum named_setting(Settings& settings, const SettingSpec& spec, Enum fallback, const Names& names) {
  std::string current;
  for (const auto& [name, value] : names)
    if (value == fallback) current = name;
  const std::string text = read_setting(settings, spec, current).template get<std::string>();
  for (const auto& [name, value] : names)
    if (name == text) return value;
  return fallback;
}

// The name of `value` in `names` ("?" if it has none).
template <class Enum, class Names>
std::string setting_name(Enum value, const Names& names) {
  for (const auto& [name, v] : names)
    if (v == value) return std::string(name);
  return "?";
}

}  // namespace duo::raster
