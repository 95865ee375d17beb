#include "common/util/frame_range.h"

#include <cctype>
#include <cstdio>
#include <stdexcept>

#include "common/util/error.h"

namespace duo {

std::pair<int, int> frame_range(const std::string& text, int count) {
  const auto number = [&](const std::string& s) {
    std::size_t used = 0;
    int v = -1;
    try {
      v = std::stoi(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size() || s.empty() || v < 0)
      throw InputError("--frames " + text + ": expected all, N or A..B (whole numbers >= 0)");
    return v;
  };
  if (text == "all") return {0, count - 1};
  const auto dots = text.find("..");
  const int first = number(text.substr(0, dots)), last = dots == std::string::npos ? first : number(text.substr(dots + 2));
  if (first > last || last >= count)
    throw InputError("--frames " + text + ": the sequence has frames 0.." + std::to_string(count - 1));
  return {first, last};
}

std::string frame_path(const std::string& pattern, int frame) {
  const auto percent = pattern.find('%');
  std::size_t end = percent == std::string::npos ? percent : percent + 1;
  while (end != std::string::npos && end < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[end]))) ++end;
  if (percent == std::string::npos || end >= pattern.size() || pattern[end] != 'd' ||
      pattern.find('%', end) != std::string::npos || end - percent > 4)
    throw InputError(pattern + ": with --frames a file is named by a pattern with one %d or %04d (the frame number)");
  const std::string spec = pattern.substr(percent, end + 1 - percent);
  char number[32];
  std::snprintf(number, sizeof number, spec.c_str(), frame);
  return pattern.substr(0, percent) + number + pattern.substr(end + 1);
}

}  // namespace duo
