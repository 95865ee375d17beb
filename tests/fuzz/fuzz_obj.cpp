// libFuzzer target: bytes as an .obj file through duo::load_obj. An InputError
// is the expected answer to a bad file; anything else (a crash, a sanitizer
// report, another exception) is a bug.
#include <cstddef>
#include <cstdint>

#include "common/scene/shapes.h"
#include "common/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = duo::fuzz::write_input("input.obj", data, size);
  try {
    duo::load_obj(file);
  } catch (const duo::InputError&) {
  }
  return 0;
}
