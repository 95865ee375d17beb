#pragma once
// Per-vertex tangents for normal mapping, where a file brings none.
#include "common/scene/scene.h"

namespace duo {

// Tangents of `mesh` (one per position, TriangleMesh::tangents) from its uvs:
// each triangle's ∂p/∂u and ∂p/∂v (Lengyel, "Computing Tangent Space Basis
// Vectors for an Arbitrary Mesh", 2001), summed per vertex weighted by the
// triangle's area, made orthogonal to the vertex normal (Gram–Schmidt), w the
// handedness that makes B = w·n × t point up the image (−∂p/∂v: glTF's normal
// maps have +y up, its v runs down). On smooth, consistently mapped meshes this
// is the frame MikkTSpace computes (Mikkelsen 2008, which glTF 2.0 names);
// MikkTSpace additionally splits vertices at uv-mirror seams, where this
// averages. A vertex without a usable uv gradient takes any frame about its normal.
void generate_tangents(TriangleMesh& mesh);

// Generates tangents for every mesh whose material has a normal map and whose
// file brought none.
void add_missing_tangents(Scene& scene);

}  // namespace duo
