#pragma once
// The baker's map directions: N unit vectors on the sphere, each standing for
// the same solid angle 4π/N (raster/ao/baked_ao_options.h).
#include <vector>

#include <glm/glm.hpp>

#include "raster/ao/baked_ao_options.h"

namespace duo::raster {

// Fibonacci: z_k = 1 − (2k + 1)/N, φ_k = 2πk/Φ² (González 2010, "Measurement
// of areas on a sphere using Fibonacci and latitude–longitude lattices").
// Stratified: R = round(√(N/2)) bands of z, band i holding n_i of the N cells
// (as even as integers allow) and spanning a z range of 2·n_i/N, so every cell
// of the band × n_i φ slices has area exactly 4π/N; one point per cell, jittered
// by a fixed-seed generator, so a bake is repeatable.
std::vector<glm::vec3> bake_directions(AoDirectionSet set, int count);

}  // namespace duo::raster
