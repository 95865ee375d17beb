// libFuzzer target: bytes as an image file through duo::read_image, as a .png
// when the input starts with 0x89 (PNG's signature), as an .exr otherwise
// (read_image turns off OpenImageIO's fallback to its other readers, so only
// those two are reached). read_image maps every OpenImageIO failure to
// InputError; anything else is a bug.
#include <cstdlib>
#include <cstddef>
#include <cstdint>

#include <OpenImageIO/imageio.h>

#include "common/image/image_io.h"
#include "common/util/error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // The project's own memory cap, below libFuzzer's -rss_limit_mb=2048: a header
  // declaring a huge image must be refused by read_image, not exhaust memory.
  ::setenv("DUO_MAX_MEMORY_MIB", "1024", 1);
  // One thread: the fuzzer's CPU budget and reproducible runs.
  OIIO::attribute("threads", 1);
  OIIO::attribute("exr_threads", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool png = size > 0 && data[0] == 0x89;
  const std::filesystem::path file = duo::fuzz::write_input(png ? "input.png" : "input.exr", data, size);
  try {
    duo::read_image(file);
  } catch (const duo::InputError&) {
  }
  return 0;
}
