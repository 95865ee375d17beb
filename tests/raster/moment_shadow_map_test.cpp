// Moment shadow maps' reconstruction (raster/shadow/filters/msm.glsl,
// Hamburger 4MSM of Peters & Klein, I3D 2015), on filtered moments whose
// depth distribution is constructed, so the shadowed fraction is known:
// what a filter footprint sees at a shadow's edge. The formulas are the
// shaders' own, included as C++ (the common subset). α is the filter's
// default moment bias, 3e-5.
#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "raster/shadow/moments.h"

namespace duo::raster {
namespace msm {
using namespace glm;
#define DUO_SHARED inline
#include "raster/shadow/filters/msm.glsl"
#undef DUO_SHARED
}  // namespace msm
namespace {

constexpr float kBias = 3e-5f;

// The filtered moments of depths a (weight w) and b (weight 1 − w).
glm::vec4 mixture(float a, float b, float w) { return w * msm::msm_moments(a) + (1.0f - w) * msm::msm_moments(b); }

// One caster depth: a receiver in front is lit, one behind is shadowed.
// Measured: 0 and 1 − 3e-5 (the bias's share of mass at 1 is what stays lit).
TEST(MomentShadowMap, OneCasterDepthShadowsWhatIsBehindIt) {
  const glm::vec4 b = msm::msm_moments(0.4f);
  EXPECT_EQ(msm::msm_hamburger_shadow(b, 0.3f, kBias), 0.0f);
  EXPECT_GT(msm::msm_hamburger_shadow(b, 0.5f, kBias), 0.999f);
  EXPECT_GT(msm::msm_hamburger_shadow(b, 0.9f, kBias), 0.999f);
}

// A footprint half over a caster at 0.2 and half over the far plane: a
// receiver at 0.5 is half shadowed. 4MSM's bound is sharp for two depths
// (measured 0.49999); VSM's Chebyshev bound (no bleed reduction) gives the
// lit fraction at most 1/(1 + (t − μ)²/σ²) = 0.64 here, so it shadows less:
// the light leak the four moments remove.
TEST(MomentShadowMap, AnEdgeFootprintGivesItsCoverage) {
  for (float w : {0.25f, 0.5f, 0.75f}) {
    SCOPED_TRACE(w);
    const float shadow = msm::msm_hamburger_shadow(mixture(0.2f, 1.0f, w), 0.5f, kBias);
    EXPECT_NEAR(shadow, w, 1e-3f);
  }
  const glm::vec4 m = mixture(0.2f, 1.0f, 0.5f);
  const float vsm_lit = moments::chebyshev_upper_bound(glm::vec2(m.x, m.y), 0.5f, 0.0f, 0.0f);
  EXPECT_GT(vsm_lit, 0.6f);
  EXPECT_LT(std::abs(msm::msm_hamburger_shadow(m, 0.5f, kBias) - 0.5f), std::abs((1.0f - vsm_lit) - 0.5f));
}

// Two casters over one receiver, the case VSM bleeds on (Lauritzen, GPU
// Gems 3 ch. 8): a footprint half over a caster at 0.1 and half over one at
// 0.6, with the receiver at 0.9 behind both, is wholly shadowed. VSM's bound
// lets σ²/(σ² + (t − μ)²) = 0.0625/0.365 = 0.171 through; 4MSM does not
// (measured shadow 1 − 2e-5).
TEST(MomentShadowMap, OverlappingCastersDoNotBleed) {
  const glm::vec4 m = mixture(0.1f, 0.6f, 0.5f);
  EXPECT_GT(msm::msm_hamburger_shadow(m, 0.9f, kBias), 0.999f);
  EXPECT_NEAR(moments::chebyshev_upper_bound(glm::vec2(m.x, m.y), 0.9f, 0.0f, 0.0f), 0.0625f / 0.365f, 1e-5f);
  // Between the casters the front one's weight is the shadow.
  EXPECT_NEAR(msm::msm_hamburger_shadow(m, 0.35f, kBias), 0.5f, 1e-3f);
}

// The shadow grows with the receiver's depth, from 0 in front of eight
// casters spread over 0.3 … 0.65 to nearly 1 behind them. Four moments do
// not pin eight depths down, so at 0.8 the bound leaks a little (measured
// shadow 0.986), far less than VSM's (Chebyshev: 1 − 0.013125/0.11875 = 0.889).
TEST(MomentShadowMap, ShadowIsMonotoneInDepth) {
  glm::vec4 m(0.0f);
  for (int i = 0; i < 8; ++i) m += msm::msm_moments(0.3f + 0.05f * float(i)) / 8.0f;
  float previous = 0.0f;
  for (int k = 0; k <= 100; ++k) {
    const float shadow = msm::msm_hamburger_shadow(m, 0.01f * float(k), kBias);
    EXPECT_GE(shadow, previous - 1e-5f) << "at depth " << 0.01f * float(k);
    EXPECT_GE(shadow, 0.0f);
    EXPECT_LE(shadow, 1.0f);
    previous = shadow;
  }
  EXPECT_EQ(msm::msm_hamburger_shadow(m, 0.2f, kBias), 0.0f);
  const float vsm_shadow = 1.0f - moments::chebyshev_upper_bound(glm::vec2(m.x, m.y), 0.8f, 0.0f, 0.0f);
  EXPECT_NEAR(vsm_shadow, 1.0f - 0.013125f / 0.11875f, 1e-4f);
  EXPECT_GT(msm::msm_hamburger_shadow(m, 0.8f, kBias), vsm_shadow);
}

}  // namespace
}  // namespace duo::raster
