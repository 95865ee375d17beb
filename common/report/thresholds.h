#pragma once
// --fail thresholds: "KEY>VALUE" or "KEY<VALUE", KEY a dotted path into
// compare.json (beauty.flip, shadow.sun.acne_rate). A threshold fails when its
// condition holds, or when the key does not name a number in the JSON.
#include <string>

#include <nlohmann/json.hpp>

namespace duo {

struct Threshold {
  std::string key;
  char op = '>';  // '>' or '<'
  double value = 0.0;

  static Threshold parse(const std::string& text);  // InputError when malformed
  // A message when it fails, "" when it passes.
  std::string check(const nlohmann::json& comparison) const;
};

}  // namespace duo
