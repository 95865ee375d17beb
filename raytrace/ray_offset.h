#pragma once
// Robust origins for secondary rays: Wächter & Binder, "A Fast and Robust Method
// for Avoiding Self-Intersection", Ray Tracing Gems (2019), ch. 6, with a floor
// scaled by the triangle's size for Embree.
//
// A hit point computed in float lies within a few ulps of its triangle, on
// either side. A fixed epsilon is too small far from the origin (float spacing is
// 7.8 mm at 1e5) and too large near it (contact shadows vanish). W&B move each
// coordinate a fixed number of ulps along the normal, which scales with the
// coordinate's own magnitude; near zero, where ulps become tiny, a small absolute
// offset (1/65536) takes over. The new ray then starts at tnear = 0.
//
// The floor: W&B bound the error of the hit point, which grows with |p|. But the
// test that could find the triangle again, Embree's, works in coordinates
// relative to the ray origin, and its rounding grows with the triangle's size.
// On a large triangle where a coordinate is near zero, W&B's offset is smaller
// than that rounding: a 400-unit tilted plane through the world origin showed
// 0.5 % acne along the line where x and y are near zero (robustness_test). So each
// component also moves at least 1/65536 of the triangle's extent along n (W&B's
// absolute offset, measured in triangle sizes instead of world units): 0.006
// units for that plane, 0.009 mm for a Cornell box wall.
//
// The price of W&B's constants: 256 ulps of |p| is 0.008 mm at Cornell-box
// scale (|p| ≈ 500) but 2 world units at 1e5, so that far from the origin a
// caster thinner than 2 units lying on a receiver casts no contact shadow. The
// hit point itself is only ~0.01 units accurate there; a tighter offset (pbrt-v4
// bounds the interpolation error, ~5 ulps) would have to be re-validated with
// robustness_test against Embree's own rounding.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

namespace duo::raytrace {

inline constexpr float kOffsetOrigin = 1.0f / 32.0f;        // below this |p_i|, W&B offset absolutely
inline constexpr float kOffsetFloatScale = 1.0f / 65536.0f; // absolute offset per unit of n (and of extent)
inline constexpr float kOffsetIntScale = 256.0f;            // ulps per unit of n

// The W&B offset as published. `p` must be interpolated from the triangle's
// vertices (barycentrics), not origin + t·direction, whose error grows with t.
// `n` is the unit geometric normal flipped to the side the new ray leaves through.
inline glm::vec3 wachter_binder_offset(glm::vec3 p, glm::vec3 n) {
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) {
    // Adding to the bit pattern moves away from zero for either sign, so the
    // step is negated when p and n point opposite ways. Unsigned arithmetic
    // wraps instead of overflowing; the result is the same bits.
    const auto ulps = std::uint32_t(std::int32_t(kOffsetIntScale * n[i]));
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(p[i]);
    const float moved = std::bit_cast<float>(p[i] < 0.0f ? bits - ulps : bits + ulps);
    out[i] = std::fabs(p[i]) < kOffsetOrigin ? p[i] + kOffsetFloatScale * n[i] : moved;
  }
  return out;
}

// The origin the backend's secondary rays start from: per component, whichever
// of the W&B offset and the extent floor lies farther along n. `extent` is the
// largest side of the triangle's bounding box, world units.
inline glm::vec3 offset_ray_origin(glm::vec3 p, glm::vec3 n, float extent) {
  const glm::vec3 wb = wachter_binder_offset(p, n);
  const glm::vec3 floor = p + (kOffsetFloatScale * extent) * n;
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) out[i] = n[i] >= 0.0f ? std::max(wb[i], floor[i]) : std::min(wb[i], floor[i]);
  return out;
}

// The largest side of the bounding box of a triangle.
inline float triangle_extent(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 size = glm::max(a, glm::max(b, c)) - glm::min(a, glm::min(b, c));
  return std::max(size.x, std::max(size.y, size.z));
}

}  // namespace duo::raytrace
