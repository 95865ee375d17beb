#pragma once
// The environment as a light the path tracer can sample (next-event
// estimation), for equirect maps: directions drawn from a 2-D piecewise-constant
// distribution over the map's texels (PBR 4th ed., §12.5.2 "Image Infinite
// Lights"), then turned into directions by common/scene/environment.h's (u, v)
// convention and rotation.
//
// Weights: texel (i, j) weighs luminance(T'(i, j))·sin θ_j, θ_j = π(j + ½)/H its
// row's centre, so rows near the poles, of smaller solid angle, weigh less. T' is
// the map blurred by [1 6 1]/8 ⊗ [1 6 1]/8 (wrapping in u, clamped in v): the
// exact mean of the bilinear lookup over the texel's cell, so every cell where
// environment_radiance is > 0 can be sampled (a dark texel beside the sun's edge
// still receives some of its bilinear spread).
// Density: the distribution gives p(u, v) on [0,1)²; the map (u, v) → direction
// has dω = 2π·π·sin θ du dv, so the pdf per steradian is p(u, v)/(2π² sin θ),
// θ = πv (0 at the poles' sin θ = 0, which are never drawn).
//
// Constant and sky environments are not sampled (active() is false): the
// constant is smooth, so BSDF sampling is already the right strategy, and the
// sky's sun is narrow but its light is usually also a directional light of the
// scene. Built once per render, O(texels).
#include <glm/glm.hpp>

#include "common/scene/scene.h"
#include "raytrace/sampling/distribution.h"

namespace duo::raytrace {

struct EnvironmentSample {
  glm::vec3 wi{0.0f};        // unit, towards the environment
  glm::vec3 radiance{0.0f};  // environment_radiance along wi, W/(m²·sr)
  float pdf = 0.0f;          // per steradian; 0: no sample
};

class EnvironmentLight {
 public:
  explicit EnvironmentLight(const Environment& environment);

  // Whether the environment is importance-sampled (an equirect map with some light).
  bool active() const { return !distribution_.empty(); }
  // A direction drawn with the density above, u uniform in [0,1)².
  EnvironmentSample sample(glm::vec2 u) const;
  // The density with which sample() draws unit direction `wi`, per steradian.
  float pdf(glm::vec3 wi) const;

 private:
  const Environment& environment_;
  Distribution2D distribution_;
};

}  // namespace duo::raytrace
