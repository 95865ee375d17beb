#include "common/util/setting_spec.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/util/error.h"

namespace duo {
namespace {

// Whole numbers in full (4294967295, not 4.29497e+09), others as iostreams print them.
std::string number(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  std::ostringstream s;
  s << v;
  return s.str();
}

bool in_range(const SettingSpec& spec, double v) {
  const bool above = spec.lo_open ? v > spec.lo : v >= spec.lo;
  const bool below = spec.hi_open ? v < spec.hi : v <= spec.hi;
  return !std::isnan(v) && above && below;  // ±∞ only where a range is open-ended and closed there
}

std::string range_text(const SettingSpec& spec) {
  const bool lo = std::isfinite(spec.lo), hi = std::isfinite(spec.hi);
  if (spec.type == SettingSpec::Type::Integer && lo && hi)
    return "from " + number(spec.lo) + " to " + number(spec.hi) + (spec.odd ? ", odd" : "");
  std::string s;
  if (lo) s += std::string(spec.lo_open ? "> " : "≥ ") + number(spec.lo);
  if (lo && hi) s += " and ";
  if (hi) s += std::string(spec.hi_open ? "< " : "≤ ") + number(spec.hi);
  return s;
}

std::string spaced(const std::string& s) { return s.empty() ? s : " " + s; }

}  // namespace

std::string accepted_range(const SettingSpec& spec) {
  if (spec.type == SettingSpec::Type::Name) return accepted_values(spec);
  const std::string r = range_text(spec);
  return r.empty() ? accepted_values(spec) : r;
}

std::string accepted_values(const SettingSpec& spec) {
  switch (spec.type) {
    case SettingSpec::Type::Integer: return "a whole number" + spaced(range_text(spec));
    case SettingSpec::Type::Real: return "a number" + spaced(range_text(spec));
    case SettingSpec::Type::Flag: return "true or false";
    case SettingSpec::Type::Reals: return "a list of " + std::to_string(spec.count) + " numbers" + spaced(range_text(spec));
    case SettingSpec::Type::Text: return spec.accepts.empty() ? "a string" : spec.accepts;
    case SettingSpec::Type::Custom: return spec.accepts;
    case SettingSpec::Type::Name: break;
  }
  std::string s;
  for (const std::string& n : spec.names) s += (s.empty() ? "" : ", ") + n;
  return "one of " + s;
}

std::string setting_fault(const SettingSpec& spec, const nlohmann::json& value) {
  // Two faults, one format: a value of the wrong kind "expected" what is
  // accepted; a value of the right kind out of range "must be" in it.
  bool kind = false, range = false;
  switch (spec.type) {
    case SettingSpec::Type::Integer:
      kind = value.is_number() && value.get<double>() == std::floor(value.get<double>());
      range = kind && in_range(spec, value.get<double>()) && (!spec.odd || std::fmod(value.get<double>(), 2.0) != 0.0);
      break;
    case SettingSpec::Type::Real:
      kind = value.is_number();
      range = kind && in_range(spec, value.get<double>());
      break;
    case SettingSpec::Type::Flag: kind = range = value.is_boolean(); break;
    case SettingSpec::Type::Text: kind = range = value.is_string(); break;
    case SettingSpec::Type::Custom: kind = range = true; break;  // the reader checks it
    case SettingSpec::Type::Name:
      kind = value.is_string();
      range = kind && std::find(spec.names.begin(), spec.names.end(), value.get<std::string>()) != spec.names.end();
      break;
    case SettingSpec::Type::Reals:
      kind = range = value.is_array() && int(value.size()) == spec.count;
      for (std::size_t i = 0; kind && i < value.size(); ++i)
        kind = range = value[i].is_number() && in_range(spec, value[i].get<double>());
      break;
  }
  if (range) return "";
  const std::string unit = spec.unit.empty() ? "" : " (" + spec.unit + ")";
  return (kind ? "must be " + accepted_range(spec) : "expected " + accepted_values(spec)) + unit;
}

nlohmann::json read_setting(Settings& settings, const SettingSpec& spec, const nlohmann::json& fallback) {
  nlohmann::json value = settings.get<nlohmann::json>(spec.key, fallback.is_null() ? spec.fallback : fallback);
  const std::string fault = setting_fault(spec, value);
  if (fault.empty()) return value;
  const std::string shown = value.is_string() ? value.get<std::string>() : value.dump();
  throw InputError("--set " + spec.key + "=" + shown + ": " + fault);
}

std::string describe(const SettingSpec& spec) {
  const nlohmann::json& d = spec.fallback;
  std::string fallback = d.is_string() ? (d.get<std::string>().empty() ? "\"\"" : d.get<std::string>()) : d.dump();
  if (d.is_number()) {
    const double v = d.get<double>();
    fallback = std::isfinite(v) ? number(v) : v > 0 ? "∞" : "−∞";
  }
  // A file's field may be required, or optional without a default (its doc says what absence means).
  std::string line = spec.key + "  " + accepted_values(spec) +
                     (spec.required ? ", required" : d.is_null() ? "" : ", default " + fallback);
  if (!spec.unit.empty()) line += " (" + spec.unit + ")";
  return line + "\n    " + spec.doc + "\n";
}

}  // namespace duo
