#pragma once
// Per-vertex tangents for normal mapping, where a file brings none.
#include "common/scene/scene.h"

namespace duo {

// Tangents of `mesh` (one per position, TriangleMesh::tangents) from its uvs,
// with MikkTSpace's weighting (Mikkelsen, "Simulation of Wrinkled Surfaces
// Revisited", 2008, the generation glTF 2.0 names): each triangle's ∂p/∂u
// and ∂p/∂v (Lengyel 2001), per corner projected into the plane of the
// corner's normal, made unit and weighted by the corner's angle, summed per
// vertex; then made orthogonal to the normal, w the handedness that makes
// B = w·n × t point up the image (−∂p/∂v: glTF's normal maps have +y up, its
// v runs down). MikkTSpace additionally welds corners that share position,
// normal and uv and splits vertices at uv-mirror seams; against Blender's
// MikkTSpace export (tests/common/tangents_mikktspace_test.cpp) 96.8 % of
// Suzanne's vertices agree within 5° and 99.9 % in handedness. A vertex
// without a usable uv gradient takes any frame about its normal.
void generate_tangents(TriangleMesh& mesh);

// Generates tangents for every mesh whose material has a normal map and whose
// file brought none.
void add_missing_tangents(Scene& scene);

}  // namespace duo
