#pragma once
// glTF 2.0 import (.gltf or .glb, read by tinygltf), for the scene format's
// `gltf` shape. What a duorender scene can hold is taken:
//   - every triangle primitive of the default scene's node tree (or of every
//     root node when the file names no scene), one mesh each, named after its
//     node (or node<i>), node transforms baked into world positions and
//     normals (normals by the inverse transpose; a primitive without normals
//     gets its faces' normals);
//   - its material as metallic-roughness (base colour, metallic and roughness
//     factors clamped to [0, 1]; a primitive without one takes glTF's default,
//     white, metallic 1, roughness 1) with its base-colour, metallic-roughness,
//     normal and occlusion textures on TEXCOORD_0 (each with its sampler and
//     KHR_texture_transform, TANGENT kept where the file has it, images
//     decoded once each), or its emissiveFactor times
//     KHR_materials_emissive_strength as an emitter when that is non-zero,
//     with its emissive texture;
//   - KHR_lights_punctual lights at their nodes, from the photometric units
//     the extension defines to radiometric ones at 683 lm/W (the luminous
//     efficacy of 555 nm light, as Blender's importer converts): point and
//     spot intensity (cd) to W/sr, directional illuminance (lux) to W/m²,
//     both times colour; spot cone angles in radians to degrees; a light
//     shines down its node's −Z;
//   - perspective cameras at their nodes (looking down −Z, +Y up; yfov to
//     degrees, aspectRatio kept).
// What is present but not modelled (textures on other
// texture coordinate sets, orthographic cameras, skins, morph targets,
// animation, vertex colours, alpha, points and lines, other extensions) is
// listed in `unmodelled`, once each, for a warning. The files the glTF
// names (buffers, images) are read only when regular, within
// DUO_MAX_MEMORY_MIB all together (regular_file.h), and DUO_MAX_TRIANGLES is
// checked from the accessor counts before a primitive is read. Errors are
// InputError naming the file.
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/light.h"
#include "common/scene/material.h"
#include "common/scene/mesh.h"

namespace duo {

// A perspective camera of the file, in the file's world frame.
struct GltfCamera {
  std::string name;          // the camera's (or camera<i>)
  glm::vec3 position{0.0f}, forward{0.0f, 0.0f, -1.0f}, up{0.0f, 1.0f, 0.0f};  // forward and up unit
  float vfov_deg = 0.0f;
  float aspect = 0.0f;       // width / height; 0 when the file gives none
};

struct GltfImport {
  // One per triangle primitive, named after its node (node<i> when it has
  // none), with the primitive's index after a dot when the node's mesh has
  // more than one; TriangleMesh::material indexes `materials`.
  std::vector<TriangleMesh> meshes;
  std::vector<Material> materials;   // one per glTF material used, named as in the file (or material<i>)
  std::vector<Light> lights;         // named as in the file (or light<i>)
  std::vector<GltfCamera> cameras;   // at the nodes that carry one, in node order
  std::vector<std::string> unmodelled;  // "textures on TEXCOORD_1 (3)", "animations (1)": present, not rendered
};

GltfImport import_gltf(const std::filesystem::path& file);

}  // namespace duo
