#pragma once
// --fail thresholds: "KEY>VALUE" or "KEY<VALUE", KEY a dotted path into
// compare.json (beauty.flip, shadow.sun.acne_rate). A threshold fails when its
// condition holds (+inf is a number: PSNR of identical images passes psnr<30),
// or when its key holds no number (null: not measurable). A key that is not
// in the comparison at all is a usage error (InputError, with the nearest key).
#include <string>

#include <nlohmann/json.hpp>

namespace duo {

struct Threshold {
  std::string key;
  char op = '>';  // '>' or '<'
  double value = 0.0;
  std::string text;  // as given, for messages

  static Threshold parse(const std::string& text);  // InputError when malformed
  // A message when it fails, "" when it passes; InputError for an unknown key.
  std::string check(const nlohmann::json& comparison) const;
};

}  // namespace duo
