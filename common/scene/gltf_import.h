#pragma once
// glTF 2.0 import (.gltf or .glb, read by tinygltf), for the scene format's
// `gltf` shape. What a duorender scene can hold is taken, the rest ignored:
//   - every triangle primitive of the default scene's node tree (or of every
//     root node when the file names no scene), node transforms baked into
//     world positions and normals (normals by the inverse transpose; a
//     primitive without normals gets its faces' normals);
//   - its material's pbrMetallicRoughness.baseColorFactor as a diffuse albedo
//     (clamped to [0, 1]), or its emissiveFactor as an emitter when that is
//     non-zero; a primitive without a material is diffuse white, glTF's default;
//   - KHR_lights_punctual lights at their nodes: point and spot intensity
//     (candela) as W/sr, directional intensity (lux) as irradiance, both times
//     colour; spot cone angles in radians to degrees; the light shines down
//     its node's −Z.
// Textures, metallic-roughness, cameras, skins, morph targets and animation
// are not read: images are not decoded. The files the glTF names (buffers,
// images) are read only when regular, within DUO_MAX_MEMORY_MIB all together
// (regular_file.h), and DUO_MAX_TRIANGLES is checked from the accessor counts
// before a primitive is read. Errors are InputError naming the file.
#include <filesystem>
#include <vector>

#include "common/scene/light.h"
#include "common/scene/material.h"
#include "common/scene/mesh.h"

namespace duo {

struct GltfImport {
  std::vector<TriangleMesh> meshes;  // TriangleMesh::material indexes `materials`
  std::vector<Material> materials;   // one per glTF material used, named as in the file (or material<i>)
  std::vector<Light> lights;         // named as in the file (or light<i>)
};

GltfImport import_gltf(const std::filesystem::path& file);

}  // namespace duo
