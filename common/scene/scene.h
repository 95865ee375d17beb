#pragma once
// The flattened scene both backends consume: one camera, lights, materials, and
// every shape turned into world-space triangles with an object id.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/image/image.h"
#include "common/scene/camera.h"
#include "common/scene/light.h"
#include "common/scene/material.h"
#include "common/scene/mesh.h"

namespace duo {

enum class EnvironmentType { Constant, Equirect, Sky };

// Radiance arriving from infinitely far away; common/scene/environment.h evaluates it.
struct Environment {
  glm::vec3 radiance{0.0f};  // constant: radiance from every direction, W/(m²·sr), RGB
  EnvironmentType type = EnvironmentType::Constant;
  std::shared_ptr<const Image> equirect;  // equirect: linear R, G, B as channels 0–2 (environment.h: equirect_map, (u, v))
  float rotation_deg = 0.0f;              // equirect: rotation about +y, degrees
  float scale = 1.0f;                     // equirect: radiance multiplier
  glm::vec3 sun_direction{0.0f, 1.0f, 0.0f};  // sky: unit, towards the sun
};

struct Scene {
  std::filesystem::path source;  // the scene file, for messages
  std::string purpose;             // "purpose": what the scene is for (documentation; duorender scenes)
  std::vector<std::string> exercises;  // "exercises": artefact tags such as "shadow.acne"
  Camera camera;
  std::vector<Light> lights;
  std::vector<Material> materials;
  std::vector<TriangleMesh> meshes;  // meshes[i].object_id == i + 1
  Environment environment;
  // What the loader met but does not render ("FILE: present but not
  // rendered: …"), for the CLI to print as warnings.
  std::vector<std::string> warnings;
  // A frame of an animation past its first: the scene at frame 0 (the same
  // file and overrides), which a baked technique (ao.technique=baked,
  // shadow.technique=lightmap) bakes from, as an engine bakes once for the
  // scene at rest. Null: bake from this scene itself. Its meshes have this
  // scene's topology (tracks move shapes; they do not remesh them).
  std::shared_ptr<const Scene> bake_pose;

  Bounds3 bounds() const {
    Bounds3 b;
    for (const TriangleMesh& m : meshes) b.extend(m.bounds());
    return b;
  }
  // Whether any material is of `type` (a frame runs the passes its materials need).
  bool has_material(MaterialType type) const {
    for (const Material& m : materials)
      if (m.type == type) return true;
    return false;
  }
  std::size_t triangle_count() const {
    std::size_t n = 0;
    for (const TriangleMesh& m : meshes) n += m.triangles.size();
    return n;
  }
};

}  // namespace duo
