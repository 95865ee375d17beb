#pragma once
// The content hash of a flattened scene: everything a backend reads from it
// (meshes, materials, lights, camera, environment with its map's pixels), so
// editing the scene file, a mesh it loads or an override changes it, and
// renaming or reformatting the file does not.
#include <string>

#include "common/scene/scene.h"

namespace duo::suite {

std::string scene_hash(const Scene& scene);

}  // namespace duo::suite
