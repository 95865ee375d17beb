// Moment shadow maps' formulas (raster/shadow/vsm_options.h), written once and
// compiled twice: prepended to the moment pass's and the lookups' GLSL, and
// included into C++ by raster/shadow/moments.h (for the map's clear value and
// the tests). The common subset of shading.glsl applies: f suffixes, by-value
// parameters, DUO_SHARED functions.
//
// d is the light's linear depth in [0, 1] (moment_matrix's z row).

// Widest blur: radius 31 texels (63 taps), the size of the weights uniform.
const int DUO_MOMENTS_MAX_BLUR_RADIUS = 31;

// VSM moments of a texel at depth d whose depth changes by (dx, dy) per texel
// across it: the second moment integrates d² over the texel's footprint,
// d² + ¼(dx² + dy²) to first order (Lauritzen, "Summed-Area Variance Shadow
// Maps", GPU Gems 3 ch. 8), which gives a tilted receiver the variance its
// own slope makes, a slope-scaled bias for free.
DUO_SHARED vec2 vsm_moments(float d, float dx, float dy) {
  return vec2(d, d * d + 0.25f * (dx * dx + dy * dy));
}

// EVSM's two warps of d, rescaled to d' = 2d − 1 in [−1, 1] first (as
// Pettineo's sample), which halves each exponential's range: e^{c₊} at most.
// d is clamped to [0, 1] so nothing beyond the map's far plane overflows.
DUO_SHARED vec2 evsm_warp(float d, vec2 exponents) {
  float w = 2.0f * clamp(d, 0.0f, 1.0f) - 1.0f;
  return vec2(exp(exponents.x * w), -exp(-exponents.y * w));
}

DUO_SHARED vec4 evsm_moments(float d, vec2 exponents) {
  vec2 w = evsm_warp(d, exponents);
  return vec4(w.x, w.x * w.x, w.y, w.y * w.y);
}

// 0 below lo, 1 above hi, linear between.
DUO_SHARED float vsm_linstep(float lo, float hi, float v) {
  return clamp((v - lo) / (hi - lo), 0.0f, 1.0f);
}

// Chebyshev's one-tailed inequality: of a depth distribution with mean μ and
// variance σ², at most p_max = σ²/(σ² + (t − μ)²) lies beyond t > μ, an upper
// bound on the lit fraction of a receiver at depth t (Donnelly & Lauritzen,
// "Variance Shadow Maps", I3D 2006). The variance is floored at min_variance,
// and light bleeding reduced by cutting off p_max below bleed_reduction
// (Lauritzen, GPU Gems 3 ch. 8). A receiver in front of the mean is lit.
DUO_SHARED float chebyshev_upper_bound(vec2 moments, float t, float min_variance, float bleed_reduction) {
  if (t <= moments.x) return 1.0f;
  float variance = max(moments.y - moments.x * moments.x, min_variance);
  float d = t - moments.x;
  float p_max = variance / (variance + d * d);
  return vsm_linstep(bleed_reduction, 1.0f, p_max);
}

// VSM visibility of a receiver at depth d from its map's filtered moments.
DUO_SHARED float vsm_visibility(vec2 moments, float d, float min_variance, float bleed_reduction) {
  return chebyshev_upper_bound(moments, clamp(d, 0.0f, 1.0f), min_variance, bleed_reduction);
}

// EVSM visibility: both warps bound it, so the smaller bound holds. The
// variance floor, given in d² units, is carried through each warp's slope
// (|dw/dd| = 2c·|w| for d' = 2d − 1), so it means the same depth tolerance
// at every depth.
DUO_SHARED float evsm_visibility(vec4 moments, float d, vec2 exponents, float min_variance, float bleed_reduction) {
  vec2 w = evsm_warp(d, exponents);
  vec2 slope = 2.0f * exponents * abs(w);
  vec2 floor_w = slope * slope * min_variance;
  float positive = chebyshev_upper_bound(vec2(moments.x, moments.y), w.x, floor_w.x, bleed_reduction);
  float negative = chebyshev_upper_bound(vec2(moments.z, moments.w), w.y, floor_w.y, bleed_reduction);
  return min(positive, negative);
}
