// libFuzzer target: bytes as scene JSON through duo::parse_scene. Input that is
// not JSON is skipped (nlohmann::json's parser is not under test). The scene's
// source lies in a directory holding one valid file of each kind the scene
// format reads, copied from the seed corpora: mesh.obj, model.gltf, model.glb
// and sky.exr (the names tests/fuzz/corpus/scene/files.json uses), so a scene
// that names them reaches the code after the import (transforms, materials,
// the offset, the environment), and any other relative path names nothing.
// InputError is the expected answer to a bad scene; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <utility>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

const std::filesystem::path& scene_source() {
  static const std::filesystem::path source = [] {
    namespace fs = std::filesystem;
    const fs::path assets = duo::fuzz::scratch_dir() / "assets", corpus = DUO_FUZZ_CORPUS_DIR;
    fs::create_directories(assets);
    for (const auto& [from, to] : {std::pair{"obj/quad_normals_uv.obj", "mesh.obj"},
                                   std::pair{"gltf/quad_lights.gltf", "model.gltf"},
                                   std::pair{"gltf/quad_lights.glb", "model.glb"},
                                   std::pair{"image/gradient_half_piz.exr", "sky.exr"}})
      fs::copy_file(corpus / from, assets / to, fs::copy_options::overwrite_existing);
    return assets / "scene.json";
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
