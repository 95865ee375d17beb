// Variance shadow maps (Donnelly & Lauritzen, "Variance Shadow Maps", I3D
// 2006): the moments (d, d²) with the texel's own slope in the second
// (vsm_moments, moments_shared.glsl), looked up by shadow_vsm.glsl.

#ifdef DUO_MOMENT_PASS
vec4 shadow_filter_moments(float d, float dx, float dy) { return vec4(vsm_moments(d, dx, dy), 0.0, 0.0); }
#endif

#ifdef DUO_LIGHTING_PASS
float shadow_filter(int i, ShadowParams s, vec3 p, float lod) {
  return shadow_vsm_2d_lod(u_moment_maps, s.layer, u_moment_matrices[i], p, lod, u_vsm_min_variance,
                           u_vsm_bleed_reduction);
}
#endif
