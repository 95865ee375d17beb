#pragma once
// The environment as a light the path tracer can sample (next-event
// estimation), for equirect maps and the procedural sky: directions drawn from
// a 2-D piecewise-constant distribution over an equirect (u, v) grid (PBR 4th
// ed., §12.5.2 "Image Infinite Lights"), then turned into directions by
// common/scene/environment.h's (u, v) convention (and, for a map, its rotation;
// environment_radiance turns no sky, so the sky's grid is not turned either).
//
// Weights, equirect map: texel (i, j) weighs luminance(T'(i, j))·sin θ_j,
// θ_j = π(j + ½)/H its row's centre, so rows near the poles, of smaller solid
// angle, weigh less. T' is the map blurred by [1 6 1]/8 ⊗ [1 6 1]/8 (wrapping
// in u, clamped in v): the exact mean of the bilinear lookup over the texel's
// cell, so every cell where environment_radiance is > 0 can be sampled (a dark
// texel beside the sun's edge still receives some of its bilinear spread).
//
// Weights, sky: the sky (shading.glsl's sky_radiance) tabulated on a
// kSkyWidth × kSkyHeight grid of cells in (u, v). Cell (i, j) weighs the mean of
// luminance(L(ω))·sin θ over kSkySupersample² points at the centres of its
// sub-cells (the mean luminance over the cell × sin θ, each point with its own
// sin θ): a midpoint rule of the cell's ∫ luminance dω, so light between two
// cell centres still weighs in. Resolution, from the sun's size: the sun term
// exp(2000(cos γ − 1)) ≈ exp(−1000γ²) is 1/e at γ ≈ 1.8° and outshines the sky
// for γ < 3.9°; 1024 × 512 cells are π/512 rad ≈ 0.35° tall (and at most as
// wide), so the sun is about 10 cells across at 1/e and 22 where it outshines
// the sky, and the density follows its profile rather than one flat cell.
// 2 × 2 points per cell suffice at that size: the cell means are within 0.22 %
// of an 8 × 8 rule's (4 × 4: 0.04 %, at 4× the cost; measured here). The model
// is > 0 everywhere (its darkest, the ground, has luminance 0.11), and each
// weight is kept ≥ kSkyFloor × (the sky's mean luminance) × sin θ of its row
// centre, so no cell weighs 0 even where a luminance underflowed: every
// direction but the two poles (a set of measure 0, where pdf() is 0) has
// pdf > 0. Built once per render, in O(cells × points), on the calling thread:
// 1024 × 512 × 4 sky evaluations and the Distribution2D, 26–40 ms
// (measured here, Release, best of 10, with other jobs loading both cores;
// tests/raytrace/sky_sampling_test.cpp records it), inside the 50 ms budget
// without threads.
//
// Density: the distribution gives p(u, v) on [0,1)²; the map (u, v) → direction
// has dω = 2π·π·sin θ du dv, so the pdf per steradian is p(u, v)/(2π² sin θ),
// θ = πv (0 at the poles' sin θ = 0, which are never drawn).
//
// Constant environments are not sampled (active() is false): the constant is
// smooth, so BSDF sampling is already the right strategy.
#include <string>

#include <glm/glm.hpp>

#include "common/scene/scene.h"
#include "raytrace/sampling/distribution.h"

namespace duo::raytrace {

inline constexpr int kSkyWidth = 1024;     // cells in u (azimuth)
inline constexpr int kSkyHeight = 512;     // cells in v (polar angle): π/512 rad ≈ 0.35° each
inline constexpr int kSkySupersample = 2;  // points per cell per axis
inline constexpr float kSkyFloor = 1e-3f;  // least weight, × the mean luminance × sin θ

struct EnvironmentSample {
  glm::vec3 wi{0.0f};        // unit, towards the environment
  glm::vec3 radiance{0.0f};  // environment_radiance along wi, W/(m²·sr)
  float pdf = 0.0f;          // per steradian; 0: no sample
};

class EnvironmentLight {
 public:
  // enabled = false: never sampled (active() false), and no distribution is built.
  explicit EnvironmentLight(const Environment& environment, bool enabled = true);

  // Whether the environment is importance-sampled (an equirect map with some
  // light, or the sky).
  bool active() const { return !distribution_.empty(); }
  // A direction drawn with the density above, u uniform in [0,1)².
  EnvironmentSample sample(glm::vec2 u) const;
  // The density with which sample() draws unit direction `wi`, per steradian.
  float pdf(glm::vec3 wi) const;
  // What is sampled and by which weights, for reports; "off" when not active.
  std::string to_string() const;

 private:
  const Environment& environment_;
  float rotation_deg_ = 0.0f;  // of the (u, v) grid about +y: the map's rotation; 0 for the sky
  int width_ = 0, height_ = 0; // the grid's cells
  Distribution2D distribution_;
};

}  // namespace duo::raytrace
