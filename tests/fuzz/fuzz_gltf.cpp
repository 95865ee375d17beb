// libFuzzer target: bytes as a glTF file through duo::import_gltf, as a .glb
// when the input starts with 'g' (the binary container's magic is "glTF"), as
// a .gltf (JSON) otherwise. Buffers the file names by a relative URI resolve in
// the scratch directory, which holds nothing else. InputError is the expected
// answer to a bad file; anything else is a bug.
#include <cstddef>
#include <cstdint>

#include "common/scene/gltf_import.h"
#include "common/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool binary = size > 0 && data[0] == 'g';
  const std::filesystem::path file = duo::fuzz::write_input(binary ? "input.glb" : "input.gltf", data, size);
  try {
    duo::import_gltf(file);
  } catch (const duo::InputError&) {
  }
  return 0;
}
