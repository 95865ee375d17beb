// Exponential variance shadow maps (Lauritzen & McCool, "Layered Variance
// Shadow Maps", GI 2008): the moments of two exponential warps of d
// (evsm_moments, moments_shared.glsl), looked up by shadow_vsm.glsl.

uniform vec2 u_evsm_exponents;  // [c₊, c₋], clamped to the format

#ifdef DUO_MOMENT_PASS
vec4 shadow_filter_moments(float d, float dx, float dy) { return evsm_moments(d, u_evsm_exponents); }
#endif

#ifdef DUO_LIGHTING_PASS
float shadow_filter(int i, ShadowParams s, vec3 p, float lod) {
  return shadow_evsm_2d_lod(u_moment_maps, s.layer, u_moment_matrices[i], p, lod, u_evsm_exponents,
                            u_vsm_min_variance, u_vsm_bleed_reduction);
}
#endif
