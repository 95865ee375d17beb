#pragma once
// The scene file's shapes that bring their own content (scenes/README.md):
// a `gltf` shape's meshes, materials, lights and cameras
// (common/scene/gltf_import.h), and a `mesh` shape's OBJ materials when it
// names none (common/scene/obj_materials.h). Each imported part is an object
// of its own; what a file holds but the scene cannot render is a warning.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/gltf_import.h"
#include "common/scene/json_reader.h"
#include "common/scene/scene.h"
#include "common/scene/scene_loader.h"

namespace duo {

// The scene format's light and transform readers (scene_json.cpp), shared with the imports.
Light parse_light(JsonObject o);
glm::mat4 parse_transform(JsonObject o);

// The --set overrides of lights the scene file does not hold, each marked once a light takes it.
struct LightOverrides {
  std::vector<SceneOverride> list;
  std::vector<bool> taken;
};

// `name`'s parts, materials, lights (with their overrides) and cameras added to `scene`;
// its materials are added to `material_index` for later shapes.
void add_gltf_shape(Scene& scene, JsonObject& o, const std::string& name, const std::filesystem::path& scene_dir,
                    std::map<std::string, std::uint32_t>& material_index, std::vector<GltfCamera>& cameras,
                    LightOverrides& light_overrides);
void add_obj_with_materials(Scene& scene, JsonObject& o, const std::string& name,
                            const std::filesystem::path& scene_dir,
                            std::map<std::string, std::uint32_t>& material_index);
// The camera when the scene file has none of its own, or names a glTF one.
Camera scene_camera(JsonObject& root, const std::vector<GltfCamera>& cameras);

}  // namespace duo
