#pragma once
// Ambient occlusion at arbitrary points, for the raster AO baker's checks; the
// "ao" integrator (integrators/ao.cpp) renders the same estimate per pixel.
#include <cstdint>

#include <glm/glm.hpp>

#include "raytrace/embree/scene_build.h"

namespace duo::raytrace {

// The cosine-weighted fraction of the hemisphere about unit `normal` at `point`
// that is free of geometry within `radius` (world units; ∞ = any distance):
// (1/π)∫ V(ω) cos θ dω, 1 = unoccluded. `samples` cosine-distributed rays in
// jittered strata (sampling.h: stratified2), seeded by `seed` alone, so the same
// arguments give the same value. Rays leave at the Wächter & Binder offset of
// `point` (raytrace/ray_offset.h: the triangle, and so a tighter bound, is not known), so `point`
// should lie on a surface or in free space. Call after the BVH is built, with
// flush-to-zero set or not (the result does not depend on it to the tolerance
// of a check).
double ambient_occlusion(const SceneBvh& bvh, glm::vec3 point, glm::vec3 normal, float radius, int samples,
                         std::uint32_t seed);

}  // namespace duo::raytrace
