// libFuzzer target: bytes as scene JSON through duo::parse_scene. Input that is
// not JSON is skipped (nlohmann::json's parser is not under test). The scene's
// source lies in an empty directory, so its relative mesh, glTF and image paths
// name nothing and the loader's own checks are what is fuzzed. InputError is
// the expected answer to a bad scene; anything else is a bug.
#include <cstddef>
#include <cstdint>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

const std::filesystem::path& scene_source() {
  static const std::filesystem::path source = [] {
    const std::filesystem::path empty = duo::fuzz::scratch_dir() / "empty";
    std::filesystem::create_directories(empty);
    return empty / "scene.json";
  }();
  return source;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  OIIO::attribute("threads", 1);  // an equirect environment reads an image
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json document = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (document.is_discarded()) return 0;
  try {
    duo::parse_scene(document, scene_source());
  } catch (const duo::InputError&) {
  }
  return 0;
}
