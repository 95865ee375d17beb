#pragma once
// A setting declared once: its key, type, default, range, unit and one line
// of documentation. read_setting checks a value against it with one message
// format, and `duorender settings` lists it from the same declaration, so the
// listing cannot drift from what the parser accepts (the idea of pbrt-v4's
// ParameterDictionary: typed reads, one place for errors).
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/util/settings.h"

namespace duo {

struct SettingSpec {
  // Text: any string; Custom: any JSON value. For both the reader parses the
  // value further, and `accepts` says what it takes.
  enum class Type { Integer, Real, Flag, Name, Reals, Text, Custom };
  std::string key = {};            // "shadow.pcf_size"
  Type type = Type::Real;
  nlohmann::json fallback = {};    // the default
  // Integer, Real and each number of Reals: the range, each end closed unless said open.
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool odd = false;                // Integer: odd values only
  std::vector<std::string> names = {};  // Name: the choices
  int count = 0;                   // Reals: how many numbers
  std::string accepts = {};        // Text, Custom: what the reader takes, for listings
  std::string unit = {};           // "texels", "" for none
  std::string doc = {};            // one line
  bool required = false;           // a file's field that must be given (JsonObject::setting); no default
};

// Settings as listings group them: a technique or integrator, what it is,
// and the settings it reads.
struct SettingGroup {
  std::string title;    // "shadow.filter=pcf", "pathtrace"
  std::string summary;  // one line
  std::vector<SettingSpec> settings;
};

// The value of `spec` in `settings`, or `fallback` (the spec's own default
// when null) when absent. Throws InputError "--set KEY=VALUE: expected
// <accepted_values> (unit)" for a value of the wrong kind, "…: must be
// <accepted_range> (unit)" for one out of range.
nlohmann::json read_setting(Settings& settings, const SettingSpec& spec, const nlohmann::json& fallback = {});
// What is wrong with `value` for `spec`: "" when it is accepted, else the
// fault as read_setting words it after the key ("must be from 1 to 100").
// Files name the place their own way (JsonObject::setting).
std::string setting_fault(const SettingSpec& spec, const nlohmann::json& value);

// "a whole number from 1 to 9, odd", "a number > 0 and ≤ 64", "one of hard, pcf": what read_setting accepts.
std::string accepted_values(const SettingSpec& spec);
// The range alone: "from 1 to 9, odd", "> 0 and ≤ 64", "one of hard, pcf".
std::string accepted_range(const SettingSpec& spec);

// One line per setting for `duorender settings`: key, type and range, default, unit, doc.
std::string describe(const SettingSpec& spec);

}  // namespace duo
