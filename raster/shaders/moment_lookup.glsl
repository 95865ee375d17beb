// What the lighting pass's moment filters (raster/shadow/filters/: vsm,
// evsm, msm) read: the moment maps, each light's moment matrix, the shared
// moment-map settings (raster/shadow/vsm_options.h) and the mip level of a
// lookup.

layout(binding = DUO_UNIT_MOMENT_MAPS) uniform sampler2DArray u_moment_maps;
uniform mat4 u_moment_matrices[DUO_MAX_LIGHTS];  // moment_matrix() of each light's standard-depth view
uniform float u_vsm_min_variance;                // d² units
uniform float u_vsm_bleed_reduction;             // [0, 1)
uniform float u_pixel_angle;                     // 2·tan(vfov/2)/film height: a pixel's footprint per unit distance

// With shadow.vsm_mipmaps the level whose texel is the pixel's footprint on
// the receiver at p (camera_distance away); 0 otherwise.
float moment_lod(ShadowParams s, vec3 p, float camera_distance) {
  if (!DUO_VSM_MIPMAPS) return 0.0;
  float texel = s.extent.x / u_shadow_resolution;
  if (s.perspective != 0) texel *= max(dot(p - s.eye, s.forward), 0.0);
  return max(log2(max(camera_distance * u_pixel_angle, 1e-30) / max(texel, 1e-30)), 0.0);
}
