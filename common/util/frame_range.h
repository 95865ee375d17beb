#pragma once
// The frames of an animation named on a command line or in a suite: --frames all|N|A..B, and
// outputs (or inputs) named by a printf pattern with the frame number.
#include <string>
#include <utility>

namespace duo {

// --frames: "all", "N" or "A..B" (inclusive) of a sequence of `count` frames.
// Throws InputError naming the text for anything else or a frame past the last.
std::pair<int, int> frame_range(const std::string& text, int count);

// A pattern's path for `frame`: its one %d, %Nd or %0Nd replaced (printf's
// rule); InputError for a pattern with none, two, or another %.
std::string frame_path(const std::string& pattern, int frame);

}  // namespace duo
