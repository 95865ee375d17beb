#include "common/report/thresholds.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "common/util/error.h"
#include "common/util/nearest_name.h"

namespace duo {

Threshold Threshold::parse(const std::string& text) {
  const auto at = text.find_first_of("<>");
  Threshold t;
  if (at == std::string::npos || at == 0 || at + 1 == text.size())
    throw InputError("--fail " + text + ": expected METRIC>VALUE or METRIC<VALUE (e.g. beauty.flip>0.05)");
  t.text = text;
  t.key = text.substr(0, at);
  t.op = text[at];
  try {
    std::size_t used = 0;
    t.value = std::stod(text.substr(at + 1), &used);
    if (used != text.size() - at - 1 || !std::isfinite(t.value)) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InputError("--fail " + text + ": '" + text.substr(at + 1) + "' is not a number");
  }
  return t;
}

namespace {

// Every dotted path to a number in `node`: the keys a threshold may name.
void number_keys(const nlohmann::json& node, const std::string& prefix, std::vector<std::string>& out) {
  if (node.is_object()) {
    for (const auto& [k, v] : node.items()) number_keys(v, prefix.empty() ? k : prefix + "." + k, out);
  } else if (node.is_number() || node.is_null()) {
    out.push_back(prefix);
  }
}

}  // namespace

std::string Threshold::check(const nlohmann::json& comparison) const {
  const nlohmann::json* node = &comparison;
  std::istringstream parts(key);
  for (std::string part; std::getline(parts, part, '.');) {
    if (!node->is_object() || !node->contains(part)) {
      // A misspelt key is a usage error (exit 2), not a failed threshold (exit 1).
      std::vector<std::string> keys;
      number_keys(comparison, "", keys);
      throw InputError("--fail " + text + ": " + key +
                       " is not in this comparison" + did_you_mean(key, keys));
    }
    node = &(*node)[part];
  }
  if (!node->is_number()) return "FAIL: " + key + " is not a number here";
  const double v = node->get<double>();
  const bool fails = op == '>' ? v > value : v < value;
  if (!fails) return "";
  std::ostringstream m;
  m << "FAIL: " << key << " = " << v << " " << op << " " << value;
  return m.str();
}

}  // namespace duo
