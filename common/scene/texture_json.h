#pragma once
// A material's texture map in the scene format:
//   "base_color_map": "checker.png"   (the file, relative to the scene; PNG or JPEG)
// or in full, with glTF's sampler and KHR_texture_transform:
//   "base_color_map": {"file": "checker.png",
//                      "wrap": "repeat" | "clamp" | "mirror"   (both axes; default repeat),
//                      "filter": "linear" | "nearest"          (magnification and within a level; default linear),
//                      "mipmaps": "linear" | "nearest" | "none" (between levels; default linear),
//                      "transform": {"offset": [u, v], "rotation": radians, "scale": [su, sv]},
//                      "scale": number}                         (normal_map: x, y scale; occlusion_map: strength)
#include <filesystem>

#include "common/scene/json_reader.h"
#include "common/scene/texture.h"

namespace duo {

// The map under `key` of material object `o`, none when the key is absent.
TextureMap parse_texture_map(JsonObject& o, const std::string& key, const std::filesystem::path& scene_dir,
                             TextureFiles& files);

}  // namespace duo
