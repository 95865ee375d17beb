// Hard shadow-map lookups: the nearest texel, one depth comparison (Williams,
// "Casting curved shadows on curved surfaces", SIGGRAPH 1978). The bias lives
// on the caster side: the shadow pass pushed every stored depth away from the
// light with glPolygonOffset (raster/shadow/shadow_options.h), so the receiver
// compares its own unbiased depth. Depth values are window depths in [0, 1]
// (clip z in [-1, 1], mapped by 0.5·z + 0.5), as the shadow pass stored them.
// Points outside a map count as lit: nothing there was rendered to cast.

// Directional (orthographic) and spot (perspective) lights: one layer of a 2D
// array, reached through the light's view-projection matrix.
float shadow_hard_2d(sampler2DArray maps, int layer, mat4 light_view_projection, vec3 p) {
  vec4 clip = light_view_projection * vec4(p, 1.0);
  if (clip.w <= 0.0) return 1.0;  // behind a spot light
  vec3 ndc = clip.xyz / clip.w;
  if (any(greaterThan(abs(ndc), vec3(1.0)))) return 1.0;
  vec3 window = ndc * 0.5 + 0.5;
  float caster = texture(maps, vec3(window.xy, float(layer))).r;
  return window.z <= caster ? 1.0 : 0.0;
}

// Point lights: one cube of a cube-map array, looked up by the direction from
// the light. The face the lookup picks is the one whose axis is the major
// component of that direction, and the face was rendered with a 90° perspective
// of the given near and far, so the receiver's depth on it follows from the
// major component alone.
float shadow_hard_cube(samplerCubeArray cubes, int layer, vec3 light_position, vec2 near_far, vec3 p) {
  vec3 d = p - light_position;
  float axial = max(max(abs(d.x), abs(d.y)), abs(d.z));
  float n = near_far.x;
  float f = near_far.y;
  float ndc_z = (f + n) / (f - n) - 2.0 * f * n / ((f - n) * axial);
  if (abs(ndc_z) > 1.0) return 1.0;
  float caster = texture(cubes, vec4(d, float(layer))).r;
  return ndc_z * 0.5 + 0.5 <= caster ? 1.0 : 0.0;
}
