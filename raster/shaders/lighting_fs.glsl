// Lighting pass: resolves the G-buffer with the shared shading contract
// (common/shading/shading.glsl, prepended) and the hard shadow lookups
// (shadow_hard.glsl, prepended). Also writes each light's visibility, four
// lights per target.
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_POSITION) uniform sampler2D u_position;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_NORMAL) uniform sampler2D u_normal;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_ALBEDO) uniform sampler2D u_albedo;
layout(binding = DUO_UNIT_GBUFFER + DUO_GBUFFER_EMISSION) uniform sampler2D u_emission;
layout(binding = DUO_UNIT_SHADOW_2D) uniform sampler2DArray u_shadow_maps;
layout(binding = DUO_UNIT_SHADOW_CUBE) uniform samplerCubeArray u_shadow_cubes;

struct ShadowParams {
  int kind;                // DUO_SHADOW_*
  int layer;               // layer of the 2D array, or cube of the cube array
  mat4 view_projection;    // DUO_SHADOW_2D: world to the light's clip space
  vec2 near_far;           // DUO_SHADOW_CUBE: the faces' near and far, world units
};

uniform int u_light_count;
uniform LightParams u_lights[DUO_MAX_LIGHTS];
uniform ShadowParams u_shadows[DUO_MAX_LIGHTS];
uniform vec3 u_environment;  // constant environment radiance, W/(m²·sr)

layout(location = 0) out vec4 o_beauty;
layout(location = 1) out vec4 o_visibility0;  // lights 0-3
layout(location = 2) out vec4 o_visibility1;  // lights 4-7

float light_visibility(int i, vec3 p) {
  ShadowParams s = u_shadows[i];
  if (s.kind == DUO_SHADOW_2D) return shadow_hard_2d(u_shadow_maps, s.layer, s.view_projection, p);
  if (s.kind == DUO_SHADOW_CUBE) return shadow_hard_cube(u_shadow_cubes, s.layer, u_lights[i].position, s.near_far, p);
  return 1.0;
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 position = texelFetch(u_position, pixel, 0);
  o_visibility0 = vec4(0.0);
  o_visibility1 = vec4(0.0);
  if (position.w <= 0.0) {  // background: the environment, every other channel 0
    o_beauty = vec4(u_environment, 1.0);
    return;
  }
  vec3 p = position.xyz;
  vec3 n = texelFetch(u_normal, pixel, 0).xyz;
  vec4 albedo_type = texelFetch(u_albedo, pixel, 0);
  vec3 albedo = albedo_type.rgb;
  int material = int(albedo_type.a + 0.5);

  float visibility[DUO_MAX_LIGHTS] = float[](0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  vec3 direct = vec3(0.0);
  for (int i = 0; i < u_light_count; ++i) {
    LightSample s = sample_light(u_lights[i], p);
    if (!light_reaches(n, s)) continue;  // visibility stays 0, no lookup
    visibility[i] = light_visibility(i, p);
    if (material == DUO_MATERIAL_DIFFUSE) direct += lambert_direct(albedo, n, s, visibility[i]);
  }
  o_visibility0 = vec4(visibility[0], visibility[1], visibility[2], visibility[3]);
  o_visibility1 = vec4(visibility[4], visibility[5], visibility[6], visibility[7]);

  vec3 radiance;
  if (material == DUO_MATERIAL_DIFFUSE)
    radiance = direct + lambert_ambient(albedo, u_environment);
  else if (material == DUO_MATERIAL_MIRROR)
    radiance = mirror_ambient(albedo, u_environment);
  else
    radiance = texelFetch(u_emission, pixel, 0).rgb;
  o_beauty = vec4(radiance, 1.0);
}
