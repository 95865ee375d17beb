#pragma once
// Tessellation of the scene format's shapes into TriangleMeshes (object space;
// the loader applies the shape's transform and assigns object id and material).
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene/material.h"
#include "common/scene/mesh.h"

namespace duo {

// Two triangles (c0, c1, c2) and (c0, c2, c3); every vertex carries the quad's
// Newell normal, so a slightly non-planar measured quad shades as one plane.
// Its uvs span the unit square: c0 (0, 1), c1 (1, 1), c2 (1, 0), c3 (0, 0),
// so corners counter-clockwise from the front, c0 at the bottom left, show an
// image upright and unmirrored (v = 0 is the image's top).
TriangleMesh make_quad(const std::array<glm::vec3, 4>& corners);

// Area of the two triangles make_quad splits the corners into, world units².
float quad_area(const std::array<glm::vec3, 4>& corners);

// Axis-aligned box of the given edge lengths centred at the origin; 24 vertices,
// flat outward normals.
TriangleMesh make_box(glm::vec3 size);

// Icosphere: an icosahedron subdivided `subdivisions` times (20·4^s triangles),
// radius `radius`, centred at the origin, with smooth (radial) normals.
TriangleMesh make_sphere(float radius, int subdivisions);
// A square grid of spheres, centred at the origin on y = radius, `spacing`
// apart, of subdivision-3 icospheres (1280 triangles each), as many as make
// at least `triangles`: the scaling studies' scene of a given size.
TriangleMesh make_sphere_grid(long long triangles, float radius, float spacing);

// Triangles of a Wavefront OBJ file (via tinyobjloader); vertex normals from the
// file when every face has them, else each face's flat normal. Throws
// InputError naming the file when it is not a regular file, is larger than
// DUO_MAX_MEMORY_MIB, has more triangles than DUO_MAX_TRIANGLES (at the face
// that passes it), cannot be read or has no triangles.
struct ObjImport {
  TriangleMesh mesh;                        // every face
  std::vector<std::int32_t> face_material;  // per triangle: its `usemtl` in `materials`, −1 for none
  std::vector<Material> materials;          // the `mtllib`'s (common/scene/obj_materials.h), named as there
  std::vector<std::string> unmodelled;      // what they hold but cannot render, for a warning
};
// With `with_materials`, its `mtllib` is read too (a regular file beside it;
// InputError when it cannot be read); without, it is not opened.
ObjImport import_obj(const std::filesystem::path& path, bool with_materials);
// The mesh alone, `mtllib` not followed (materials come from the scene).
TriangleMesh load_obj(const std::filesystem::path& path);

// Applies an affine transform to positions and tangents, and its inverse
// transpose to normals.
void transform_mesh(TriangleMesh& mesh, const glm::mat4& object_to_world);
// Tangents (TriangleMesh::tangents) moved by `linear`, a transform's 3 × 3 part.
void transform_tangents(std::vector<glm::vec4>& tangents, const glm::mat3& linear);

}  // namespace duo
