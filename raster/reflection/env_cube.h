#pragma once
// The environment as a cube map (reflection.technique=cube_static), and back.
//
// Faces and texel coordinates follow OpenGL's cube-map selection (GL 4.5
// core spec §8.13, table 8.19): face k = +X, −X, +Y, −Y, +Z, −Z; a direction
// with major axis m picks the face and (s, t) = ((sc/|m| + 1)/2, (tc/|m| + 1)/2);
// texel (i, j) of a face of size N covers s ∈ [i/N, (i+1)/N], t ∈ [j/N, (j+1)/N]
// and is row j of the upload.
//
// Filtering is solid-angle correct: each cube texel is the mean of the
// environment over the texel's solid angle, integrated with n × n
// subsamples, each weighted by its solid angle dω = dA/(1 + x² + y²)^{3/2}
// (x, y the face-plane coordinates in [−1, 1]); equirect maps are read as
// constant texels (no bilinear blur), so the cube's solid-angle-weighted sum
// converges to the map's (tests/raster/env_cube_test.cpp).
#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "common/image/image.h"
#include "common/scene/scene.h"

namespace duo::raster {

struct CubeImage {
  int size = 0;                                  // texels along a face's edge
  std::array<std::vector<glm::vec3>, 6> faces;   // face k, texel (i, j) at j·size + i; W/(m²·sr)
  glm::vec3 texel(int face, int i, int j) const { return faces[std::size_t(face)][std::size_t(j) * std::size_t(size) + std::size_t(i)]; }
};

// Unit direction through face-plane point (s, t) ∈ [0, 1]² of `face`.
glm::vec3 cube_direction(int face, float s, float t);
// The face and (s, t) ∈ [0, 1]² a non-zero direction selects.
int cube_face(glm::vec3 d, float& s, float& t);
// Exact solid angle of texel (i, j) of a face of `size` texels, steradians.
double cube_texel_solid_angle(int size, int i, int j);
// Solid angle of row y of an equirect map `height` rows tall, per texel of `width`, steradians.
double equirect_texel_solid_angle(int width, int height, int y);

// The environment as a cube of `size` texels per edge, `samples` × `samples`
// subsamples per texel (constant: exact; equirect: the map's texels × scale,
// turned by rotation_deg; sky: the analytic model).
CubeImage environment_to_cube(const Environment& environment, int size, int samples);
// A cube back to a width × height equirect map (unrotated, R, G, B), each
// texel the solid-angle-weighted mean of `samples` × `samples` subsamples of
// the cube's constant texels.
Image cube_to_equirect(const CubeImage& cube, int width, int height, int samples);

// Σ texel × its solid angle: ∫ L dω over the sphere, per channel.
glm::dvec3 cube_energy(const CubeImage& cube);
glm::dvec3 equirect_energy(const Image& map);  // channels 0–2

}  // namespace duo::raster
