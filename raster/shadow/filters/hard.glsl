// Hard shadows: the nearest texel, one depth comparison (Williams, "Casting
// curved shadows on curved surfaces", SIGGRAPH 1978). Visibility is 0 or 1.
// With the receiver-plane bias the compared depth is the receiver plane's at
// the texel's centre, where the caster's depth was rasterised.
float shadow_filter(ShadowParams s, ShadowCoord c) {
  if (DUO_SHADOW_BIAS_PLANE) {
    // The texel the lookup lands in, chosen here (for a cube: on the
    // receiver's face, shadow_face_direction) so its centre is known.
    vec2 centre = floor(min(c.st, vec2(u_shadow_resolution - 0.5))) + 0.5;
    float caster = shadow_kind_2d(c.kind)
                       ? texture(u_shadow_maps, vec3(centre / u_shadow_resolution, c.layer)).r
                       : texture(u_shadow_cubes, vec4(shadow_face_direction(c, centre), c.layer)).r;
    return shadow_lit(shadow_reference(c, centre - c.st), caster) ? 1.0 : 0.0;
  }
  float caster = shadow_kind_2d(c.kind) ? texture(u_shadow_maps, vec3(c.uv, c.layer)).r
                                         : texture(u_shadow_cubes, vec4(c.dir, c.layer)).r;
  return shadow_lit(c.depth, caster) ? 1.0 : 0.0;
}
