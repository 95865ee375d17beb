// Moment shadow maps (Peters & Klein, "Moment Shadow Mapping", I3D 2015):
// the moment pass stores four power moments b = (d, d², d³, d⁴) of the
// caster's linear depth, filtered like any moment map; the lookup is the
// paper's Hamburger 4MSM: of the depth distributions with these moments, the
// three-point one that puts the least mass in front of the receiver at depth
// z, whose mass in front bounds the shadow from below. The shared part is in
// the common subset of GLSL and C++ (f suffixes, by-value parameters,
// DUO_SHARED functions), so msm.cpp and the tests include it too.

DUO_SHARED vec4 msm_moments(float d) {
  float d2 = d * d;
  return vec4(d, d2, d2 * d, d2 * d2);
}

// The shadow intensity (0 lit, 1 shadowed) of a receiver at depth z in
// [0, 1] from filtered moments b. The moment bias α mixes b with the moments
// of half the mass at 0 and half at 1, (½, ½, ½, ½), which keeps the Hankel
// matrix B = [1 b₁ b₂; b₁ b₂ b₃; b₂ b₃ b₄] positive definite where rounding
// (or a single depth) would make it singular.
DUO_SHARED float msm_hamburger_shadow(vec4 b, float z, float moment_bias) {
  b = mix(b, vec4(0.5f, 0.5f, 0.5f, 0.5f), moment_bias);
  // B = L D Lᵀ, L unit lower triangular: its entries l₂₁ = b₁, l₃₁ = b₂, l₃₂.
  float d22 = b.y - b.x * b.x;
  float l32 = (b.z - b.x * b.y) / d22;
  float d33 = b.w - b.y * b.y - l32 * l32 * d22;
  // B c = (1, z, z²)ᵀ by forward substitution, scaling by D, back substitution.
  float c1 = 1.0f;
  float c2 = z - b.x;
  float c3 = z * z - b.y - l32 * c2;
  c2 /= d22;
  c3 /= d33;
  c2 -= l32 * c3;
  c1 -= b.x * c2 + b.y * c3;
  // The other two support points z₂ ≤ z₃: the roots of c₁ + c₂x + c₃x².
  float p = c2 / c3;
  float q = c1 / c3;
  float r = sqrt(max(0.25f * p * p - q, 0.0f));
  float z2 = -0.5f * p - r;
  float z3 = -0.5f * p + r;
  // The mass in front of z: none, z₂'s weight, or all but z's own weight
  // (the weights of the three-point distribution matching 1, b₁, b₂).
  if (z <= z2) return 0.0f;
  if (z <= z3) return clamp((z * z3 - b.x * (z + z3) + b.y) / ((z3 - z2) * (z - z2)), 0.0f, 1.0f);
  return clamp(1.0f - (z2 * z3 - b.x * (z2 + z3) + b.y) / ((z - z2) * (z - z3)), 0.0f, 1.0f);
}

#ifdef DUO_MOMENT_PASS
vec4 shadow_filter_moments(float d, float dx, float dy) { return msm_moments(d); }
#endif

#ifdef DUO_LIGHTING_PASS
uniform float u_msm_moment_bias;  // α

float shadow_filter(int i, ShadowParams s, vec3 p, float lod) {
  vec3 uvd;
  if (!moment_map_coordinates(u_moment_matrices[i], p, uvd)) return 1.0;
  vec4 b = textureLod(u_moment_maps, vec3(uvd.xy, float(s.layer)), lod);
  float shadow = msm_hamburger_shadow(b, clamp(uvd.z, 0.0, 1.0), u_msm_moment_bias);
  return vsm_linstep(u_vsm_bleed_reduction, 1.0, 1.0 - shadow);
}
#endif
