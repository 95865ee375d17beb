#pragma once
// Renderer settings given with --set KEY=VALUE (e.g. shadow.resolution=4096).
// A technique reads each setting by name at the point of use, with its default
// beside the read; a key that no technique read is an error (likely a typo), as
// pbrt-v4's ParameterDictionary::ReportUnused does.
#include <map>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "common/util/error.h"

namespace duo {

class Settings {
 public:
  void set(const std::string& key, nlohmann::json value) { entries_[key] = {std::move(value), false}; }

  // A --set VALUE as JSON; text that does not parse as JSON is a string
  // (so shadow.bias=slope and shadow.resolution=4096 both read naturally).
  static nlohmann::json parse_value(const std::string& text) {
    nlohmann::json value = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    return value.is_discarded() ? nlohmann::json(text) : value;
  }
  bool contains(std::string_view key) const { return entries_.find(std::string(key)) != entries_.end(); }

  // The value of `key`, or `fallback` when it was not set. Throws InputError when the
  // value has the wrong type.
  template <class T>
  T get(std::string_view key, T fallback) {
    auto it = entries_.find(std::string(key));
    if (it == entries_.end()) return fallback;
    it->second.used = true;
    try {
      return it->second.value.get<T>();
    } catch (const nlohmann::json::exception&) {
      throw InputError("--set " + std::string(key) + ": wrong type (" + it->second.value.dump() + ")");
    }
  }

  // Throws InputError naming every key that was set but never read.
  void require_all_used() const {
    std::string unused;
    for (const auto& [key, entry] : entries_)
      if (!entry.used) unused += (unused.empty() ? "" : ", ") + key;
    if (!unused.empty()) throw InputError("--set: unknown setting(s): " + unused);
  }

 private:
  struct Entry {
    nlohmann::json value;
    bool used = false;
  };
  std::map<std::string, Entry, std::less<>> entries_;
};

}  // namespace duo
