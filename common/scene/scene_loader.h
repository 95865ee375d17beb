#pragma once
// Loading a duorender-scene JSON file ("format": "duorender-scene", "version": 1)
// into the flattened Scene. See scenes/README.md for the format.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/scene/scene.h"

namespace duo {

// One --set KEY=VALUE override of a scene value, by JSON path with dots; lights
// and shapes are addressed by name (lights.sun.direction) or by index.
struct SceneOverride {
  std::string key;
  std::string value;  // JSON text; anything that does not parse as JSON is a string
};

// Top-level scene keys --set may address; any other first segment is a renderer setting.
bool is_scene_key(const std::string& key);

// Applies overrides to the raw JSON document. Throws InputError for a path that
// does not exist in the document and is not a known field. Returns those that
// address a light by a name the document does not hold (lights.NAME.…): a
// glTF shape's light, which parse_scene overrides once it is imported.
[[nodiscard]] std::vector<SceneOverride> apply_overrides(nlohmann::json& document,
                                                         const std::vector<SceneOverride>& overrides);
// The light an override addresses by name (lights.NAME.…), "" for any other key.
std::string overridden_light(const SceneOverride& o);

// Validates and flattens a scene document. Throws InputError naming `source`, the
// JSON path and what is wrong: bad type, unknown key, missing field, non-finite
// number, non-positive size, unknown material, unreadable OBJ. Relative mesh paths
// resolve against source's directory.
// `light_overrides`: apply_overrides' deferred ones, applied to the glTF
// shapes' lights as they are imported; one no light takes is an InputError.
Scene parse_scene(const nlohmann::json& document, const std::filesystem::path& source,
                  const std::vector<SceneOverride>& light_overrides = {});

// Reads, overrides and parses a scene file. A .gltf or .glb file is a scene
// of its own: one gltf shape named after the file's stem, with the file's
// camera, lights and materials (and the default black environment: --set
// environment.… gives it one). `frame` ≥ 0: the scene posed by its
// animation's tracks at that frame (common/scene/animation.h; a scene
// without animation has the one frame 0), the overrides applied after them;
// past frame 0, with frame 0 as its bake_pose (scene.h).
Scene load_scene(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides = {},
                 int frame = -1);
// How many frames the scene file's animation has (1 without one).
int scene_frame_count(const std::filesystem::path& path);
// Its animation's frame rate (frames/s); 0 without one.
double scene_frame_rate(const std::filesystem::path& path);

}  // namespace duo
