// Lighting pass: resolves the G-buffer with the shared shading contract
// (common/shading/shading.glsl, prepended) and the shadow lookups (prepended:
// the program variant's shadow configuration, written by
// raster/passes/lighting_pass.cpp, then shadow_map.glsl, shadow_receiver.glsl,
// the moment lookups moments_shared.glsl, shadow_vsm.glsl and
// moment_lookup.glsl, and the chosen filter's parts, raster/shadow/filters/,
// which define shadow_filter). Also writes each light's visibility, four
// lights per target.
//
// What the frame lacks is compiled out: DUO_FRAME_PHONG, DUO_FRAME_MIRROR and
// DUO_FRAME_METALLIC_ROUGHNESS (its material types) and DUO_SHADOW_MAPS_2D, _CUBE (its map kinds, shadow_map.glsl).
//
// Techniques other than the depth-map filters (constants of the variant):
//   DUO_SHADOW_MOMENTS: the filter reads the light's moment map
//     (moment_lookup.glsl), no bias;
//   DUO_SHADOW_MASKS: a technique without maps (planar projected shadows,
//     raster/passes/planar_pass.h; a baked lightmap, shadow/techniques/lightmap.cpp):
//     the light's visibility at this pixel is bound in place of the depth
//     maps on DUO_UNIT_SHADOW_2D (layer i).
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_POSITION) uniform sampler2D u_position;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_NORMAL) uniform sampler2D u_normal;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_ALBEDO) uniform sampler2D u_albedo;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_OBJECT_ID) uniform usampler2D u_ids;
// The material of each pixel by its material word: materials.glsl, prepended.
layout(binding = DUO_UNIT_AMBIENT_OCCLUSION) uniform sampler2D u_ambient_occlusion;
uniform bool u_ambient_occlusion_on;   // ao.technique ≠ none: the ambient term is scaled by u_ambient_occlusion
// The reflection passes' mirror radiance (raster/reflection/reflection_frame.h), prepended
// reflection_shared.glsl; environment_radiance and its uniforms: reflection_environment.glsl.
layout(binding = DUO_UNIT_REFLECTION) uniform sampler2D u_reflection;
uniform bool u_reflection_on;          // false: mirrors reflect the environment analytically
// The split-sum's environment-BRDF table (A, B, C) by (n·wo, roughness): common/shading/dfg_table.h.
layout(binding = DUO_UNIT_DFG) uniform sampler2D u_dfg;
// The IBL technique's environment for metallic-roughness surfaces (raster/ibl/ibl_technique.h).
uniform int u_ibl_mode;                 // DUO_IBL_MEAN or DUO_IBL_SPLIT_SUM
layout(binding = DUO_UNIT_IBL_CUBE) uniform samplerCube u_ibl_cube;  // split-sum: mip m = roughness m/u_ibl_max_lod
uniform float u_ibl_max_lod;            // the cube's mip levels − 1
uniform vec3 u_ibl_sh[9];               // split-sum: the diffuse radiance's SH9 coefficients
uniform bool u_ibl_dominant_direction; // read L_spec along specular_dominant_direction
uniform bool u_ibl_multiscatter;        // add multiscatter_ambient
uniform bool u_ibl_specular_occlusion;  // scale the specular term by specular_occlusion(ao)

uniform int u_light_count;
uniform LightParams u_lights[DUO_MAX_LIGHTS];
uniform ShadowParams u_shadows[DUO_MAX_LIGHTS];
uniform vec3 u_ambient;                // the environment's mean radiance, W/(m²·sr): the ambient term
uniform vec3 u_camera_position;
uniform vec3 u_camera_forward;         // unit
uniform vec3 u_camera_right;           // unit right × tan(vfov/2)·aspect
uniform vec3 u_camera_up;              // unit up × tan(vfov/2)
uniform vec2 u_film_size;              // pixels of the frame drawn: the G-buffer's (aa × the image's)

// Cascaded shadow maps (DUO_SHADOW_CASCADES variants; raster/shadow/cascades.h,
// shadow_cascade.glsl): per light, std140, mirrored by CascadeBlockEntry in
// raster/passes/lighting_pass.cpp. A light with count ≤ 1 reads its one map.
struct CascadeParams {
  mat4 matrix[DUO_MAX_CASCADES];        // world → cascade c's clip space (reversed when DUO_SHADOW_REVERSED_Z)
  vec4 far_splits;                      // Cascades::far_splits(): view depths, world units
  vec4 extent_depth[DUO_MAX_CASCADES];  // xy: the map's width, height; zw: its near, far along the light; world units
  vec4 misc;                            // x: the first cascade's near view depth; y: cascade count
};
layout(std140, binding = DUO_BINDING_CASCADES) uniform CascadeBlock { CascadeParams u_cascades[DUO_MAX_LIGHTS]; };
uniform float u_cascade_blend;  // shadow.cascade_blend: fraction of each cascade's depth extent

layout(location = 0) out vec4 o_beauty;
layout(location = 1) out vec4 o_visibility0;  // lights 0-3
layout(location = 2) out vec4 o_visibility1;  // lights 4-7
layout(location = 3) out vec4 o_cascade0;     // DUO_SHADOW_CASCADES: lights 0-3's cascade (+ blend weight), −1 none
layout(location = 4) out vec4 o_cascade1;     // lights 4-7

// The environment along unit d: where the variant knows the frame's kind
// (DUO_FRAME_ENVIRONMENT ≥ 0) the other kinds' code, the sky model's among
// them, is compiled out.
vec3 frame_environment(vec3 d) {
  if (DUO_FRAME_ENVIRONMENT == DUO_ENVIRONMENT_CONSTANT) return u_environment_constant;
  if (DUO_FRAME_ENVIRONMENT == DUO_ENVIRONMENT_SKY) return sky_radiance(u_sun_direction, d);
  return environment_radiance(d);
}

// The environment-BRDF table at (n·wo, roughness).
vec3 dfg(float n_dot_v, float roughness) {
  return texture(u_dfg, vec2(clamp(n_dot_v, 0.0, 1.0), roughness)).rgb;
}

// L_spec for the reflected direction r about the unit normal n and a
// perceptual roughness: the environment itself for a smooth surface (a
// mirror), else the technique's prefiltered cube or the environment's mean.
vec3 specular_environment(vec3 n, vec3 r, float roughness) {
  float alpha = roughness * roughness;
  if (mirror_lobe(alpha)) return frame_environment(r);
  if (u_ibl_mode != DUO_IBL_SPLIT_SUM) return u_ambient;
  vec3 d = u_ibl_dominant_direction ? specular_dominant_direction(n, r, alpha) : r;
  return textureLod(u_ibl_cube, d, roughness * u_ibl_max_lod).rgb;
}

// L_diff about the unit normal n: the technique's SH9 irradiance over π, or the environment's mean.
vec3 diffuse_environment(vec3 n) {
  if (u_ibl_mode == DUO_IBL_SPLIT_SUM) return sh9_radiance(u_ibl_sh, n);
  return u_ambient;
}

// The ambient term of a metallic-roughness surface (metallic x, roughness y
// of `parameters`) with occlusion ao of its diffuse part.
vec3 metallic_roughness_environment(vec3 base_color, vec2 parameters, vec3 n, vec3 wo, float ao) {
  float n_v = dot(n, wo);
  vec3 table = dfg(n_v, parameters.y);
  vec3 diffuse = ao * diffuse_environment(n);
  float open = u_ibl_specular_occlusion ? specular_occlusion(n_v, ao, parameters.y * parameters.y) : 1.0;
  vec3 radiance = metallic_roughness_ambient(base_color, parameters.x, table,
                                             open * specular_environment(n, reflect(-wo, n), parameters.y), diffuse);
  if (u_ibl_multiscatter) radiance += multiscatter_ambient(base_color, parameters.x, table, diffuse);
  return radiance;
}

// The visibility of map `s` (light i's, or one of its cascades), by the configured filter.
float map_visibility(int i, ShadowParams s, vec3 p, vec3 n, vec3 wi, float camera_distance) {
#if DUO_SHADOW_MOMENTS
  if (s.kind != DUO_SHADOW_2D) return 1.0;  // cube lights are rejected before rendering
  return shadow_filter(i, s, p, moment_lod(s, p, camera_distance));
#else
  ShadowCoord c;
  if (!shadow_coord(s, p, n, wi, c)) return 1.0;
  return shadow_filter(s, c);
#endif
}

// Light i's cascade count (DUO_SHADOW_CASCADES variants; 1 otherwise).
int cascade_count(int i) {
  if (!DUO_SHADOW_CASCADES || u_shadows[i].kind != DUO_SHADOW_2D) return 1;
  return int(u_cascades[i].misc.y + 0.5);
}

// Cascade c of light i as a map of its own: its layer, matrix, extent and depth range.
ShadowParams cascade_map(int i, int c) {
  ShadowParams s = u_shadows[i];
  s.layer += c;
  s.view_projection = u_cascades[i].matrix[c];
  s.extent = u_cascades[i].extent_depth[c].xy;
  s.near_far = u_cascades[i].extent_depth[c].zw;
  return s;
}

// The cascade (+ blend weight) light i reads at p: −1 for a light without cascades.
float cascade_channel(int i, vec3 p) {
  int count = cascade_count(i);
  if (count <= 1) return -1.0;
  float z = dot(p - u_camera_position, u_camera_forward);
  vec4 far_splits = u_cascades[i].far_splits;
  return float(cascade_index(far_splits, count, z)) +
         cascade_blend_weight(far_splits, u_cascades[i].misc.x, count, u_cascade_blend, z);
}

// Light i's visibility from p (unit normal n, unit direction wi to the
// light) in [0, 1], by the configured filter; a cascaded light reads the
// cascade of p's view depth and blends into the next in the blend band.
float light_visibility(int i, vec3 p, vec3 n, vec3 wi, float camera_distance) {
  if (DUO_SHADOW_MASKS) return texelFetch(u_shadow_maps, ivec3(ivec2(gl_FragCoord.xy), i), 0).r;
  ShadowParams s = u_shadows[i];
  if (s.kind == DUO_SHADOW_NONE) return 1.0;
  int count = cascade_count(i);
  if (count <= 1) return map_visibility(i, s, p, n, wi, camera_distance);
  float z = dot(p - u_camera_position, u_camera_forward);
  vec4 far_splits = u_cascades[i].far_splits;
  int c = cascade_index(far_splits, count, z);
  float w = cascade_blend_weight(far_splits, u_cascades[i].misc.x, count, u_cascade_blend, z);
  float v = map_visibility(i, cascade_map(i, c), p, n, wi, camera_distance);
  if (w > 0.0) v = mix(v, map_visibility(i, cascade_map(i, c + 1), p, n, wi, camera_distance), w);
  return v;
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 position = texelFetch(u_position, pixel, 0);
  o_visibility0 = vec4(0.0);
  o_visibility1 = vec4(0.0);
  if (DUO_SHADOW_CASCADES) {
    o_cascade0 = vec4(-1.0);
    o_cascade1 = vec4(-1.0);
  }
  if (position.w <= 0.0) {  // background: the environment along the pixel's ray, every other channel 0
    vec2 ndc = 2.0 * gl_FragCoord.xy / u_film_size - 1.0;  // GL rows run bottom-up, as the camera's up
    o_beauty = vec4(frame_environment(normalize(u_camera_forward + ndc.x * u_camera_right + ndc.y * u_camera_up)), 1.0);
    return;
  }
  vec3 p = position.xyz;
  vec4 normal_occlusion = texelFetch(u_normal, pixel, 0);
  vec3 n = normal_occlusion.xyz;
  uvec4 ids = texelFetch(u_ids, pixel, 0);
  uint word = ids.g;
  GpuMaterial m = u_materials[word & ~uint(DUO_MATERIAL_DARK_BACK)];
  vec3 albedo = texelFetch(u_albedo, pixel, 0).rgb;  // the material's, its base-colour map applied
  int material = int(m.albedo_type.a + 0.5);
  vec4 specular = m.specular;  // phong: rgb specular, a exponent
  specular.xy = DUO_FRAME_METALLIC_ROUGHNESS && material == DUO_MATERIAL_METALLIC_ROUGHNESS
                    ? uintBitsToFloat(ids.ba)  // metallic, roughness at the texel
                    : specular.xy;
  vec3 wo = normalize(u_camera_position - p);

  float visibility[DUO_MAX_LIGHTS] = float[](0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  vec3 direct = vec3(0.0);
  for (int i = 0; i < u_light_count; ++i) {
    LightSample s = sample_light(u_lights[i], p);
    if (!light_reaches(n, s)) continue;  // visibility stays 0, no lookup
    visibility[i] = light_visibility(i, p, n, s.wi, position.w);
    if (material == DUO_MATERIAL_DIFFUSE) direct += lambert_direct(albedo, n, s, visibility[i]);
    if (DUO_FRAME_PHONG && material == DUO_MATERIAL_PHONG)
      direct += phong_direct(albedo, specular.rgb, specular.a, n, wo, s, visibility[i]);
    if (DUO_FRAME_METALLIC_ROUGHNESS && material == DUO_MATERIAL_METALLIC_ROUGHNESS)
      direct += metallic_roughness_direct(albedo, specular.x, specular.y, n, wo, s, visibility[i]);
  }
  o_visibility0 = vec4(visibility[0], visibility[1], visibility[2], visibility[3]);
  o_visibility1 = vec4(visibility[4], visibility[5], visibility[6], visibility[7]);
  if (DUO_SHADOW_CASCADES) {
    float cascade[DUO_MAX_LIGHTS] = float[](-1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0, -1.0);
    for (int i = 0; i < u_light_count; ++i) cascade[i] = cascade_channel(i, p);
    o_cascade0 = vec4(cascade[0], cascade[1], cascade[2], cascade[3]);
    o_cascade1 = vec4(cascade[4], cascade[5], cascade[6], cascade[7]);
  }

  // The occlusion of the ambient term (1 = open): of a metallic-roughness
  // surface's diffuse part only; mirrors reflect the environment unscaled.
  float ao = u_ambient_occlusion_on ? texelFetch(u_ambient_occlusion, pixel, 0).r : 1.0;
  vec3 radiance;
  if (material == DUO_MATERIAL_DIFFUSE)
    radiance = direct + ao * lambert_ambient(albedo, u_ambient);
  else if (DUO_FRAME_PHONG && material == DUO_MATERIAL_PHONG)
    radiance = direct + ao * phong_ambient(albedo, specular.rgb, u_ambient);
  else if (DUO_FRAME_METALLIC_ROUGHNESS && material == DUO_MATERIAL_METALLIC_ROUGHNESS)
    radiance = direct + metallic_roughness_environment(albedo, specular.xy, n, wo, ao * normal_occlusion.a);
  else if (DUO_FRAME_MIRROR && material == DUO_MATERIAL_MIRROR)  // the reflection technique's radiance, else the environment along the reflected ray
    radiance = u_reflection_on ? texelFetch(u_reflection, pixel, 0).rgb
                               : mirror_ambient(albedo, frame_environment(reflect(-wo, n)));
  else
    radiance = (word & uint(DUO_MATERIAL_DARK_BACK)) != 0u ? vec3(0.0)
               : m.specular.z > 0.5 ? m.emission.rgb * vec3(uintBitsToFloat(ids.ba), normal_occlusion.a)  // its emissive map
                                    : m.emission.rgb;
  // alpha: the occlusion, box-filtered with the beauty by the resolve pass and read back as `ao`.
  o_beauty = vec4(radiance, ao);
}
