// Percentage-closer soft shadows (Fernando, "Percentage-Closer Soft
// Shadows", SIGGRAPH 2005 sketch): a blocker search, then Poisson-disk PCF
// (shadow_disk.glsl) whose radius is the penumbra the light's size gives
// for the blockers found. Light size (LightView::light_size): R, the
// emitter's radius for spot and point lights (world units; an area light's
// disk of equal area), or tan α for a directional light of angular radius α,
// the sizes the ray tracer samples its soft shadows over.
//
// Similar triangles along the ray to the light: a blocker at view depth d_b
// over a receiver at d_r hides part of the light's disk within a disk of
// radius, on the receiver perpendicular to the light,
//   sphere light:      w = R·(d_r − d_b)/d_b      (world units)
//   directional light: w = tan α·(d_r − d_b)
// and the same disk around the receiver's map position covers the blockers
// that hide part of it. In map texels (texel world size t at the receiver,
// shadow_texel_world) the filter radius is w/t. For a straight blocker edge
// the unoccluded fraction of a uniform disk of taps is the visible fraction
// of a uniformly sampled light disk, which is what the ray tracer estimates.
// The blocker search looks over the largest such disk, the one of a blocker
// at the map's near plane (d_b = near). Both radii are capped at
// shadow.pcss_max_radius; the search is at least one texel so contact
// blockers are found. A light of size 0 filters with radius 0: the single
// bilinear comparison at the receiver.

uniform float u_shadow_pcss_max_radius;  // texels

// Filter radius (texels) for blockers at view depth d_b over a receiver at d_r.
float shadow_pcss_radius(ShadowParams s, ShadowCoord c, float d_r, float d_b) {
  float w = s.light_size * max(d_r - d_b, 0.0);
  if (s.perspective != 0) w /= max(d_b, 1e-6 * s.near_far.y);
  return w / max(c.texel_world, 1e-30);
}

float shadow_filter(ShadowParams s, ShadowCoord c) {
  c = shadow_prepare_taps(s, c);  // cube taps cross face edges (shadow_map.glsl)
  mat2 rotation = shadow_disk_rotation();
  float d_r = shadow_linear_depth(s, c.depth);
  float search = clamp(shadow_pcss_radius(s, c, d_r, s.near_far.x), 1.0, u_shadow_pcss_max_radius);

  // 1. Blocker search: the mean window depth of the taps nearer the light
  // than the receiver (raw depths, nearest texel).
  float blockers = 0.0, blocker_depth = 0.0;
  for (int i = 0; i < u_shadow_poisson_samples; ++i) {
    vec2 offset = rotation * DUO_POISSON_DISK[i] * search;
    float stored = shadow_tap_depth(c, offset);
    if (!shadow_lit(shadow_tap_reference(c, offset), stored)) {
      blocker_depth += stored;
      blockers += 1.0;
    }
  }
  if (blockers == 0.0) return 1.0;

  // 2. The penumbra those blockers cast, 3. PCF over it.
  float d_b = shadow_linear_depth(s, blocker_depth / blockers);
  float radius = min(shadow_pcss_radius(s, c, d_r, d_b), u_shadow_pcss_max_radius);
  return shadow_disk_pcf(c, radius, rotation);
}
