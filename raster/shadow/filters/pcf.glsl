// Percentage-closer filtering (Reeves, Salesin & Cook, "Rendering
// antialiased shadows with depth maps", SIGGRAPH 1987) with the hardware's
// comparison: N×N taps one texel apart around the receiver, each compares
// its 2×2 nearest texels and blends them bilinearly (sampler2DArrayShadow,
// samplerCubeArrayShadow), so visibility steps in 1/(4N²) and the footprint
// is (N+1)² texels. Each tap compares the receiver plane's depth at the tap
// when receiver_plane is on, else the receiver's own depth, whose error grows
// with the kernel on a tilted receiver (the acne wide kernels are known for).
// On a cube the grid lies perpendicular to the lookup direction and crosses
// face edges (shadow_prepare_taps, shadow_map.glsl).

uniform int u_shadow_pcf_size;  // N, odd, 1 … DUO_PCF_MAX_SIZE

float shadow_filter(ShadowParams s, ShadowCoord c) {
  c = shadow_prepare_taps(s, c);
  int half_size = u_shadow_pcf_size / 2;
  float sum = 0.0;
  for (int j = -half_size; j <= half_size; ++j)
    for (int i = -half_size; i <= half_size; ++i) {
      vec2 offset = vec2(float(i), float(j));
      sum += shadow_tap_compare(c, offset, shadow_reference(c, offset));
    }
  return sum / float(u_shadow_pcf_size * u_shadow_pcf_size);
}
