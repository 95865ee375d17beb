#pragma once
// What an image's analysis needs to know about the scene it shows, carried in
// the image's metadata (EXR header attributes) so `compare` works from the two
// images alone: the camera (to rebuild each pixel's world position from depth),
// the lights (to know which pixels face a light) and each object's name and
// material (for masks by material).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/image/image.h"
#include "common/scene/scene.h"

namespace duo {

struct SceneDescription {
  Camera camera;
  std::vector<Light> lights;
  struct Object {
    std::string name, material;
  };
  std::map<std::uint32_t, Object> objects;  // by object id
};

// Writes metadata "camera", "lights", "objects" (JSON text).
void describe_scene(const Scene& scene, Image& image);

// The description from an image's metadata; nullopt when it has none (a plain
// RGB image). Throws InputError when the metadata is present but malformed.
std::optional<SceneDescription> read_scene_description(const Image& image);

}  // namespace duo
