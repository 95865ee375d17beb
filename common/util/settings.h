#pragma once
// Renderer settings given with --set KEY=VALUE (e.g. shadow.resolution=4096).
// A technique reads each setting by name at the point of use, with its default
// beside the read; a key that no technique read is an error (likely a typo), as
// pbrt-v4's ParameterDictionary::ReportUnused does.
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/util/error.h"
#include "common/util/nearest_name.h"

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
  // value has the wrong type; an integer setting takes only a whole number in
  // its type's range (nlohmann would turn 1.5 into 1 and 1e30 into garbage).
  template <class T>
  T get(std::string_view key, T fallback) {
    auto it = entries_.find(std::string(key));
    if (it == entries_.end()) {
      queried_.insert(std::string(key));
      return fallback;
    }
    it->second.used = true;
    const nlohmann::json& v = it->second.value;
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      const double d = v.is_number() ? v.get<double>() : NAN;
      if (!v.is_number() || d != std::floor(d))
        throw InputError("--set " + std::string(key) + "=" + v.dump() + ": expected a whole number");
      // max() + 1 as a double is exact (a power of two), so d below it converts safely.
      if (!(d >= double(std::numeric_limits<T>::lowest()) && d < double(std::numeric_limits<T>::max()) + 1.0))
        throw InputError("--set " + std::string(key) + "=" + v.dump() + ": out of range");
      return v.is_number_float() ? T(d) : v.get<T>();
    }
    try {
      return v.get<T>();
    } catch (const nlohmann::json::exception&) {
      throw InputError("--set " + std::string(key) + ": wrong type (" + v.dump() + ")");
    }
  }

  // Throws InputError naming every key that was set but never read, with the
  // nearest name that a technique did ask for (a typo of a setting in use).
  void require_all_used() const {
    std::string unused;
    const std::vector<std::string> in_use(queried_.begin(), queried_.end());
    for (const auto& [key, entry] : entries_)
      if (!entry.used) unused += (unused.empty() ? "" : ", ") + key + did_you_mean(key, in_use);
    if (!unused.empty()) throw InputError("--set: unknown setting(s): " + unused);
  }

  // The keys read without being set: the names the readers asked for.
  const std::set<std::string>& asked() const { return queried_; }

 private:
  struct Entry {
    nlohmann::json value;
    bool used = false;
  };
  std::map<std::string, Entry, std::less<>> entries_;
  std::set<std::string> queried_;  // keys read but not set: the names in use, for suggestions
};

}  // namespace duo
