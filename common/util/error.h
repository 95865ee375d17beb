#pragma once
// The two kinds of failure a duorender command reports, each with its exit code.
#include <stdexcept>
#include <string>

namespace duo {

// Bad input or usage: a malformed scene, a missing file, an absurd value.
// The message names the file and the place (a JSON path such as /lights/2/direction).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
  static constexpr int exit_code = 2;
};

// Two images that cannot be compared because their sizes differ; exit code 3,
// as idiff reports a size mismatch.
struct SizeMismatchError : InputError {
  using InputError::InputError;
  static constexpr int exit_code = 3;
};

// The input was fine but the machine could not do the work (no GL context, an
// Embree device error, a failed write).
struct RuntimeFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
  static constexpr int exit_code = 3;
};

}  // namespace duo
