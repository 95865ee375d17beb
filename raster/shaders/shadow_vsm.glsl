// Moment shadow-map lookups: VSM (Donnelly & Lauritzen, "Variance Shadow
// Maps", I3D 2006) and EVSM (Lauritzen & McCool, "Layered Variance Shadow
// Maps", GI 2008), with the formulas of moments_shared.glsl (prepend it
// first). One bilinear (or trilinear) fetch of the filtered moments and
// Chebyshev's bound: soft edges from the blur, no depth bias.
//
// moment_matrix comes from moment_matrix() in raster/passes/moment_pass.h:
// x, y, w the light's clip space, z (not divided by w) the light's linear
// depth d in [0, 1]. Points outside the map, or behind a spot light, count as
// lit: nothing there was rendered to cast (as the hard lookups).
//
// With mipmaps, call these in uniform control flow: texture() derives the mip
// level from screen-space derivatives. Without mipmaps only level 0 exists.

// p's map coordinates (u, v) and its depth d; false outside the map.
bool moment_map_coordinates(mat4 moment_matrix, vec3 p, out vec3 uvd) {
  vec4 clip = moment_matrix * vec4(p, 1.0);
  if (clip.w <= 0.0) return false;
  vec2 ndc = clip.xy / clip.w;
  if (any(greaterThan(abs(ndc), vec2(1.0)))) return false;
  uvd = vec3(ndc * 0.5 + 0.5, clip.z);
  return true;
}

// Directional and spot lights, VSM: one layer of an RG moments array.
float shadow_vsm_2d(sampler2DArray moments, int layer, mat4 moment_matrix, vec3 p, float min_variance,
                    float bleed_reduction) {
  vec3 uvd;
  if (!moment_map_coordinates(moment_matrix, p, uvd)) return 1.0;
  vec2 m = texture(moments, vec3(uvd.xy, float(layer))).rg;
  return vsm_visibility(m, uvd.z, min_variance, bleed_reduction);
}

// Directional and spot lights, EVSM: one layer of an RGBA moments array;
// exponents as the map was rendered with (VsmOptions::exponents).
float shadow_evsm_2d(sampler2DArray moments, int layer, mat4 moment_matrix, vec3 p, vec2 exponents,
                     float min_variance, float bleed_reduction) {
  vec3 uvd;
  if (!moment_map_coordinates(moment_matrix, p, uvd)) return 1.0;
  vec4 m = texture(moments, vec3(uvd.xy, float(layer)));
  return evsm_visibility(m, uvd.z, exponents, min_variance, bleed_reduction);
}

// The same lookups at an explicit mip level `lod` (textureLod), for callers
// in non-uniform control flow, where texture()'s implicit derivatives are
// undefined: the lighting pass (lighting_fs.glsl returns early per pixel and
// per light) passes 0 without mipmaps, or the level whose texel matches the
// pixel's footprint on the receiver with them.
float shadow_vsm_2d_lod(sampler2DArray moments, int layer, mat4 moment_matrix, vec3 p, float lod, float min_variance,
                        float bleed_reduction) {
  vec3 uvd;
  if (!moment_map_coordinates(moment_matrix, p, uvd)) return 1.0;
  vec2 m = textureLod(moments, vec3(uvd.xy, float(layer)), lod).rg;
  return vsm_visibility(m, uvd.z, min_variance, bleed_reduction);
}

float shadow_evsm_2d_lod(sampler2DArray moments, int layer, mat4 moment_matrix, vec3 p, float lod, vec2 exponents,
                         float min_variance, float bleed_reduction) {
  vec3 uvd;
  if (!moment_map_coordinates(moment_matrix, p, uvd)) return 1.0;
  vec4 m = textureLod(moments, vec3(uvd.xy, float(layer)), lod);
  return evsm_visibility(m, uvd.z, exponents, min_variance, bleed_reduction);
}
