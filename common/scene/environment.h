#pragma once
// Evaluation of the scene's Environment (radiance from infinitely far away),
// the one place both backends look it up.
//
// Equirect maps use one (u, v) convention, written once in
// common/shading/shading.glsl (equirect_direction_to_uv) so the rasterizer's
// shaders share it: u = 0.5 + atan2(d'.x, −d'.z)/(2π), v = acos(d'.y)/π, with
// d' the direction turned by −rotation_deg about +y; v = 0 (image row 0) is
// straight up, u = 0.5 looks down −z. Lookups are bilinear between texel
// centres ((i + 0.5)/W, (j + 0.5)/H), wrapping in u and clamping in v, as GL's
// GL_LINEAR with GL_REPEAT in s and GL_CLAMP_TO_EDGE in t does.
//
// The sky is the analytic model of shading.glsl's sky_radiance (a zenith-to-
// horizon gradient, a darker ground and a sun glow around sun_direction).
#include <glm/glm.hpp>

#include "common/scene/scene.h"

namespace duo {

// (u, v) in [0, 1)×[0, 1] of a unit direction, and back, for a map turned by
// rotation_deg about +y (the convention above).
glm::vec2 direction_to_uv(glm::vec3 direction, float rotation_deg = 0.0f);
glm::vec3 uv_to_direction(glm::vec2 uv, float rotation_deg = 0.0f);

// Radiance arriving from `direction` (unit, pointing away from the scene),
// W/(m²·sr), RGB: the constant, the equirect map's bilinear lookup × scale,
// or the sky.
glm::vec3 environment_radiance(const Environment& environment, glm::vec3 direction);

// The plain solid-angle-weighted mean over the sphere, (1/4π)∫ L(ω) dω: the
// constant itself; for a map, Σ texel·(its solid angle)/4π (the texels as
// constant patches); for the sky, a midpoint rule over 512 bands of equal
// solid angle × 1024 in azimuth. The rasterizer's ambient.
glm::vec3 environment_mean_radiance(const Environment& environment);

// An image file's pixels as an equirect map: channels R, G, B in that order (a
// map without them gives its first channel as grey). The loader converts once,
// so lookups in render loops index channels 0–2 directly.
Image equirect_map(const Image& file_pixels);

// The RGB texel (x, y) of an equirect map made by equirect_map.
inline glm::vec3 equirect_texel(const Image& map, int x, int y) {
  return {map.at(x, y, 0), map.at(x, y, 1), map.at(x, y, 2)};
}

}  // namespace duo
