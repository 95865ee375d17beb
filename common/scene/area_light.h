#pragma once
// Area lights (LightType::Area): every emitter of a scene is one. An emitter is
// a triangle mesh of uniform radiance (or of its material's emissive map times
// it, whose light then has the map's area mean: mean_emission), either
// - an `area` light of the scene file, a quad given by four corners wound like
//   a `quad` shape, emitting on its Newell normal's side (or both): the loader
//   appends area_light_mesh() after the shapes (object ids shapes + 1, …, in
//   the order of the lights) with an emissive material of the light's
//   radiance, both named area_light_name(light); or
// - a shape (or glTF primitive) with an emissive material: add_emitter_lights
//   makes it a two-sided area light named after the shape.
// So every backend that models lights lights the scene with every emitter,
// and an emitter reflects nothing (scenes/README.md).
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/light.h"
#include "common/scene/mesh.h"
#include "common/scene/scene.h"

namespace duo {

// "light.<name>": names the light's mesh and material (a shape name cannot
// hold '.', so it never collides with one).
std::string area_light_name(const Light& light);

// The light's quad as make_quad builds it (name area_light_name; object id
// and material left for the caller).
TriangleMesh area_light_mesh(const Light& light);

// Fills an area light's summary from its emitting mesh: position (the
// area-weighted centroid), area, flat (every triangle in one plane, within
// 1e-4 of the area) and, for a flat emitter, direction (its unit normal:
// the light's Newell normal for a quad light, else the triangles' common one).
void summarize_emitter(Light& light, const TriangleMesh& mesh);

// The area-weighted mean of emissive map `map` (sRGB decoded) over `mesh`
// (uvs required): what its light's radiance is scaled by, so the light has
// the power the map gives the mesh.
glm::vec3 mean_emission(const TriangleMesh& mesh, const TextureMap& map);

// Makes every emitter a light and every area light an emitter: an area light
// given by corners and without a mesh gets its quad (area_light_mesh, after
// the meshes, with its emissive material); every other mesh with an emissive
// material that is not yet a light becomes an area light (name = the mesh's
// name with '.' made '_', radiance = the material's, times mean_emission
// with an emissive map; two-sided); then every
// area light is summarized from its mesh. Throws InputError naming the scene
// when a new light's name is taken. The scene loader calls it after the
// shapes; scenes built in code call it before rendering (validate_meshes
// refuses an emitter that is not a light, and a light without its mesh).
void add_emitter_lights(Scene& scene);

// Takes every area light out of the scene with its emitting mesh and returns
// them (their `mesh` fields then index nothing): for studies that light a
// scene otherwise (a benchmark's fixed light, a peer without area lights).
std::vector<Light> remove_area_lights(Scene& scene);

}  // namespace duo
